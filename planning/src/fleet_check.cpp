#include "hangarplan/planning/fleet_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "hangarplan/geometry/text_format.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string until(const std::optional<double>& to_s) { return to_s ? minutes_text(*to_s) : "the end"; }

Vec3 position_at(const SegmentMotion& m, double t) {
  if (!(m.t1 > m.t0)) return m.a;
  const double f = (t - m.t0) / (m.t1 - m.t0);
  return m.a + f * (m.b - m.a);
}

// The velocity of a segment's motion (none for one standing still).
Vec3 velocity(const SegmentMotion& m) { return m.t1 > m.t0 ? (1.0 / (m.t1 - m.t0)) * (m.b - m.a) : Vec3{}; }

// The open interval of tau where A tau^2 + B tau + C < 0, or nothing.
std::optional<std::pair<double, double>> below_zero(double A, double B, double C) {
  if (A == 0.0) {
    if (B == 0.0) return C < 0.0 ? std::optional<std::pair<double, double>>({-kInf, kInf}) : std::nullopt;
    const double root = -C / B;
    return B > 0.0 ? std::make_pair(-kInf, root) : std::make_pair(root, kInf);
  }
  const double disc = B * B - 4.0 * A * C;
  if (!(disc > 0.0)) return std::nullopt;
  const double s = std::sqrt(disc);
  // The numerically stable pair of roots.
  const double q = -0.5 * (B + (B >= 0.0 ? s : -s));
  double r1 = q / A, r2 = q != 0.0 ? C / q : r1;
  if (r1 > r2) std::swap(r1, r2);
  return std::make_pair(r1, r2);
}

// How close p, flown d later, and q come against the rules: the least, over the times both fly, of
// the larger of horizontal distance / separation_m and vertical distance / vertical_separation_m
// (below 1: a conflict; infinity: they never fly at once). Exact: the least of a maximum of two
// convex functions of time lies at an end, at either one's own least, or where they are equal.
double closeness(const SegmentMotion& p, const SegmentMotion& q, double d, double S, double V) {
  const double lo = std::max(p.t0 + d, q.t0), hi = std::min(p.t1 + d, q.t1);
  if (lo > hi) return kInf;
  const double T = hi - lo;
  const Vec3 r0 = position_at(p, lo - d) - position_at(q, lo);
  const Vec3 v = velocity(p) - velocity(q);
  auto at = [&](double tau) {
    tau = std::clamp(tau, 0.0, T);
    const Vec3 r = r0 + tau * v;
    return std::max(std::hypot(r.x, r.y) / S, std::fabs(r.z) / V);
  };
  double best = std::min(at(0.0), at(T));
  const double vh = v.x * v.x + v.y * v.y, rv = r0.x * v.x + r0.y * v.y;
  if (vh > 0.0) best = std::min(best, at(-rv / vh));
  if (v.z != 0.0) best = std::min(best, at(-r0.z / v.z));
  // |r_h|^2 V^2 = r_z^2 S^2: A tau^2 + B tau + C = 0.
  const double A = vh * V * V - v.z * v.z * S * S, B = 2.0 * (rv * V * V - r0.z * v.z * S * S),
               C = (r0.x * r0.x + r0.y * r0.y) * V * V - r0.z * r0.z * S * S;
  if (A != 0.0) {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      best = std::min({best, at((-B - s) / (2.0 * A)), at((-B + s) / (2.0 * A))});
    }
  } else if (B != 0.0) {
    best = std::min(best, at(-C / B));
  }
  return best;
}

}  // namespace

