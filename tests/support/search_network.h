#pragma once
// A hangar network at 30 m over a grid world, as the fleet search's tests build it: legs by the exact
// planner, DMCC on the paper's profile, 30 m / 15 m separation, 60 s of turnaround, 30 s at the goal.

#include <vector>

#include "hangarplan/charging/timeline.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/layer_network.h"
#include "hangarplan/planning/leg_library.h"
#include "hangarplan/planning/mission_planner.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp::test {

struct SearchNetwork {
  SearchNetwork(GridWorld w, std::vector<Hangar> h, double charge_range_m, EnergyModel energy)
      : world(std::move(w)),
        space(world, 30),
        hangars(std::move(h)),
        graph(hangars, charge_range_m),
        legs(hangars, {{30, &space}}, [](const LayerSpace& s) { return make_planner(PlannerKind::optimal, s, {}); }, library_config(energy)),
        planner(graph, legs, {energy.max_leg_m(), 20}),
        config{.rules = {30.0, 15.0, 60.0},
               .goal_dwell_s = 30.0,
               .speed_mps = 10.0,
               .energy = energy,
               .strategy = make_strategy(*parse_strategy("DMCC"), ChargingPreset::paper)},
        net(planner.layer_graph(30), config),
        net_legs(net, legs, 30) {}
  static LegLibraryConfig library_config(const EnergyModel& energy) {
    LegLibraryConfig c;
    c.max_leg_m = energy.max_leg_m();
    return c;
  }
  GridWorld world;
  GridLayerSpace space;
  std::vector<Hangar> hangars;
  HangarGraph graph;
  LegLibrary legs;
  MissionPlanner planner;
  FleetSearchConfig config;
  LayerNetwork net;
  NetworkLegs net_legs;
};

}  // namespace hp::test
