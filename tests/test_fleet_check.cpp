#include <catch2/catch.hpp>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/fleet_check.h"

// The fleet check on hand-made plans with known conflicts, and near misses that are not conflicts:
// the separation is solved exactly, so a pass at 30.001 m is clean and one at 29.999 m is not.

using namespace hp;

namespace {

FleetFlight flight(const std::string& mission, std::vector<TimedWaypoint> w) { return {mission, "A", "B", std::move(w)}; }

FleetInput two_flights(FleetFlight a, FleetFlight b) {
  FleetInput in;
  in.flights = {std::move(a), std::move(b)};
  return in;
}

std::vector<FleetViolation> separations(const FleetInput& in) {
  std::vector<FleetViolation> out;
  for (const FleetViolation& v : check_fleet(in))
    if (v.kind == FleetViolation::Kind::separation) out.push_back(v);
  return out;
}

}  // namespace

TEST_CASE("head-on at one layer: a conflict at the meeting time, 0 m apart", "[fleet][check]") {
  const auto v = separations(two_flights(flight("a", {{{0, 0, 60}, 0}, {{1000, 0, 60}, 100}}),
                                         flight("b", {{{1000, 0, 60}, 0}, {{0, 0, 60}, 100}})));
  REQUIRE(v.size() == 1);
  CHECK(v[0].time_s == Approx(50.0));
  CHECK(v[0].horizontal_m == Approx(0.0).margin(1e-9));
  CHECK(v[0].vertical_m == 0.0);
  CHECK_THAT(v[0].description, Catch::Contains("missions a") && Catch::Contains("and b"));
  // The same paths an hour apart: no conflict.
  CHECK(separations(two_flights(flight("a", {{{0, 0, 60}, 0}, {{1000, 0, 60}, 100}}),
                                flight("b", {{{1000, 0, 60}, 3600}, {{0, 0, 60}, 3700}})))
            .empty());
}

TEST_CASE("crossing paths: the exact closest approach decides, at the boundary of the rule", "[fleet][check]") {
  // a flies east through the origin at t = 50, b north; b's offset in time sets the closest distance.
  // Relative motion (10, -10) m/s from (-500, 500 - 10 dt): the closest approach is |10 dt| / sqrt(2).
  auto crossing = [](double dt) {
    return two_flights(flight("a", {{{-500, 0, 30}, 0}, {{500, 0, 30}, 100}}),
                       flight("b", {{{0, -500, 30}, dt}, {{0, 500, 30}, 100 + dt}}));
  };
  const double at_limit = 30.0 * std::sqrt(2.0) / 10.0;  // dt giving exactly 30 m
  CHECK(separations(crossing(at_limit * 1.0001)).empty());
  const auto v = separations(crossing(at_limit * 0.9999));
  REQUIRE(v.size() == 1);
  CHECK(v[0].horizontal_m == Approx(30.0).epsilon(1e-3));
  CHECK(v[0].horizontal_m < 30.0);
}

TEST_CASE("overtaking on the same line: a conflict while the faster drone is within 30 m", "[fleet][check]") {
  // a at 5 m/s, b at 10 m/s starting 100 m behind: b is within 30 m from t = 14 s to t = 26 s.
  const auto v = separations(two_flights(flight("a", {{{0, 0, 90}, 0}, {{500, 0, 90}, 100}}),
                                         flight("b", {{{-100, 0, 90}, 0}, {{900, 0, 90}, 100}})));
  REQUIRE(v.size() == 1);
  CHECK(v[0].horizontal_m == Approx(0.0).margin(1e-9));
  CHECK(v[0].time_s == Approx(20.0));
  CHECK_THAT(v[0].description, Catch::Contains("0.2 min") && Catch::Contains("0.4 min"));  // 14 s to 26 s
}

TEST_CASE("a climb through a layer under a cruiser conflicts, the same climb with time to spare does not", "[fleet][check]") {
  // a cruises at 60 m over the pad at (0, 0) from t = 90 to t = 110 s (x from -100 to 100); b climbs
  // there from the ground to 120 m at 2 m/s, passing 60 m at t = 30 + dt.
  auto climb = [](double dt) {
    return two_flights(flight("a", {{{-500, 0, 60}, 50}, {{500, 0, 60}, 150}}),
                       flight("b", {{{0, 0, 0}, dt}, {{0, 0, 120}, 60 + dt}}));
  };
  const auto v = separations(climb(70.0));  // b at 60 m at t = 100 s, exactly under a
  REQUIRE(v.size() == 1);
  CHECK(v[0].horizontal_m == Approx(0.0).margin(1e-9));
  CHECK(v[0].vertical_m == Approx(0.0).margin(1e-9));
  CHECK(separations(climb(0.0)).empty());  // b is at 120 m by t = 60 s, before a comes
  // Vertical separation alone is enough: 16 m below a cruiser is clean, 14 m is not.
  CHECK(separations(two_flights(flight("a", {{{0, 0, 60}, 0}, {{1000, 0, 60}, 100}}),
                                flight("b", {{{1000, 0, 44}, 0}, {{0, 0, 44}, 100}})))
            .empty());
  CHECK(separations(two_flights(flight("a", {{{0, 0, 60}, 0}, {{1000, 0, 60}, 100}}),
                                flight("b", {{{1000, 0, 46}, 0}, {{0, 0, 46}, 100}})))
            .size() == 1);
}