std::optional<DelayInterval> conflict_delays(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules) {
  const double S = rules.separation_m, V = rules.vertical_separation_m;
  if (!(S > 0.0 && V > 0.0)) return std::nullopt;  // "closer than 0" never holds
  // Boxes apart by a separation: no delay brings them together.
  if (std::min(p.a.x, p.b.x) >= std::max(q.a.x, q.b.x) + S || std::min(q.a.x, q.b.x) >= std::max(p.a.x, p.b.x) + S ||
      std::min(p.a.y, p.b.y) >= std::max(q.a.y, q.b.y) + S || std::min(q.a.y, q.b.y) >= std::max(p.a.y, p.b.y) + S ||
      std::min(p.a.z, p.b.z) >= std::max(q.a.z, q.b.z) + V || std::min(q.a.z, q.b.z) >= std::max(p.a.z, p.b.z) + V)
    return std::nullopt;
  const double first = q.t0 - p.t1, last = q.t1 - p.t0;  // the delays at which both fly at once
  auto close = [&](double d) { return closeness(p, q, d, S, V); };
  // Golden section for the delay of the closest approach (closeness is convex in the delay).
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = first, b = last;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a), f1 = close(x1), f2 = close(x2);
  for (int k = 0; k < 200 && b - a > 1e-7; ++k) {
    if (f1 <= f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - ratio * (b - a), f1 = close(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + ratio * (b - a), f2 = close(x2);
    }
  }
  const double inside = f1 <= f2 ? x1 : x2;
  if (!(std::min(f1, f2) < 1.0)) return std::nullopt;
  // Each end by bisection from the point inside, to a microsecond, kept on the side with no conflict.
  auto end = [&](double out, double in) {
    if (close(out) < 1.0) return out;
    while (std::fabs(in - out) > 1e-6) {
      const double mid = 0.5 * (in + out);
      (close(mid) < 1.0 ? in : out) = mid;
    }
    return out;
  };
  return DelayInterval{end(first, inside), end(last, inside)};
}

std::optional<BufferedConflict> conflict_within_buffer(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules) {
  if (const auto e = segment_conflict(p, q, rules)) return BufferedConflict{0.0, *e};
  const double b = rules.time_buffer_s;
  if (!(b > 0.0) || p.t0 - b > q.t1 || q.t0 > p.t1 + b) return std::nullopt;
  const auto c = conflict_delays(p, q, rules);
  if (!c || !(c->from_s < b && c->to_s > -b)) return std::nullopt;
  // Halfway between the interval's end nearest 0 and the buffer's (or the interval's other) end.
  const double d = c->from_s >= 0.0 ? c->from_s + 0.5 * (std::min(c->to_s, b) - c->from_s) : c->to_s - 0.5 * (c->to_s - std::max(c->from_s, -b));
  const auto e = segment_conflict({p.a, p.b, p.t0 + d, p.t1 + d}, q, rules);
  return e ? std::optional<BufferedConflict>(BufferedConflict{d, *e}) : std::nullopt;  // none: the interval is thinner than rounding
}

const char* violation_kind_name(FleetViolation::Kind kind) {
  switch (kind) {
    case FleetViolation::Kind::no_such_pad: return "no_such_pad";
    case FleetViolation::Kind::pad_double_booked: return "pad_double_booked";
    case FleetViolation::Kind::stay_outside_booking: return "stay_outside_booking";
    case FleetViolation::Kind::separation: return "separation";
    case FleetViolation::Kind::time_buffer: return "time_buffer";
  }
  return "";
}

std::string minutes_text(double seconds) {
  return fixed(seconds / 60.0, 1) + " min";
}

std::optional<Encounter> segment_conflict(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules) {
  const double lo = std::max(p.t0, q.t0), hi = std::min(p.t1, q.t1);
  if (lo > hi) return std::nullopt;
  const double T = hi - lo;
  // r(tau) = P(lo + tau) - Q(lo + tau) = r0 + v tau on [0, T].
  const Vec3 r0 = position_at(p, lo) - position_at(q, lo);
  const Vec3 v = velocity(p) - velocity(q);
  const double S = rules.separation_m, V = rules.vertical_separation_m;
  const auto horizontal = below_zero(v.x * v.x + v.y * v.y, 2.0 * (r0.x * v.x + r0.y * v.y), r0.x * r0.x + r0.y * r0.y - S * S);
  if (!horizontal) return std::nullopt;
  std::pair<double, double> vertical{-kInf, kInf};
  if (v.z == 0.0) {
    if (!(std::fabs(r0.z) < V)) return std::nullopt;
  } else {
    const double a = (-V - r0.z) / v.z, b = (V - r0.z) / v.z;
    vertical = {std::min(a, b), std::max(a, b)};
  }
  const double a = std::max(horizontal->first, vertical.first), b = std::min(horizontal->second, vertical.second);
  // The open interval (a, b) must meet the closed window [0, T].
  if (!(a < b && a < T && b > 0.0)) return std::nullopt;
  const double from = std::max(a, 0.0), to = std::min(b, T);
  // The closest horizontal approach within the conflict; where that is at an end of the (open)
  // interval, its middle, so that the distances reported break both limits.
  const double A = v.x * v.x + v.y * v.y;
  const double closest = A > 0.0 ? -(r0.x * v.x + r0.y * v.y) / A : from;
  const double tau = closest > from && closest < to ? closest : 0.5 * (from + to);
  const Vec3 r = r0 + tau * v;
  return Encounter{lo + from, lo + to, lo + tau, std::hypot(r.x, r.y), std::fabs(r.z)};
}

