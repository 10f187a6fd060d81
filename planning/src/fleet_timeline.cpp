#include "hangarplan/planning/fleet_timeline.h"

#include <algorithm>
#include <limits>
#include <map>

namespace hp {

std::vector<double> waypoint_times_s(const std::vector<Vec3>& w, double depart_s, double speed_mps) {
  std::vector<double> t{depart_s};
  for (std::size_t k = 1; k < w.size(); ++k) t.push_back(t.back() + distance(w[k - 1], w[k]) / speed_mps);
  return t;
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
    const Schedule& sc = *r.schedule;
    TimedMission tm;
    for (std::size_t leg = 0; leg < m.legs.size(); ++leg) {
      const double depart = leg == 0 ? sc.release_s : sc.stops[leg - 1].depart_s;
      tm.leg_times_s.push_back(waypoint_times_s(m.legs[leg].waypoints_m, depart, s.drone.speed_mps));
    }
    tm.wait_s.assign(sc.stops.size(), 0.0);
    // The stays as the flights' own times give them (landing: a leg's last time; take-off: the next's first).
    const std::string& id = m.id;
    const auto& t = tm.leg_times_s;
    stays.push_back({id, hangars[m.hangar_sequence.front()].id, sc.release_s, t.front().front()});
    for (std::size_t leg = 0; leg + 1 < t.size(); ++leg) stays.push_back({id, hangars[m.hangar_sequence[leg + 1]].id, t[leg].back(), t[leg + 1].front()});
    const double landed = t.back().back();
    const std::optional<double> dwell_end = s.fleet.goal_dwell_s ? std::optional<double>(landed + *s.fleet.goal_dwell_s) : std::nullopt;
    stays.push_back({id, hangars[m.hangar_sequence.back()].id, landed, dwell_end});
    out.missions.push_back(std::move(tm));
  }

  // Pads in order of arrival (ties: mission order), each stay on its hangar's pad that is free first.
  std::map<std::string, std::vector<double>> free_at;  // per hangar, per pad
  for (const Hangar& h : hangars) free_at[h.id].assign(static_cast<std::size_t>(std::max(1, h.pads)), -std::numeric_limits<double>::infinity());
  std::stable_sort(stays.begin(), stays.end(), [](const PadStay& a, const PadStay& b) { return a.from_s < b.from_s; });
  for (const PadStay& stay : stays) {
    std::vector<double>& pads = free_at.at(stay.hangar);
    const std::size_t pad = static_cast<std::size_t>(std::min_element(pads.begin(), pads.end()) - pads.begin());
    pads[pad] = stay.to_s ? *stay.to_s + s.fleet.pad_turnaround_s : std::numeric_limits<double>::infinity();
    out.bookings.push_back({stay.hangar, static_cast<int>(pad), stay.mission, stay.from_s, stay.to_s});
  }
  return out;
}

}  // namespace hp
