#pragma once
// Turns a grid scenario into the things the planner works on: the world (explicit or generated
// buildings), the hangars (listed or generated) and each mission's start and goal hangar.

#include <vector>

#include <memory>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/hangar_graph.h"
#include "plan_world.h"
#include "scenario.h"

namespace hp {

struct GridSetup {
  GridWorld world;
  std::vector<Hangar> hangars;
  std::vector<MissionEnds> missions;  // parallel to Scenario::missions
};

// Throws InputError (file and key path) when an endpoint is off the map, in a building, an unknown
// hangar, equal to its mission's other end, or when the hangars cannot be connected.
GridSetup build_grid_setup(const Scenario& scenario);

// The grid world for the pipeline: layer spaces over the cells, legs checked by the exact cell rule.
class GridPlanWorld final : public PlanWorld {
 public:
  GridPlanWorld(GridSetup setup, const std::vector<int>& layers_m, std::optional<GeoOriginSpec> origin = std::nullopt);
  const std::vector<Hangar>& hangars() const override { return setup_.hangars; }
  const std::vector<MissionEnds>& mission_ends() const override { return setup_.missions; }
  std::map<int, const LayerSpace*> layers() const override;
  const LayerSpace& buildings() const override { return *spaces_.front(); }
  LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const override;
  nlohmann::ordered_json world_json() const override;
  std::string summary() const override;
  const GridWorld& grid() const { return setup_.world; }

 private:
  GridSetup setup_;
  std::vector<std::unique_ptr<GridLayerSpace>> spaces_;  // ascending layers
  std::optional<GeoOriginSpec> origin_;
};

}  // namespace hp
