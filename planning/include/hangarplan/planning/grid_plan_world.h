#pragma once
// The paper's grid as a World: a LayerSpace per layer over the cells, every leg checked by the exact
// cell-interior rule. build_grid_world turns a grid scenario into one: the hangars placed
// (hangar_placement.h) on building-free cells, then, for a generated map, the buildings on the
// cells around them (DESIGN.md items 3 and 4).

#include <memory>
#include <optional>
#include <vector>

#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/hangar_placement.h"
#include "hangarplan/planning/scenario.h"
#include "hangarplan/planning/world.h"

namespace hp {

class GridPlanWorld final : public World {
 public:
  GridPlanWorld(GridWorld grid, std::vector<Hangar> hangars, const std::vector<int>& layers_m);

  const std::vector<Hangar>& hangars() const override { return hangars_; }
  std::map<int, const LayerSpace*> layers() const override;
  const LayerSpace& footprint() const override { return *spaces_.front(); }
  LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const override;
  std::optional<std::uint64_t> content_key() const override;  // the cells, their heights and the layers
  bool concurrent_queries() const override { return true; }   // immutable once built

  const GridWorld& grid() const { return grid_; }

 private:
  GridWorld grid_;
  GridRouteCheck route_check_;  // over grid_
  std::vector<Hangar> hangars_;
  std::vector<std::unique_ptr<GridLayerSpace>> spaces_;  // ascending layers
  std::vector<int> layers_m_;
};

struct GridBuild {
  std::unique_ptr<GridPlanWorld> world;
  std::vector<MissionEnds> mission_ends;  // parallel to Scenario::missions
};

// Throws InputError (file and key path) when an endpoint is off the map, in a building, an unknown
// hangar, equal to its mission's other end, or when the hangars cannot be connected.
GridBuild build_grid_world(const Scenario& scenario, const GridSpec& grid);

}  // namespace hp
