#pragma once
// How far the paper's grid abstraction can be trusted over a real city: the mesh rasterized to the
// paper's grid (grid_abstraction.h), the scenario planned in that grid with the same hangars, and
// every grid route checked against the real geometry (FCL against the octree and CGAL against the
// triangles); also, per layer, how the grid's cells agree with the geometry at that altitude.

#include <string>
#include <vector>

#include "hangarplan/geometry/grid_abstraction.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/scenario.h"

namespace hp {

struct LayerAgreement {
  int layer_m = 0;
  int cells = 0;
  int grid_blocked = 0;
  int geometry_present = 0;
  int agree = 0;
  int grid_free_but_geometry = 0;
  int grid_blocked_but_free = 0;
};

struct LegValidation {
  std::string from, to;
  double length_m = 0.0;
  bool collision_free = false;
  double min_clearance_m = 0.0;
  std::string problem;
};

struct MissionValidation {
  std::string id;
  bool planned = false;
  std::string failure;  // when not planned in the grid
  int layer_m = 0;
  std::vector<LegValidation> legs;
  int legs_colliding = 0;
  double min_clearance_m = 1e9;
  std::string first_collision;  // "from->to: problem" of the first colliding leg
};

struct GridValidation {
  GridAbstraction grid;
  double cell_m = 0.0;
  double clearance_m = 0.0;
  std::vector<LayerAgreement> layers;
  std::vector<MissionValidation> missions;
  int missions_planned = 0;
  int legs = 0;
  int legs_colliding = 0;
  double min_clearance_m = 1e9;  // over every checked leg
};

GridValidation validate_grid_abstraction(const Scenario& scenario, const MeshPlanWorld& mesh, const std::vector<MissionEnds>& ends,
                                         double cell_m);

}  // namespace hp
