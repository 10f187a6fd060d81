#include "hangarplan/planning/fleet_slack.h"

#include <algorithm>
#include <limits>
#include <map>

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The slack of mission a against the delays (from, to) of a at which it meets mission b; b's are
// (-to, -from).
void narrow(std::vector<MissionSlack>& slack, std::size_t a, std::size_t b, double from, double to) {
  auto apply = [&](std::size_t m, std::size_t other, double lo, double hi) {
    MissionSlack& s = slack[m];
    if (lo >= 0.0 && lo < s.late_s) s.late_s = lo, s.late_against = slack[other].mission;
    if (hi <= 0.0 && -hi < s.early_s) s.early_s = -hi, s.early_against = slack[other].mission;
    if (lo < 0.0 && hi > 0.0) {  // in conflict as planned
      if (s.late_s > 0.0) s.late_s = 0.0, s.late_against = slack[other].mission;
      if (s.early_s > 0.0) s.early_s = 0.0, s.early_against = slack[other].mission;
    }
  };
  apply(a, b, from, to);
  apply(b, a, -to, -from);
}

}  // namespace

std::vector<MissionSlack> mission_slack(const FleetInput& in, const std::vector<std::string>& missions, double horizon_s) {
  std::vector<MissionSlack> slack;
  std::map<std::string, std::size_t> index;
  for (const std::string& id : missions) {
    index.emplace(id, slack.size());
    slack.push_back({id});
  }
  struct Segment {
    std::size_t mission;
    SegmentMotion motion;
  };
  std::vector<Segment> segments;
  for (const FleetFlight& f : in.flights) {
    const auto m = index.find(f.mission);
    if (m == index.end()) continue;
    for (std::size_t k = 0; k + 1 < f.waypoints.size(); ++k)
      segments.push_back({m->second, {f.waypoints[k].position_m, f.waypoints[k + 1].position_m, f.waypoints[k].time_s, f.waypoints[k + 1].time_s}});
  }
  std::stable_sort(segments.begin(), segments.end(), [](const Segment& x, const Segment& y) { return x.motion.t0 < y.motion.t0; });
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = i + 1; j < segments.size() && segments[j].motion.t0 <= segments[i].motion.t1 + horizon_s; ++j)
      if (segments[i].mission != segments[j].mission)
        if (const auto c = conflict_delays(segments[i].motion, segments[j].motion, in.rules))
          narrow(slack, segments[i].mission, segments[j].mission, c->from_s, c->to_s);

  std::map<std::pair<std::string, int>, std::vector<const PadBooking*>> by_pad;
  for (const PadBooking& b : in.bookings)
    if (index.count(b.mission)) by_pad[{b.hangar, b.pad}].push_back(&b);
  const double turnaround = in.rules.pad_turnaround_s;
  for (const auto& [pad, list] : by_pad)
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const PadBooking& a = *list[i];
        const PadBooking& b = *list[j];
        if (a.mission == b.mission) continue;
        const double a_end = a.to_s ? *a.to_s + turnaround : kInf, b_end = b.to_s ? *b.to_s + turnaround : kInf;
        // a delayed by d holds [a.from + d, a_end + d): it meets b's hold for d in (b.from - a_end, b_end - a.from).
        narrow(slack, index.at(a.mission), index.at(b.mission), b.from_s - a_end, b_end - a.from_s);
      }
  for (MissionSlack& s : slack) {
    if (s.late_s > horizon_s) s.late_s = kInf, s.late_against.clear();
    if (s.early_s > horizon_s) s.early_s = kInf, s.early_against.clear();
  }
  return slack;
}

}  // namespace hp
