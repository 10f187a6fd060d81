#include "validate_command.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "atomic_file.h"
#include "grid_setup.h"
#include "input_error.h"
#include "mesh_world.h"
#include "plan_pipeline.h"
#include "table.h"

namespace hp {
namespace {

struct GridAbstraction {
  Vec2 origin;  // planning frame of the grid's south-west corner
  GridWorld world;
  int cleared = 0;  // hangar cells forced free
  std::map<int, CellMask> geometry_at;  // per layer: cells holding geometry within the clearance of it
};

// The tallest geometry per cell, rounded up to the next layer (the top layer if taller than all).
GridAbstraction rasterize_to_grid(const MeshPlanWorld& mesh, const std::vector<int>& layers, double cell_m) {
  const double clearance = mesh.clearance_m();
  const Rect area = mesh.layers().begin()->second->bounds();
  const int cols = std::max(1, static_cast<int>(std::ceil(area.width() / cell_m)));
  const int rows = std::max(1, static_cast<int>(std::ceil(area.height() / cell_m)));
  std::vector<double> top(static_cast<std::size_t>(rows) * cols, 0.0);
  std::map<int, CellMask> present;
  for (int h : layers) present.emplace(h, CellMask(rows, cols));
  const octomap::OcTree& tree = mesh.octree();
  const Vec3 offset = mesh.tree_offset();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double h = 0.5 * it.getSize();
    const double x0 = it.getX() + offset.x - h - area.min.x, x1 = x0 + 2 * h;
    const double y0 = it.getY() + offset.y - h - area.min.y, y1 = y0 + 2 * h;
    const double z0 = it.getZ() + offset.z - h, z1 = it.getZ() + offset.z + h;
    // Cells whose open square the leaf's footprint overlaps.
    for (int r = std::max(0, static_cast<int>(std::floor(y0 / cell_m))); r < rows && r * cell_m < y1; ++r)
      for (int c = std::max(0, static_cast<int>(std::floor(x0 / cell_m))); c < cols && c * cell_m < x1; ++c) {
        if ((r + 1) * cell_m <= y0 || (c + 1) * cell_m <= x0) continue;
        top[static_cast<std::size_t>(r) * cols + c] = std::max(top[static_cast<std::size_t>(r) * cols + c], z1);
        for (int layer : layers)
          if (z1 > layer - clearance && z0 < layer + clearance) present.at(layer).set_blocked({r, c}, true);
      }
  }
  std::vector<int> heights(top.size(), 0);
  for (std::size_t k = 0; k < top.size(); ++k) {
    if (top[k] <= 0.0) continue;
    heights[k] = layers.back();
    for (int h : layers)
      if (top[k] <= h) {
        heights[k] = h;
        break;
      }
  }
  GridAbstraction g{area.min, GridWorld(rows, cols, cell_m, heights), 0, std::move(present)};
  for (const Hangar& hangar : mesh.hangars()) {
    const auto cell = g.world.cell_at(hangar.xy() - g.origin);
    if (!cell || heights[static_cast<std::size_t>(cell->row) * cols + cell->col] == 0) continue;
    heights[static_cast<std::size_t>(cell->row) * cols + cell->col] = 0;
    ++g.cleared;
  }
  g.world = GridWorld(rows, cols, cell_m, heights);
  return g;
}

}  // namespace

