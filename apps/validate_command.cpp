#include "validate_command.h"

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/data/validation_report.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/grid_validation.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/planning/pipeline.h"
#include "table.h"

namespace hp {

int run_validate_command(const ValidateOptions& options, Diagnostics& diagnostics, std::ostream& out, std::ostream& err) {
  const Scenario scenario = load_scenario(options.scenario);
  if (!scenario.mesh()) throw InputError(options.scenario, "world.kind", "validate needs a mesh world");
  if (!(options.cell_m > 0.0)) throw InputError("--cell-m", "", "expected a positive cell size");
  WorldBuildOptions build;
  build.cache_dir = options.cache_dir.value_or(default_voxel_cache_dir());
  const BuiltWorld built = build_world(scenario, build, diagnostics);
  const MeshPlanWorld& mesh = *built.mesh;  // a mesh scenario builds a mesh world
  const GridValidation v = validate_grid_abstraction(scenario, mesh, built.mission_ends, options.cell_m);

  Table agreement({"layer", "cells", "grid blocked", "geometry at layer", "agree %", "grid free, geometry there", "grid blocked, no geometry"});
  for (const LayerAgreement& a : v.layers)
    agreement.add_row({std::to_string(a.layer_m) + " m", std::to_string(a.cells), std::to_string(a.grid_blocked),
                       std::to_string(a.geometry_present), fixed(100.0 * a.agree / a.cells, 1), std::to_string(a.grid_free_but_geometry),
                       std::to_string(a.grid_blocked_but_free)});
  Table routes({"mission", "layer", "legs", "legs colliding", "min clearance m", "first collision"});
  for (const MissionValidation& m : v.missions) {
    if (!m.planned) {
      routes.add_row({m.id, "-", "-", "-", "-", "not planned in grid mode"});
      continue;
    }
    routes.add_row({m.id, std::to_string(m.layer_m) + " m", std::to_string(m.legs.size()), std::to_string(m.legs_colliding),
                    fixed(m.min_clearance_m, 2), m.first_collision.empty() ? "-" : m.first_collision.substr(0, 90)});
  }

  out << "Grid abstraction: " << v.grid.world.rows() << " x " << v.grid.world.cols() << " cells of " << fixed(options.cell_m, 1)
      << " m (" << v.grid.cleared << " hangar cells cleared)\n\nCell agreement per layer (geometry within the drone's clearance of the layer):\n"
      << agreement.markdown() << "\nGrid-planned routes checked against the real geometry (clearance required "
      << fixed(v.clearance_m, 2) << " m):\n" << routes.markdown();
  out << "\n" << v.legs_colliding << " of " << v.legs << " grid legs collide with the real city";
  if (v.legs > 0) out << "; minimum clearance " << fixed(v.min_clearance_m, 2) << " m";
  out << "\n";

  if (!options.json.empty()) {
    write_file_atomically(options.json, validation_report_json(v, options.scenario));
    out << "wrote " << options.json << "\n";
  }
  if (v.missions_planned == 0) {
    err << "no mission could be planned in grid mode\n";
    return 1;
  }
  return 0;
}

}  // namespace hp
