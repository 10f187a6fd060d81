#include "ompl_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "hangarplan/planning/corridor.h"
#include "hangarplan/planning/layer_space.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace hp {
namespace {

Vec2 to_vec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

class ExactMotionValidator final : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const LayerSpace& space) : ob::MotionValidator(si), space_(space) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = space_.segment_free(to_vec(a), to_vec(b));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first) si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const LayerSpace& space_;
};

class OmplPlanner final : public LocalPlanner {
 public:
  OmplPlanner(std::string name, const LayerSpace& space) : name_(std::move(name)), space_(space) {}
  std::string_view name() const override { return name_; }
  void clear() override {}

  LegSolution solve(const LegQuery& query, const Termination& termination) override {
    const Corridor corridor = make_corridor(space_, query.start, query.goal, 2);
    auto state_space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, corridor.rect.min.x);
    bounds.setHigh(0, corridor.rect.max.x);
    bounds.setLow(1, corridor.rect.min.y);
    bounds.setHigh(1, corridor.rect.max.y);
    state_space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(state_space);
    si->setStateValidityChecker([this](const ob::State* s) { return space_.segment_free(to_vec(s), to_vec(s)); });
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, space_));
    si->setup();

    ob::ScopedState<ob::RealVectorStateSpace> start(state_space), goal(state_space);
    start[0] = query.start.x;
    start[1] = query.start.y;
    goal[0] = query.goal.x;
    goal[1] = query.goal.y;
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal, 1e-6);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

    ob::PlannerPtr planner;
    if (name_ == "ompl-rrt") planner = std::make_shared<og::RRT>(si);
    else if (name_ == "ompl-rrtstar") planner = std::make_shared<og::RRTstar>(si);
    else if (name_ == "ompl-informed-rrtstar") planner = std::make_shared<og::InformedRRTstar>(si);
    else planner = std::make_shared<og::BITstar>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();

    // Our termination rule as OMPL's condition: OMPL evaluates it once per planner iteration. Its
    // budgets are fractions of a millisecond, so the clock is read on every evaluation.
    LegSolution out;
    std::size_t evaluations = 0;
    const ob::PlannerTerminationCondition ptc([&] {
      if (evaluations++ >= termination.max_iterations()) out.stopped_by = StopReason::iterations;
      else if (termination.out_of_time()) out.stopped_by = StopReason::clock;
      else return false;
      return true;
    });
    const ob::PlannerStatus status = planner->solve(ptc);
    out.iterations = evaluations;
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return out;
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t k = 0; k < path->getStateCount(); ++k) out.path.push_back(to_vec(path->getState(k)));
    // OMPL's endpoints are within 1e-6 m of ours: pin them exactly (and re-check the segments).
    out.path.front() = query.start;
    out.path.back() = query.goal;
    for (std::size_t k = 1; k < out.path.size(); ++k)
      if (!space_.segment_free(out.path[k - 1], out.path[k])) {
        out.path.clear();
        return out;
      }
    out.solved = true;
    out.paths_found = 1;
    out.length_m = polyline_length(out.path);
    return out;
  }

 private:
  std::string name_;
  const LayerSpace& space_;
};

}  // namespace

bool is_ompl_planner(const std::string& name) {
  return name == "ompl-rrt" || name == "ompl-rrtstar" || name == "ompl-informed-rrtstar" || name == "ompl-bitstar";
}

std::unique_ptr<LocalPlanner> make_ompl_planner(const std::string& name, const LayerSpace& space) {
  return std::make_unique<OmplPlanner>(name, space);
}

void seed_ompl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

}  // namespace hp