double delay_past(const SegmentMotion& p, const SegmentMotion& q, const FleetRules& rules) {
  if (const double b = rules.time_buffer_s; b > 0.0) {
    const auto c = conflict_delays(p, q, rules);
    return c && c->from_s < b && c->to_s > -b ? c->to_s + b + 1e-3 : 0.0;
  }
  auto conflicts_after = [&](double d) { return segment_conflict({p.a, p.b, p.t0 + d, p.t1 + d}, q, rules).has_value(); };
  if (!conflicts_after(0.0)) return 0.0;
  double lo = 0.0, hi = std::max(0.0, q.t1 - p.t0) + 1e-3;  // past q's end: no overlap in time
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (conflicts_after(mid) ? lo : hi) = mid;
  }
  return hi + 1e-3;
}

std::vector<FleetViolation> check_fleet(const FleetInput& in) {
  std::vector<FleetViolation> out;
  const double turnaround = in.rules.pad_turnaround_s;
  const double buffer = in.rules.time_buffer_s;
  const std::string buffer_text = std::to_string(static_cast<int>(std::lround(buffer))) + " s";
  std::map<std::string, int> pads(in.hangar_pads.begin(), in.hangar_pads.end());

  // Bookings on pads that exist, one drone per pad at a time.
  std::map<std::pair<std::string, int>, std::vector<const PadBooking*>> by_pad;
  for (const PadBooking& b : in.bookings) {
    const auto f = pads.find(b.hangar);
    if (f == pads.end() || b.pad < 0 || b.pad >= f->second) {
      out.push_back({FleetViolation::Kind::no_such_pad, {b.mission}, b.from_s, 0, 0,
                     "mission " + b.mission + " books pad " + std::to_string(b.pad) + " of " + b.hangar + ", which " +
                         (f == pads.end() ? std::string("is no hangar of the plan")
                                          : "has " + std::to_string(f->second) + " pad(s), numbered from 0") +
                         " (" + minutes_text(b.from_s) + " to " + until(b.to_s) + ")"});
      continue;
    }
    by_pad[{b.hangar, b.pad}].push_back(&b);
  }
  for (auto& [key, list] : by_pad) {
    std::sort(list.begin(), list.end(), [](const PadBooking* x, const PadBooking* y) { return x->from_s < y->from_s; });
    const PadBooking* holder = nullptr;  // the booking whose hold (turnaround included) ends last so far
    double held_until = -kInf;
    for (const PadBooking* b : list) {
      if (holder && b->from_s >= held_until && b->from_s < held_until + buffer)
        out.push_back({FleetViolation::Kind::time_buffer, {holder->mission, b->mission}, b->from_s, 0, 0,
                       "pad " + std::to_string(key.second) + " of " + key.first + " is free " +
                           fixed(b->from_s - held_until, 1) + " s between missions " + holder->mission + " (to " + until(holder->to_s) +
                           ", free " + std::to_string(static_cast<int>(turnaround)) + " s later) and " + b->mission + " (from " +
                           minutes_text(b->from_s) + "), less than the plan's time buffer of " + buffer_text});
      if (holder && b->from_s < held_until)
        out.push_back({FleetViolation::Kind::pad_double_booked, {holder->mission, b->mission}, b->from_s, 0, 0,
                       "pad " + std::to_string(key.second) + " of " + key.first + " is held by missions " + holder->mission + " (" +
                           minutes_text(holder->from_s) + " to " + until(holder->to_s) + ", free " + std::to_string(static_cast<int>(turnaround)) +
                           " s later) and " + b->mission + " (" + minutes_text(b->from_s) + " to " + until(b->to_s) + ") at once"});
      const double end = b->to_s ? *b->to_s + turnaround : kInf;
      if (end > held_until) {
        held_until = end;
        holder = b;
      }
    }
  }

  // Every time a drone stands on a hangar is inside a booking of its own there.
  std::map<std::pair<std::string, std::string>, std::vector<const PadBooking*>> by_mission;  // by (mission, hangar)
  for (const PadBooking& b : in.bookings) by_mission[{b.mission, b.hangar}].push_back(&b);
  for (const PadStay& s : in.stays) {
    const auto own = by_mission.find({s.mission, s.hangar});
    const bool covered = own != by_mission.end() && std::any_of(own->second.begin(), own->second.end(), [&](const PadBooking* b) {
      return b->from_s <= s.from_s && (!b->to_s || (s.to_s && *s.to_s <= *b->to_s));
    });
    if (!covered)
      out.push_back({FleetViolation::Kind::stay_outside_booking, {s.mission}, s.from_s, 0, 0,
                     "mission " + s.mission + " stands on " + s.hangar + " from " + minutes_text(s.from_s) + " to " + until(s.to_s) +
                         " without a booking of its own there"});
  }

  // Separation: every pair of flight segments of different missions that overlap in time.
  struct Segment {
    std::size_t flight;
    SegmentMotion motion;
  };
  std::vector<Segment> segments;
  for (std::size_t f = 0; f < in.flights.size(); ++f) {
    const auto& w = in.flights[f].waypoints;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      segments.push_back({f, {w[k].position_m, w[k + 1].position_m, w[k].time_s, w[k + 1].time_s}});
  }
  std::sort(segments.begin(), segments.end(), [](const Segment& x, const Segment& y) { return x.motion.t0 < y.motion.t0; });
  std::map<std::pair<std::size_t, std::size_t>, Encounter> worst;  // per pair of flights
  // Pairs clear as planned but not within the buffer: the delay of the first flight's mission at
  // which they conflict, nearest 0.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, Encounter>> near;
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = i + 1; j < segments.size() && segments[j].motion.t0 <= segments[i].motion.t1 + buffer; ++j) {
      const FleetFlight& a = in.flights[segments[i].flight];
      const FleetFlight& b = in.flights[segments[j].flight];
      if (a.mission == b.mission) continue;
      const auto e = segment_conflict(segments[i].motion, segments[j].motion, in.rules);
      if (!e && buffer > 0.0 && !near.count({segments[i].flight, segments[j].flight}))
        if (const auto c = conflict_within_buffer(segments[i].motion, segments[j].motion, in.rules))
          near[{segments[i].flight, segments[j].flight}] = {c->delay_s, c->encounter};
      if (!e) continue;
      const auto key = std::minmax(segments[i].flight, segments[j].flight);
      const auto f = worst.find(key);
      if (f == worst.end() || e->horizontal_m < f->second.horizontal_m) worst[key] = *e;
    }
  for (const auto& [key, e] : worst) {
    const FleetFlight& a = in.flights[key.first];
    const FleetFlight& b = in.flights[key.second];
    const std::string d = formatted(": %.1f m apart horizontally and %.1f m vertically (closer than %.0f m and %.0f m from %s to %s)",
                  e.horizontal_m, e.vertical_m, in.rules.separation_m, in.rules.vertical_separation_m, minutes_text(e.from_s).c_str(),
                  minutes_text(e.to_s).c_str());
    out.push_back({FleetViolation::Kind::separation, {a.mission, b.mission}, e.closest_s, e.horizontal_m, e.vertical_m,
                   "missions " + a.mission + " (" + a.from + "->" + a.to + ") and " + b.mission + " (" + b.from + "->" + b.to + ") at " +
                       minutes_text(e.closest_s) + d});
  }
  for (const auto& [key, shifted] : near) {
    if (worst.count(std::minmax(key.first, key.second))) continue;  // in conflict as planned already
    const auto& [delay, e] = shifted;
    const FleetFlight& a = in.flights[key.first];
    const FleetFlight& b = in.flights[key.second];
    out.push_back({FleetViolation::Kind::time_buffer, {a.mission, b.mission}, e.closest_s, e.horizontal_m, e.vertical_m,
                   "missions " + a.mission + " (" + a.from + "->" + a.to + ") and " + b.mission + " (" + b.from + "->" + b.to + ") come " +
                       fixed(e.horizontal_m, 1) + " m apart horizontally and " + fixed(e.vertical_m, 1) + " m vertically at " +
                       minutes_text(e.closest_s) + " if " + a.mission + " runs " + fixed(std::fabs(delay), 1) + " s " +
                       (delay >= 0.0 ? "late" : "early") + ", within the plan's time buffer of " + buffer_text});
  }
  std::stable_sort(out.begin(), out.end(), [](const FleetViolation& x, const FleetViolation& y) { return x.time_s < y.time_s; });
  return out;
}

}  // namespace hp
