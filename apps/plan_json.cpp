#include "plan_json.h"

#include "hangarplan/planning/leg_path.h"

namespace hp {
namespace {

nlohmann::ordered_json verified_json(const LegCheck& c, bool within_range) {
  nlohmann::ordered_json v = {{"collision_free", c.collision_free}, {"within_range", within_range}, {"checker", c.checker}};
  if (c.min_clearance_m) v["min_clearance_m"] = *c.min_clearance_m;
  return v;
}

nlohmann::ordered_json leg_json(const PlannedLeg& leg, const std::vector<Hangar>& hangars) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const Vec3& p : leg.waypoints_m) points.push_back({p.x, p.y, p.z});
  return {{"from", hangars[leg.from].id},
          {"to", hangars[leg.to].id},
          {"length_m", leg.length_m},
          {"planner", leg.planner},
          {"stopped_by", stop_reason_name(leg.stopped_by)},
          {"verified", verified_json(leg.check, leg.within_range)},
          {"waypoints_m", points}};
}

nlohmann::ordered_json schedule_json(const Schedule& s, const MissionPlan& m, const std::vector<Hangar>& hangars) {
  nlohmann::ordered_json stops = nlohmann::ordered_json::array();
  for (const ScheduleStop& stop : s.stops)
    stops.push_back({{"hangar", hangars[m.hangar_sequence[stop.hangar_index]].id},
                     {"arrive_s", stop.arrive_s},
                     {"soc_arrive", stop.soc_arrive},
                     {"soc_target", stop.soc_target},
                     {"charge_s", stop.charge_s},
                     {"depart_s", stop.depart_s}});
  return {{"strategy", s.strategy},  {"release_s", s.release_s},         {"stops", stops},
          {"flight_s", s.flight_s},  {"charge_s", s.charge_s},           {"total_s", s.total_s},
          {"arrive_s", s.arrive_goal_s}, {"soc_at_goal", s.soc_at_goal}};
}

}  // namespace

nlohmann::ordered_json plan_to_json(const Scenario& s, const ScenarioPlan& plan) {
  const auto& hangars = plan.world->hangars();
  nlohmann::ordered_json out;
  out["format"] = kPlanFormat;
  out["seed"] = plan.seed;
  out["world"] = plan.world->world_json();
  out["layers_m"] = s.layers_m;
  out["drone"] = {{"speed_mps", s.drone.speed_mps},
                  {"endurance_s", s.drone.endurance_s},
                  {"range_m", s.drone.range_m()},
                  {"charge_range_m", s.drone.charge_range_m()},
                  {"radius_m", s.drone.radius_m},
                  {"safety_margin_m", s.drone.safety_margin_m}};
  nlohmann::ordered_json hs = nlohmann::ordered_json::array();
  for (const Hangar& h : hangars)
    hs.push_back({{"id", h.id}, {"x_m", h.position_m.x}, {"y_m", h.position_m.y}, {"z_m", h.position_m.z}});
  out["hangars"] = hs;
  out["charging"] = {{"preset", s.charging.preset},
                     {"strategy", plan.strategy.name},
                     {"t_1c_s", plan.strategy.profile.t_1c_s()},
                     {"reserve_soc", plan.energy.reserve_soc}};

  nlohmann::ordered_json missions = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    if (!r.outcome.plan) continue;
    const MissionPlan& m = *r.outcome.plan;
    nlohmann::ordered_json sequence = nlohmann::ordered_json::array();
    for (int h : m.hangar_sequence) sequence.push_back(hangars[h].id);
    nlohmann::ordered_json legs = nlohmann::ordered_json::array();
    double length = 0.0;
    for (const PlannedLeg& leg : m.legs) {
      legs.push_back(leg_json(leg, hangars));
      length += leg.length_m;
    }
    missions.push_back({{"id", m.id},
                        {"start", hangars[m.hangar_sequence.front()].id},
                        {"goal", hangars[m.hangar_sequence.back()].id},
                        {"release_s", s.missions[k].release_s},
                        {"layer_m", m.layer_m},
                        {"layer_pinned", r.layer_pinned},
                        {"priority", {{"L", r.priority->L}, {"C", r.priority->C}, {"T", r.priority->T}, {"G", r.priority->G},
                                      {"P", r.priority->P}}},
                        {"hangar_sequence", sequence},
                        {"coarse_length_m", m.coarse_length_m},
                        {"length_m", length},
                        {"replans", m.replans},
                        {"legs", legs},
                        {"schedule", schedule_json(*r.schedule, m, hangars)}});
  }
  out["missions"] = missions;
  return out;
}

}  // namespace hp