TEST_CASE("pads: a double booking, a booking of a pad that does not exist, a stay without a booking", "[fleet][check]") {
  FleetInput in;
  in.rules.pad_turnaround_s = 60.0;
  in.hangar_pads = {{"H1", 1}, {"H2", 2}};
  // H1 has one pad: b lands 30 s after a left, inside a's turnaround.
  in.bookings = {{"H1", 0, "a", 0.0, 100.0}, {"H1", 0, "b", 130.0, 200.0},
                 // H2: two pads, one drone each: fine; a third on pad 2, which does not exist.
                 {"H2", 0, "a", 0.0, std::nullopt}, {"H2", 1, "b", 0.0, std::nullopt}, {"H2", 2, "c", 10.0, 20.0}};
  in.stays = {{"a", "H1", 0.0, 100.0}, {"b", "H1", 130.0, 200.0}, {"c", "H1", 500.0, 600.0}};
  const auto v = check_fleet(in);
  REQUIRE(v.size() == 3);
  int double_booked = 0, no_pad = 0, outside = 0;
  for (const auto& x : v) {
    double_booked += x.kind == FleetViolation::Kind::pad_double_booked;
    no_pad += x.kind == FleetViolation::Kind::no_such_pad;
    outside += x.kind == FleetViolation::Kind::stay_outside_booking;
    if (x.kind == FleetViolation::Kind::pad_double_booked) CHECK_THAT(x.description, Catch::Contains("pad 0 of H1") && Catch::Contains("a (") && Catch::Contains("b ("));
    if (x.kind == FleetViolation::Kind::no_such_pad) CHECK_THAT(x.description, Catch::Contains("pad 2 of H2") && Catch::Contains("2 pad(s)"));
  }
  CHECK(double_booked == 1);
  CHECK(no_pad == 1);
  CHECK(outside == 1);
  // b 61 s after a: clean.
  in.bookings[1].from_s = 161.0;
  in.stays[1].from_s = 161.0;
  in.bookings.pop_back();
  in.stays.pop_back();
  CHECK(check_fleet(in).empty());
}

TEST_CASE("the delay that clears a crossing is the end of the interval of conflicting delays", "[fleet][check]") {
  // p east along y = 0, q north along x = 500, both at 10 m/s, meeting at (500, 0) at 50 s. Flown d
  // later, p is 10 d behind: closest 50 d^2 m^2 at 5 d m; under 30 m while d < sqrt(18) s.
  const FleetRules rules;
  const SegmentMotion p{{0, 0, 60}, {1000, 0, 60}, 0, 100};
  const SegmentMotion q{{500, -500, 60}, {500, 500, 60}, 0, 100};
  const double d = delay_past(p, q, rules);
  CHECK(d == Approx(std::sqrt(18.0)).margin(0.003));
  CHECK(d >= std::sqrt(18.0));
  CHECK_FALSE(segment_conflict({p.a, p.b, p.t0 + d, p.t1 + d}, q, rules));
  CHECK(segment_conflict({p.a, p.b, p.t0 + 4.24, p.t1 + 4.24}, q, rules));
  // Already clear: no delay; on another layer, too.
  CHECK(delay_past({p.a, p.b, 10, 110}, q, rules) == 0.0);
  CHECK(delay_past({{0, 0, 90}, {1000, 0, 90}, 0, 100}, q, rules) == 0.0);
}