int run_validate_command(const ValidateOptions& options, std::ostream& out, std::ostream& err) {
  const Scenario scenario = load_scenario(options.scenario);
  if (!scenario.is_mesh()) throw InputError(options.scenario, "world.kind", "validate needs a mesh world");
  if (!(options.cell_m > 0.0)) throw InputError("--cell-m", "", "expected a positive cell size");
  MeshWorldOptions mesh_options;
  mesh_options.cache_dir = options.cache_dir.value_or(default_cache_dir());
  mesh_options.progress = options.progress;
  const MeshPlanWorld mesh(scenario, mesh_options);
  GridAbstraction grid = rasterize_to_grid(mesh, scenario.layers_m, options.cell_m);

  // Per layer: the grid's cells against the geometry at the layer's altitude (the layer raster).
  nlohmann::ordered_json layers_json = nlohmann::ordered_json::array();
  Table agreement({"layer", "cells", "grid blocked", "geometry at layer", "agree %", "grid free, geometry there", "grid blocked, no geometry"});
  for (int h : scenario.layers_m) {
    const CellMask blocked = grid.world.blocked_at(h);
    int grid_blocked = 0, geometry = 0, agree = 0, missed = 0, spurious = 0;
    for (int r = 0; r < grid.world.rows(); ++r)
      for (int c = 0; c < grid.world.cols(); ++c) {
        const bool present = grid.geometry_at.at(h).blocked({r, c});
        const bool is_blocked = blocked.blocked({r, c});
        grid_blocked += is_blocked;
        geometry += present;
        agree += is_blocked == present;
        missed += !is_blocked && present;
        spurious += is_blocked && !present;
      }
    const int cells = grid.world.rows() * grid.world.cols();
    agreement.add_row({std::to_string(h) + " m", std::to_string(cells), std::to_string(grid_blocked), std::to_string(geometry),
                       fixed(100.0 * agree / cells, 1), std::to_string(missed), std::to_string(spurious)});
    layers_json.push_back({{"layer_m", h}, {"cells", cells}, {"grid_blocked", grid_blocked}, {"geometry_present", geometry},
                           {"agree", agree}, {"grid_free_but_geometry", missed}, {"grid_blocked_but_free", spurious}});
  }

  // Plan in the grid world (hangars at the same places, in the grid's frame), check in the real one.
  std::vector<Hangar> hangars = mesh.hangars();
  for (Hangar& h : hangars) h.position_m = {h.position_m.x - grid.origin.x, h.position_m.y - grid.origin.y, 0.0};
  GridSetup setup{grid.world, hangars, mesh.mission_ends()};
  const ScenarioPlan plan = plan_in_world(scenario, std::make_unique<GridPlanWorld>(setup, scenario.layers_m, scenario.origin), {});

  Table routes({"mission", "layer", "legs", "legs colliding", "min clearance m", "first collision"});
  nlohmann::ordered_json missions_json = nlohmann::ordered_json::array();
  int planned = 0, colliding_legs = 0, total_legs = 0;
  double min_clearance = 1e9;
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    nlohmann::ordered_json m = {{"id", scenario.missions[k].id}};
    if (!r.outcome.plan) {
      m["planned"] = false;
      m["failure"] = r.outcome.failure;
      routes.add_row({scenario.missions[k].id, "-", "-", "-", "-", "not planned in grid mode"});
      missions_json.push_back(m);
      continue;
    }
    ++planned;
    const MissionPlan& p = *r.outcome.plan;
    nlohmann::ordered_json legs = nlohmann::ordered_json::array();
    int colliding = 0;
    double mission_clearance = 1e9;
    std::string first;
    for (const PlannedLeg& leg : p.legs) {
      std::vector<Vec3> real = leg.waypoints_m;
      for (std::size_t i = 0; i < real.size(); ++i) {
        real[i].x += grid.origin.x;
        real[i].y += grid.origin.y;
      }
      // The pads stand where the mesh hangars stand (roofs included).
      real.front().z = mesh.hangars()[leg.from].position_m.z;
      real.back().z = mesh.hangars()[leg.to].position_m.z;
      const LegCheck check = mesh.check_leg(real);
      ++total_legs;
      if (!check.collision_free) {
        ++colliding;
        if (first.empty()) first = hangars[leg.from].id + "->" + hangars[leg.to].id + ": " + check.problem;
      }
      if (check.min_clearance_m) mission_clearance = std::min(mission_clearance, *check.min_clearance_m);
      legs.push_back({{"from", hangars[leg.from].id}, {"to", hangars[leg.to].id}, {"length_m", leg.length_m},
                      {"collision_free", check.collision_free}, {"min_clearance_m", check.min_clearance_m.value_or(0.0)},
                      {"problem", check.problem}});
    }
    colliding_legs += colliding;
    min_clearance = std::min(min_clearance, mission_clearance);
    m["planned"] = true;
    m["layer_m"] = p.layer_m;
    m["legs"] = legs;
    m["legs_colliding"] = colliding;
    m["min_clearance_m"] = mission_clearance;
    routes.add_row({scenario.missions[k].id, std::to_string(p.layer_m) + " m", std::to_string(p.legs.size()), std::to_string(colliding),
                    fixed(mission_clearance, 2), first.empty() ? "-" : first.substr(0, 90)});
    missions_json.push_back(m);
  }

  out << "Grid abstraction: " << grid.world.rows() << " x " << grid.world.cols() << " cells of " << fixed(options.cell_m, 1)
      << " m (" << grid.cleared << " hangar cells cleared)\n\nCell agreement per layer (geometry within the drone's clearance of the layer):\n"
      << agreement.markdown() << "\nGrid-planned routes checked against the real geometry (clearance required "
      << fixed(mesh.clearance_m(), 2) << " m):\n" << routes.markdown();
  out << "\n" << colliding_legs << " of " << total_legs << " grid legs collide with the real city";
  if (total_legs > 0) out << "; minimum clearance " << fixed(min_clearance, 2) << " m";
  out << "\n";

  if (!options.json.empty()) {
    nlohmann::ordered_json g = {{"rows", grid.world.rows()}, {"cols", grid.world.cols()}, {"cell_m", options.cell_m},
                                {"origin_m", {grid.origin.x, grid.origin.y}}, {"hangar_cells_cleared", grid.cleared}};
    nlohmann::ordered_json heights = nlohmann::ordered_json::array();
    for (int r = 0; r < grid.world.rows(); ++r) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (int c = 0; c < grid.world.cols(); ++c) row.push_back(grid.world.height_m({r, c}));
      heights.push_back(row);
    }
    g["heights_m"] = heights;
    nlohmann::ordered_json report = {{"format", "hangarplan.validation/1"},
                                     {"scenario", options.scenario},
                                     {"clearance_m", mesh.clearance_m()},
                                     {"grid", g},
                                     {"layers", layers_json},
                                     {"missions", missions_json},
                                     {"summary", {{"missions_planned", planned}, {"legs", total_legs}, {"legs_colliding", colliding_legs},
                                                  {"min_clearance_m", total_legs ? min_clearance : 0.0}}}};
    write_file_atomically(options.json, report.dump(1) + "\n");
    out << "wrote " << options.json << "\n";
  }
  if (planned == 0) {
    err << "no mission could be planned in grid mode\n";
    return 1;
  }
  return 0;
}

}  // namespace hp
