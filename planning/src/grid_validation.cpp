#include "hangarplan/planning/grid_validation.h"

#include <algorithm>

#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {
namespace {

LayerAgreement agreement_at(const GridAbstraction& grid, int layer_m) {
  const CellMask blocked = grid.world.blocked_at(layer_m);
  LayerAgreement a;
  a.layer_m = layer_m;
  a.cells = grid.world.rows() * grid.world.cols();
  for (int r = 0; r < grid.world.rows(); ++r)
    for (int c = 0; c < grid.world.cols(); ++c) {
      const bool present = grid.geometry_at.at(layer_m).blocked({r, c});
      const bool is_blocked = blocked.blocked({r, c});
      a.grid_blocked += is_blocked;
      a.geometry_present += present;
      a.agree += is_blocked == present;
      a.grid_free_but_geometry += !is_blocked && present;
      a.grid_blocked_but_free += is_blocked && !present;
    }
  return a;
}

}  // namespace

GridValidation validate_grid_abstraction(const Scenario& scenario, const MeshPlanWorld& mesh, const std::vector<MissionEnds>& ends,
                                         double cell_m) {
  GridAbstractionConfig config;
  config.area = mesh.layers().begin()->second->bounds();
  config.cell_m = cell_m;
  config.layers_m = scenario.layers_m;
  config.clearance_m = mesh.clearance_m();
  for (const Hangar& h : mesh.hangars()) config.hangars_xy.push_back(h.xy());
  config.ground_m = [&](Vec2 p) { return mesh.ground().height_at(p); };
  config.layer_height_m = [&](int h, Vec2 p) { return mesh.layer_height(h, p); };
  GridValidation v{rasterize_to_grid(mesh.tiles(), config), cell_m, mesh.clearance_m(), {}, {}, 0, 0, 0, 1e9};
  for (int h : scenario.layers_m) v.layers.push_back(agreement_at(v.grid, h));

  // Plan in the grid world (hangars at the same places, in the grid's frame), check in the real one.
  const Vec2 origin = v.grid.origin;
  std::vector<Hangar> hangars = mesh.hangars();
  for (Hangar& h : hangars) h.position_m = {h.position_m.x - origin.x, h.position_m.y - origin.y, 0.0};
  const GridPlanWorld grid_world(v.grid.world, hangars, scenario.layers_m);
  const MissionsPlan plan = plan_missions(scenario, grid_world, ends);

  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    MissionValidation m;
    m.id = scenario.missions[k].id;
    if (!r.outcome.plan) {
      m.failure = r.outcome.failure;
      v.missions.push_back(std::move(m));
      continue;
    }
    m.planned = true;
    ++v.missions_planned;
    const MissionPlan& p = *r.outcome.plan;
    m.layer_m = p.layer_m;
    for (const PlannedLeg& leg : p.legs) {
      // The grid route's horizontal path flown as the city's layer flies it (over its ground), from the
      // pads where the mesh hangars stand (roofs included).
      std::vector<Vec2> horizontal;
      for (const Vec3& w : leg.waypoints_m)
        if (horizontal.empty() || horizontal.back() != Vec2{w.x + origin.x, w.y + origin.y}) horizontal.push_back({w.x + origin.x, w.y + origin.y});
      const std::vector<Vec3> real = leg_waypoints(horizontal, mesh.hangars()[leg.from].position_m.z, mesh.hangars()[leg.to].position_m.z,
                                                   *mesh.layers().at(p.layer_m));
      const LegCheck check = mesh.check_leg(real);
      ++v.legs;
      if (!check.collision_free) {
        ++m.legs_colliding;
        if (m.first_collision.empty()) m.first_collision = hangars[leg.from].id + "->" + hangars[leg.to].id + ": " + check.problem;
      }
      if (check.min_clearance_m) m.min_clearance_m = std::min(m.min_clearance_m, *check.min_clearance_m);
      m.legs.push_back({hangars[leg.from].id, hangars[leg.to].id, leg.length_m, check.collision_free, check.min_clearance_m.value_or(0.0),
                        check.problem});
    }
    v.legs_colliding += m.legs_colliding;
    v.min_clearance_m = std::min(v.min_clearance_m, m.min_clearance_m);
    v.missions.push_back(std::move(m));
  }
  return v;
}

}  // namespace hp