TEST_CASE("the delays at which a crossing conflicts: the known interval, and the buffer's check on it", "[fleet][check][buffer]") {
  // As above: under 30 m while |d| < sqrt(18) s, early or late.
  const FleetRules rules;
  const SegmentMotion p{{0, 0, 60}, {1000, 0, 60}, 0, 100};
  const SegmentMotion q{{500, -500, 60}, {500, 500, 60}, 0, 100};
  const auto c = conflict_delays(p, q, rules);
  REQUIRE(c);
  CHECK(c->from_s == Approx(-std::sqrt(18.0)).margin(2e-6));
  CHECK(c->to_s == Approx(std::sqrt(18.0)).margin(2e-6));
  // q 10 s later as planned: clear, but within a buffer of 10 s it is not (d in (10 - 4.24, 10 + 4.24)).
  const SegmentMotion later{q.a, q.b, 10, 110};
  CHECK_FALSE(segment_conflict(p, later, rules));
  const auto shifted = conflict_delays(p, later, rules);
  REQUIRE(shifted);
  CHECK(shifted->from_s == Approx(10.0 - std::sqrt(18.0)).margin(2e-6));
  FleetRules buffered = rules;
  buffered.time_buffer_s = 5.0;
  CHECK_FALSE(conflict_within_buffer(p, later, buffered));
  buffered.time_buffer_s = 6.0;
  const auto within = conflict_within_buffer(p, later, buffered);
  REQUIRE(within);
  CHECK(within->delay_s > 10.0 - std::sqrt(18.0));
  CHECK(within->delay_s <= 6.0);
  CHECK(within->encounter.horizontal_m < 30.0);
  // The delay that clears it with the buffer: past the interval's end by the buffer.
  CHECK(delay_past(p, later, buffered) == Approx(10.0 + std::sqrt(18.0) + 6.0).margin(0.003));
  // Another layer: no delay brings them closer than 15 m vertically.
  CHECK_FALSE(conflict_delays({{0, 0, 90}, {1000, 0, 90}, 0, 100}, q, rules));
}

TEST_CASE("conflict_delays agrees with segment_conflict delay by delay on random pairs", "[fleet][check][buffer][property]") {
  Rng rng(2027);
  const FleetRules rules;
  int met = 0;
  for (int round = 0; round < 300; ++round) {
    auto point = [&] { return Vec3{rng.uniform() * 300.0, rng.uniform() * 300.0, 30.0 + rng.uniform() * 40.0}; };
    const Vec3 a = point(), b = point(), c = point(), d = point();
    const double t0 = rng.uniform() * 60.0, t1 = t0 + 1.0 + rng.uniform() * 60.0;
    const double u0 = rng.uniform() * 60.0, u1 = u0 + 1.0 + rng.uniform() * 60.0;
    const SegmentMotion p{a, b, t0, t1}, q{c, d, u0, u1};
    const auto found = conflict_delays(p, q, rules);
    // Every delay on a fine grid: inside the interval a conflict, outside none (the grid steps off
    // the ends by more than the interval's precision).
    bool any = false;
    for (double delay = -130.0; delay <= 130.0; delay += 0.37) {
      const bool conflict = segment_conflict({a, b, t0 + delay, t1 + delay}, q, rules).has_value();
      any = any || conflict;
      INFO("round " << round << ", delay " << delay);
      if (found && delay > found->from_s + 1e-5 && delay < found->to_s - 1e-5) CHECK(conflict);
      if (!found || delay < found->from_s - 1e-5 || delay > found->to_s + 1e-5) CHECK_FALSE(conflict);
    }
    met += any;
  }
  CHECK(met > 50);
}

TEST_CASE("with a time buffer, pads and flights closer in time than the buffer are violations of it", "[fleet][check][buffer]") {
  FleetInput in;
  in.rules.time_buffer_s = 30.0;
  in.hangar_pads = {{"A", 1}};
  // Free at 160 s (100 + the 60 s turnaround): a landing at 180 s is 20 s after, less than the buffer.
  in.bookings = {{"A", 0, "1", 0.0, 100.0}, {"A", 0, "2", 180.0, 300.0}};
  std::vector<FleetViolation> v = check_fleet(in);
  REQUIRE(v.size() == 1);
  CHECK(v[0].kind == FleetViolation::Kind::time_buffer);
  CHECK(v[0].missions == std::vector<std::string>{"1", "2"});
  in.bookings[1].from_s = 190.0;  // exactly the buffer: clean
  CHECK(check_fleet(in).empty());
  // Two crossings 10 s apart: clean without a buffer, a violation of one of 6 s.
  FleetInput air = two_flights(flight("1", {{{0, 0, 60}, 0}, {{1000, 0, 60}, 100}}), flight("2", {{{500, -500, 60}, 10}, {{500, 500, 60}, 110}}));
  CHECK(check_fleet(air).empty());
  air.rules.time_buffer_s = 6.0;
  v = check_fleet(air);
  REQUIRE(v.size() == 1);
  CHECK(v[0].kind == FleetViolation::Kind::time_buffer);
  CHECK(v[0].horizontal_m < 30.0);
  air.rules.time_buffer_s = 5.0;
  CHECK(check_fleet(air).empty());
}
