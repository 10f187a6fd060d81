#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hangarplan/planning/pipeline.h"
#include "hangarplan/planning/world.h"
#include "support/box_layer.h"

// The mission pipeline over a hand-made World that is neither the grid nor a mesh: one rectangular
// building in the open, its own exact segment test, its own leg check. If the pipeline needed more
// of a world than the World interface, this would not compile or not plan.

using namespace hp;

namespace {

using test::BoxLayer;

class FakeWorld final : public World {
 public:
  FakeWorld(std::vector<Hangar> hangars, Rect box) : hangars_(std::move(hangars)), footprint_(0.0, box) {
    for (int h : {30, 60}) layers_.push_back(std::make_unique<BoxLayer>(h, box));
  }
  const std::vector<Hangar>& hangars() const override { return hangars_; }
  std::map<int, const LayerSpace*> layers() const override {
    std::map<int, const LayerSpace*> out;
    for (const auto& l : layers_) out[static_cast<int>(l->altitude_m())] = l.get();
    return out;
  }
  const LayerSpace& footprint() const override { return footprint_; }
  LegCheck check_leg(const std::vector<Vec3>& w) const override {
    ++checks;
    LegCheck c;
    c.checker = "fake";
    c.collision_free = true;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      c.collision_free = c.collision_free && footprint_.segment_free({w[k].x, w[k].y}, {w[k + 1].x, w[k + 1].y});
    // A leg the world refuses whatever the planner says: the pipeline must route around it.
    if (refused && w.front().x == refused->x && w.front().y == refused->y) {
      c.collision_free = false;
      c.problem = "refused by the fake world";
    }
    return c;
  }
  mutable int checks = 0;
  std::optional<Vec2> refused;  // legs from here fail the check

 private:
  std::vector<Hangar> hangars_;
  std::vector<std::unique_ptr<BoxLayer>> layers_;
  BoxLayer footprint_;
};

Scenario fake_scenario() {
  Scenario s;
  s.layers_m = {30, 60};
  s.drone.speed_mps = 10.0;
  s.drone.endurance_s = 150.0;  // range 1500 m, charging range 1275 m: A to G needs a stop
  s.planner.kind = PlannerKind::optimal;
  MissionSpec m;
  m.id = "m";
  m.layer_m = 30;
  s.missions = {m};
  return s;
}

}  // namespace

TEST_CASE("the pipeline plans over any World: a hand-made one with one building", "[pipeline][world]") {
  // A at the origin, the goal G 2 km east, a stop M half way and another, N, north of it; the
  // building stands between A and M.
  const Rect box{{400.0, -100.0}, {600.0, 100.0}};
  FakeWorld world({{"A", {0, 0, 0}}, {"M", {1000, 0, 0}}, {"G", {2000, 0, 0}}, {"N", {1000, 400, 0}}}, box);
  const Scenario s = fake_scenario();
  const MissionsPlan plan = plan_missions(s, world, {{0, 2}});
  REQUIRE(plan.all_planned());
  const MissionPlan& m = *plan.missions[0].outcome.plan;
  CHECK(m.hangar_sequence == std::vector<int>{0, 1, 2});
  REQUIRE(m.legs.size() == 2);
  // Round the building's corner: A -> (400, 100) -> (600, 100) -> M, plus a 30 m climb and descent.
  const double around = 2 * std::hypot(400.0, 100.0) + 200.0;
  CHECK(m.legs[0].length_m == Approx(around + 60.0).epsilon(1e-12));
  CHECK(m.legs[1].length_m == Approx(1000.0 + 60.0).epsilon(1e-12));
  for (const PlannedLeg& leg : m.legs) {
    CHECK(leg.check.collision_free);
    CHECK(leg.check.checker == "fake");
    CHECK(leg.within_range);
    CHECK(leg.length_m <= s.drone.range_m());
  }
  CHECK(world.checks >= 2);  // every leg went through the world's own check
  REQUIRE(plan.missions[0].schedule);
  CHECK(plan.missions[0].schedule->stops.size() == 1);

  // The world's check is the authority: with legs from M refused, the mission stops at N instead.
  FakeWorld refusing({{"A", {0, 0, 0}}, {"M", {1000, 0, 0}}, {"G", {2000, 0, 0}}, {"N", {1000, 400, 0}}}, box);
  refusing.refused = Vec2{1000.0, 0.0};
  const MissionsPlan detour = plan_missions(s, refusing, {{0, 2}});
  REQUIRE(detour.all_planned());
  CHECK(detour.missions[0].outcome.plan->hangar_sequence == std::vector<int>{0, 3, 2});
}
