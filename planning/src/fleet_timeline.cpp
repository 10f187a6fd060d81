#include "hangarplan/planning/fleet_timeline.h"

#include <algorithm>
#include <limits>
#include <map>

#include "hangarplan/planning/fleet_planner.h"  // fleet_config

namespace hp {

std::vector<double> waypoint_times_s(const std::vector<Vec3>& w, double depart_s, double speed_mps) {
  std::vector<double> t{depart_s};
  for (std::size_t k = 1; k < w.size(); ++k) t.push_back(t.back() + distance(w[k - 1], w[k]) / speed_mps);
  return t;
}

double landing_time_s(const std::vector<Vec3>& w, double depart_s, double speed_mps) {
  double t = depart_s;
  for (std::size_t k = 1; k < w.size(); ++k) t += distance(w[k - 1], w[k]) / speed_mps;
  return t;
}

RouteTiming time_route(const MissionPlan& m, const Schedule& s, const std::vector<double>& waits, const std::vector<Hangar>& hangars,
                       double speed_mps, const std::optional<double>& goal_dwell_s) {
  RouteTiming t;
  double depart = s.release_s + waits[0];
  t.stays.push_back({m.id, hangars[m.hangar_sequence.front()].id, s.release_s, depart});
  for (std::size_t leg = 0; leg < m.legs.size(); ++leg) {
    t.leg_times_s.push_back(waypoint_times_s(m.legs[leg].waypoints_m, depart, speed_mps));
    const double arrive = t.leg_times_s.back().back();
    if (leg + 1 < m.legs.size()) {
      depart = arrive + (s.stops[leg].depart_s - s.stops[leg].arrive_s) + waits[leg + 1];
      t.stays.push_back({m.id, hangars[m.hangar_sequence[leg + 1]].id, arrive, depart});
    } else {
      t.stays.push_back({m.id, hangars[m.hangar_sequence.back()].id, arrive,
                         goal_dwell_s ? std::optional<double>(arrive + *goal_dwell_s) : std::nullopt});
    }
  }
  return t;
}

FleetInput fleet_input(const Scenario& s, const std::vector<Hangar>& hangars, const MissionsPlan& plan, const FleetTimeline& timeline) {
  FleetInput in;
  in.rules = fleet_config(s).rules;
  for (const Hangar& h : hangars) in.hangar_pads.push_back({h.id, std::max(1, h.pads)});
  in.bookings = timeline.bookings;
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    if (!r.outcome.plan || !timeline.missions[k]) continue;
    const MissionPlan& m = *r.outcome.plan;
    const TimedMission& t = *timeline.missions[k];
    for (std::size_t leg = 0; leg < m.legs.size(); ++leg) {
      FleetFlight f{m.id, hangars[m.legs[leg].from].id, hangars[m.legs[leg].to].id, {}};
      for (std::size_t i = 0; i < m.legs[leg].waypoints_m.size(); ++i) f.waypoints.push_back({m.legs[leg].waypoints_m[i], t.leg_times_s[leg][i]});
      in.flights.push_back(std::move(f));
    }
    in.stays.push_back({m.id, hangars[m.hangar_sequence.front()].id, s.missions[k].release_s, t.leg_times_s.front().front()});
    for (std::size_t leg = 0; leg + 1 < m.legs.size(); ++leg)
      in.stays.push_back({m.id, hangars[m.hangar_sequence[leg + 1]].id, t.leg_times_s[leg].back(), t.leg_times_s[leg + 1].front()});
    const double landed = t.leg_times_s.back().back();
    in.stays.push_back({m.id, hangars[m.hangar_sequence.back()].id, landed,
                        s.fleet.goal_dwell_s ? std::optional<double>(landed + *s.fleet.goal_dwell_s) : std::nullopt});
  }
  return in;
}

FleetTimeline isolated_timeline(const Scenario& s, const World& world, const MissionsPlan& plan) {
  const auto& hangars = world.hangars();
  FleetTimeline out;
  std::vector<PadStay> stays;
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    if (!r.outcome.plan || !r.schedule) {
      out.missions.emplace_back();
      continue;
    }
    const MissionPlan& m = *r.outcome.plan;
    RouteTiming timing = time_route(m, *r.schedule, std::vector<double>(m.legs.size(), 0.0), hangars, s.drone.speed_mps, s.fleet.goal_dwell_s);
    stays.insert(stays.end(), timing.stays.begin(), timing.stays.end());
    std::vector<double> beyond_charge_s;  // a stop held past its charge by the least stop
    for (const ScheduleStop& stop : r.schedule->stops) beyond_charge_s.push_back(std::max(0.0, stop.depart_s - stop.arrive_s - stop.charge_s));
    out.missions.push_back(TimedMission{std::move(timing.leg_times_s), 0.0, std::move(beyond_charge_s)});
  }

  // Pads in order of arrival (ties: mission order), each stay on its hangar's pad that is free first.
  std::map<std::string, std::vector<double>> free_at;  // per hangar, per pad
  for (const Hangar& h : hangars) free_at[h.id].assign(static_cast<std::size_t>(std::max(1, h.pads)), -std::numeric_limits<double>::infinity());
  std::stable_sort(stays.begin(), stays.end(), [](const PadStay& a, const PadStay& b) { return a.from_s < b.from_s; });
  for (const PadStay& stay : stays) {
    std::vector<double>& pads = free_at.at(stay.hangar);
    const std::size_t pad = static_cast<std::size_t>(std::min_element(pads.begin(), pads.end()) - pads.begin());
    pads[pad] = stay.to_s ? *stay.to_s + s.fleet.rules.pad_turnaround_s : std::numeric_limits<double>::infinity();
    out.bookings.push_back({stay.hangar, static_cast<int>(pad), stay.mission, stay.from_s, stay.to_s});
  }
  return out;
}

}  // namespace hp
