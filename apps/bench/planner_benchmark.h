#pragma once
// The leg-planner benchmark behind hangarbench (the paper's Table 5): every leg of one mission's
// hangar sequence, planned N times per planner with distinct seeds, compared with the optimum.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/local_planner.h"

namespace hp {

struct BenchLeg {
  std::string from, to;
  Vec2 start, goal;
  double start_z_m = 0.0, goal_z_m = 0.0;
};

struct LegRun {
  bool solved = false;      // a path within the range: a leg the drone can fly
  bool found = false;       // a path, within the range or not
  double length_m = 0.0;  // 3-D, climbs included (as plan.json), of the path found
  double time_s = 0.0;
};

struct MissionRun {
  std::uint64_t seed = 0;
  std::vector<LegRun> legs;
  bool solved() const;
  double length_m() const;
  double time_s() const;
};

struct PlannerSummary {
  std::string planner;
  int runs = 0;
  double success_rate = 0.0;       // runs with every leg solved within the range
  double mean_time_s = 0.0;        // per mission
  double median_time_s = 0.0;
  double mean_length_km = 0.0;     // over solved runs
  double length_variance_km2 = 0.0;
  double longest_leg_km = 0.0;
  int legs_over_range = 0;         // over all runs
  int runs_over_range = 0;         // runs with at least one leg over the range
  double mean_ratio_to_optimum = 0.0;
  double median_leg_time_s = 0.0;
};

using PlannerMaker = std::function<std::unique_ptr<LocalPlanner>(const LayerSpace&)>;

// progress(run) is called after every run. A path longer than max_leg_m is a failed leg, as in a plan.
std::vector<MissionRun> run_planner(const LayerSpace& space, const std::vector<BenchLeg>& legs, const PlannerMaker& make,
                                    int runs, std::uint64_t base_seed, std::size_t iterations, double time_cap_s, double max_leg_m,
                                    const std::function<void(int)>& progress);

PlannerSummary summarise(const std::string& planner, const std::vector<MissionRun>& runs, double range_m,
                         double optimum_m);

double median(std::vector<double> values);

}  // namespace hp
