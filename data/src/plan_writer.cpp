#include "hangarplan/data/plan_writer.h"

#include <nlohmann/json.hpp>

#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "mesh_world_keys.h"

namespace hp {
namespace {

using Json = nlohmann::ordered_json;

std::variant<GridWorldDoc, MeshWorldDoc> world_document(const BuiltWorld& built) {
  if (const GridPlanWorld* g = built.grid) {
    const GridWorld& w = g->grid();
    GridWorldDoc d{.rows = w.rows(), .cols = w.cols(), .cell_m = w.cell_m(), .heights_m = {}};
    for (int r = 0; r < w.rows(); ++r)
      for (int c = 0; c < w.cols(); ++c) d.heights_m.push_back(w.height_m({r, c}));
    return d;
  }
  if (const MeshPlanWorld* m = built.mesh) {
    const MeshSpec& spec = m->config().mesh;
    const ImportReport& report = m->imported().report;
    MeshSource source = spec.source;
    if (!report.crs.empty()) source.crs = report.crs;  // the one it was placed by, given or declared
    return MeshWorldDoc{.source = source,
                        .resolution_m = spec.resolution_m,
                        .lattice_m = spec.lattice_m,
                        .fill_interior = spec.fill_interior,
                        .classes = spec.classes,
                        .layers_reference = spec.layers_reference,
                        .ground_step_m = spec.ground_step_m,
                        .clearance_m = m->clearance_m(),
                        .bounds_m = report.bounds,
                        .triangles = report.triangles,
                        .import = report.files};
  }
  throw std::logic_error("plan.json describes grid and mesh worlds only");
}

PlanLegDoc leg_document(const PlannedLeg& leg, const std::vector<Hangar>& hangars, std::vector<double> times_s) {
  return {.from = hangars[leg.from].id,
          .to = hangars[leg.to].id,
          .length_m = leg.length_m,
          .planner = leg.planner,
          .stopped_by = stop_reason_name(leg.stopped_by),
          .collision_free = leg.check.collision_free,
          .within_range = leg.within_range,
          .checker = leg.check.checker,
          .min_clearance_m = leg.check.min_clearance_m,
          .waypoints_m = leg.waypoints_m,
          .times_s = std::move(times_s)};
}

PlanScheduleDoc schedule_document(const Schedule& s, const MissionPlan& m, const std::vector<Hangar>& hangars, double start_wait_s,
                                  const std::vector<double>& wait_s) {
  PlanScheduleDoc d{.strategy = s.strategy,
                    .release_s = s.release_s,
                    .start_wait_s = start_wait_s,
                    .stops = {},
                    .flight_s = s.flight_s,
                    .charge_s = s.charge_s,
                    .total_s = s.total_s,
                    .arrive_s = s.arrive_goal_s,
                    .soc_at_goal = s.soc_at_goal};
  for (std::size_t k = 0; k < s.stops.size(); ++k) {
    const ScheduleStop& stop = s.stops[k];
    d.stops.push_back({.hangar = hangars[m.hangar_sequence[stop.hangar_index]].id,
                       .arrive_s = stop.arrive_s,
                       .soc_arrive = stop.soc_arrive,
                       .soc_target = stop.soc_target,
                       .charge_s = stop.charge_s,
                       .wait_s = wait_s[k],
                       .depart_s = stop.depart_s});
  }
  return d;
}

Json optional_number(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json point(Vec3 p) { return {p.x, p.y, p.z}; }

Json world_json(const PlanDoc& plan) {
  Json w;
  if (const GridWorldDoc* g = plan.grid()) {
    Json heights = Json::array();
    for (int r = 0; r < g->rows; ++r) {
      Json row = Json::array();
      for (int c = 0; c < g->cols; ++c) row.push_back(g->height_m(r, c));
      heights.push_back(std::move(row));
    }
    w = {{"kind", "grid"}, {"rows", g->rows}, {"cols", g->cols}, {"cell_m", g->cell_m}, {"heights_m", heights}};
  }
  const MeshWorldDoc* m = plan.mesh();
  if (m)
    w = {{"kind", "mesh"},
         {"sources", m->source.files},
         {"scale", m->source.scale},
         {"up", m->source.up == UpAxis::y ? "y" : "z"},
         {"offset_m", point(m->source.offset_m)},
         {"resolution_m", m->resolution_m},
         {"lattice_m", m->lattice_m},
         {"fill", m->fill_interior ? "solid" : "surface"},
         {"layers_reference", layers_reference_name(m->layers_reference)},
         {"ground_step_m", m->ground_step_m},
         {"clearance_m", m->clearance_m}};
  if (m && !m->classes.obstacles.empty()) w["obstacles"] = m->classes.obstacles;
  if (m && m->classes.ground) w["ground"] = *m->classes.ground;
  if (m && m->source.lod) w["lod"] = *m->source.lod;
  if (m && m->source.crs) w["crs"] = *m->source.crs;
  if (plan.origin)
    w["origin"] = {{"lat", plan.origin->lat}, {"lon", plan.origin->lon}, {"alt_m", plan.origin->alt_known ? Json(plan.origin->alt_m) : Json(nullptr)}};
  if (m) {
    w["bounds_m"] = {point(m->bounds_m.min), point(m->bounds_m.max)};
    w["triangles"] = m->triangles;
    Json files = Json::array();
    for (const ImportedFile& f : m->import)
      files.push_back({{"path", f.path}, {"meshes", f.meshes}, {"triangles", f.triangles}, {"dropped_degenerate", f.dropped_degenerate},
                       {"dropped_non_triangle", f.dropped_non_triangle}, {"unused_vertices", f.unused_vertices}});
    w["import"] = files;
  }
  return w;
}

Json leg_json(const PlanLegDoc& leg) {
  Json verified = {{"collision_free", leg.collision_free}, {"within_range", leg.within_range}, {"checker", leg.checker}};
  if (leg.min_clearance_m) verified["min_clearance_m"] = *leg.min_clearance_m;
  Json points = Json::array();
  for (const Vec3& p : leg.waypoints_m) points.push_back(point(p));
  return {{"from", leg.from},       {"to", leg.to},         {"length_m", leg.length_m}, {"planner", leg.planner},
          {"stopped_by", leg.stopped_by}, {"verified", verified}, {"waypoints_m", points}, {"times_s", leg.times_s}};
}

Json schedule_json(const PlanScheduleDoc& s) {
  Json stops = Json::array();
  for (const PlanStopDoc& stop : s.stops)
    stops.push_back({{"hangar", stop.hangar}, {"arrive_s", stop.arrive_s}, {"soc_arrive", stop.soc_arrive}, {"soc_target", stop.soc_target},
                     {"charge_s", stop.charge_s}, {"wait_s", stop.wait_s}, {"depart_s", stop.depart_s}});
  return {{"strategy", s.strategy}, {"release_s", s.release_s}, {"start_wait_s", s.start_wait_s}, {"stops", stops},
          {"flight_s", s.flight_s}, {"charge_s", s.charge_s},   {"total_s", s.total_s},           {"arrive_s", s.arrive_s},
          {"soc_at_goal", s.soc_at_goal}};
}

Json mission_json(const PlanMissionDoc& m) {
  const Priority& p = m.priority;
  Json legs = Json::array();
  for (const PlanLegDoc& leg : m.legs) legs.push_back(leg_json(leg));
  Json out = {{"id", m.id},
              {"start", m.start},
              {"goal", m.goal},
              {"release_s", m.release_s},
              {"layer_m", m.layer_m},
              {"layer_pinned", m.layer_pinned},
              {"assigned_layer_m", m.assigned_layer_m},
              {"priority", {{"L", p.L}, {"C", p.C}, {"T", p.T}, {"G", p.G}, {"P", p.P}}},
              {"hangar_sequence", m.hangar_sequence},
              {"coarse_length_m", m.coarse_length_m},
              {"length_m", m.length_m},
              {"replans", m.replans},
              {"delay_s", m.delay_s},
              {"alone", m.alone ? Json{{"layer_m", m.alone->layer_m}, {"hangar_sequence", m.alone->hangar_sequence}} : Json(nullptr)},
              {"legs", legs}};
  if (m.schedule) out["schedule"] = schedule_json(*m.schedule);
  return out;
}

}  // namespace

PlanMissionDoc mission_document(const MissionResult& r, const TimedMission& timed, double release_s, double delay_s, const std::vector<Hangar>& hangars) {
  const MissionPlan& m = *r.outcome.plan;
  PlanMissionDoc md;
  md.id = m.id;
  md.start = hangars[m.hangar_sequence.front()].id;
  md.goal = hangars[m.hangar_sequence.back()].id;
  md.release_s = release_s;
  md.layer_m = m.layer_m;
  md.layer_pinned = r.layer_pinned;
  md.assigned_layer_m = r.assigned_layer_m;
  if (r.alone) {
    md.alone = PlanAloneDoc{r.alone->layer_m, {}};
    for (int h : r.alone->hangar_sequence) md.alone->hangar_sequence.push_back(hangars[static_cast<std::size_t>(h)].id);
  }
  md.priority = *r.priority;
  for (int h : m.hangar_sequence) md.hangar_sequence.push_back(hangars[h].id);
  md.coarse_length_m = m.coarse_length_m;
  for (std::size_t leg = 0; leg < m.legs.size(); ++leg) {
    md.legs.push_back(leg_document(m.legs[leg], hangars, timed.leg_times_s[leg]));
    md.length_m += m.legs[leg].length_m;
  }
  md.replans = m.replans;
  md.delay_s = delay_s;
  md.schedule = schedule_document(*r.schedule, m, hangars, timed.start_wait_s, timed.wait_s);
  return md;
}

std::string mission_json_text(const PlanMissionDoc& m) { return mission_json(m).dump(); }

PlanDoc plan_document(const Scenario& s, const ScenarioPlan& result) {
  const World& world = result.world();
  const MissionsPlan& plan = result.plan;
  const auto& hangars = world.hangars();
  const FleetTimeline& timeline = result.timeline;
  PlanDoc doc;
  doc.seed = s.seed;
  doc.epoch_utc = s.epoch_utc;
  doc.world = world_document(result.built);
  doc.origin = s.origin;
  if (const MeshPlanWorld* m = result.built.mesh; m && m->imported().report.origin) doc.origin = m->imported().report.origin;
  doc.layers_m = s.layers_m;
  doc.drone = {.speed_mps = s.drone.speed_mps,
               .endurance_s = s.drone.endurance_s,
               .range_m = s.drone.range_m(),
               .charge_range_m = s.drone.charge_range_m(),
               .radius_m = s.drone.radius_m,
               .safety_margin_m = s.drone.safety_margin_m};
  doc.fleet = {.rules = s.fleet.rules,
               .pads = s.hangars.pads,
               .goal_dwell_s = s.fleet.goal_dwell_s,
               .planner = result.mode == FleetMode::fleet ? "fleet" : "isolated"};
  for (const Hangar& h : hangars) doc.hangars.push_back({.id = h.id, .position_m = h.position_m, .pads = h.pads});
  doc.charging = {.preset = charging_preset_name(s.charging.preset),
                  .strategy = plan.strategy.name,
                  .t_1c_s = plan.strategy.profile.t_1c_s(),
                  .reserve_soc = plan.energy.reserve_soc,
                  .min_stop_s = s.charging.min_stop_s};
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    if (!r.outcome.plan) {
      doc.unplanned.push_back({s.missions[k].id, r.outcome.failure});
      continue;
    }
    PlanMissionDoc md = mission_document(r, *timeline.missions[k], s.missions[k].release_s, result.delay_s[k], hangars);
    doc.fleet.total_delay_s += md.delay_s;
    doc.missions.push_back(std::move(md));
  }
  doc.pad_bookings = timeline.bookings;
  doc.fleet.violations = check_fleet(fleet_input(doc)).size();
  return doc;
}

std::string plan_json(const PlanDoc& plan) {
  Json out;
  out["format"] = kPlanFormat;
  out["seed"] = plan.seed;
  out["epoch_utc"] = plan.epoch_utc;
  out["world"] = world_json(plan);
  out["layers_m"] = plan.layers_m;
  const PlanDroneDoc& d = plan.drone;
  out["drone"] = {{"speed_mps", d.speed_mps}, {"endurance_s", d.endurance_s},   {"range_m", d.range_m},
                  {"charge_range_m", d.charge_range_m}, {"radius_m", d.radius_m}, {"safety_margin_m", d.safety_margin_m}};
  const PlanFleetDoc& f = plan.fleet;
  out["fleet"] = {{"separation_m", f.rules.separation_m}, {"vertical_separation_m", f.rules.vertical_separation_m}, {"pads", f.pads},
                  {"pad_turnaround_s", f.rules.pad_turnaround_s}, {"time_buffer_s", f.rules.time_buffer_s}, {"goal_dwell_s", optional_number(f.goal_dwell_s)}, {"planner", f.planner},
                  {"violations", f.violations}, {"total_delay_s", f.total_delay_s}};
  Json hangars = Json::array();
  for (const PlanHangarDoc& h : plan.hangars)
    hangars.push_back({{"id", h.id}, {"x_m", h.position_m.x}, {"y_m", h.position_m.y}, {"z_m", h.position_m.z}, {"pads", h.pads}});
  out["hangars"] = hangars;
  out["charging"] = {{"preset", plan.charging.preset}, {"strategy", plan.charging.strategy}, {"t_1c_s", plan.charging.t_1c_s},
                     {"reserve_soc", plan.charging.reserve_soc}, {"min_stop_s", plan.charging.min_stop_s}};
  Json missions = Json::array();
  for (const PlanMissionDoc& m : plan.missions) missions.push_back(mission_json(m));
  out["missions"] = missions;
  Json unplanned = Json::array();
  for (const PlanUnplannedDoc& u : plan.unplanned) unplanned.push_back({{"id", u.id}, {"reason", u.reason}});
  out["unplanned"] = unplanned;
  Json bookings = Json::array();
  for (const PadBooking& b : plan.pad_bookings)
    bookings.push_back({{"hangar", b.hangar}, {"pad", b.pad}, {"mission", b.mission}, {"from_s", b.from_s}, {"to_s", optional_number(b.to_s)}});
  out["pad_bookings"] = bookings;
  return out.dump(1) + "\n";
}

}  // namespace hp
