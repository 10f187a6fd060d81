#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/store/write_scope.h"

// A PostgreSQL writer books under its scope's locks alone: two routes that could meet must have a
// key in common that one of them takes exclusive (so that one waits for the other), and routes apart
// in time, though they cross, need not.

using namespace hp;

namespace {

bool in(const std::vector<std::int64_t>& keys, std::int64_t k) { return std::binary_search(keys.begin(), keys.end(), k); }

// Whether one of the two writers waits for the other.
bool meet(const WriteScope& a, const WriteScope& b) {
  for (std::int64_t k : a.keys)
    if (in(b.keys, k) || in(b.shared, k)) return true;
  return std::any_of(b.keys.begin(), b.keys.end(), [&](std::int64_t k) { return in(a.shared, k); });
}

RouteFootprint flying(const SegmentMotion& m) { return {{}, {}, {m}}; }

// A segment over a few squares and periods, often on a square's edge, sometimes hovering.
SegmentMotion random_flight(Rng& rng) {
  const Vec3 a{std::round(rng.uniform() * 6.0) * 1000.0 + (rng.uniform() - 0.5) * 60.0, rng.uniform() * 6000.0, 30.0 * (1 + static_cast<int>(rng.uniform() * 2.0))};
  const double length = rng.uniform() < 0.15 ? 0.0 : rng.uniform() * 5000.0;
  const double heading = rng.uniform() * 6.283185307179586;
  const Vec3 b{a.x + length * std::cos(heading), a.y + length * std::sin(heading), a.z};
  const double t0 = rng.uniform() * 3000.0;
  return {a, b, t0, t0 + (length > 0.0 ? length / 10.0 : rng.uniform() * 900.0)};
}

// A flight crossing m's path near where m is at some time, near that time: about half conflict.
SegmentMotion crossing(const SegmentMotion& m, Rng& rng) {
  const double u = rng.uniform();
  const Vec3 p = m.a + u * (m.b - m.a) + Vec3{(rng.uniform() - 0.5) * 150.0, (rng.uniform() - 0.5) * 150.0, 0.0};
  const double t = m.t0 + u * (m.t1 - m.t0) + (rng.uniform() - 0.5) * 120.0;
  const double heading = rng.uniform() * 6.283185307179586;
  const double before = rng.uniform() * 3000.0, after = rng.uniform() * 3000.0;
  const Vec3 d{std::cos(heading), std::sin(heading), 0.0};
  return {p - before * d, p + after * d, t - before / 10.0, t + after / 10.0};
}

}  // namespace

TEST_CASE("Two routes whose flights conflict always share a lock one of them takes exclusive", "[store][locks]") {
  for (const double buffer_s : {0.0, 30.0}) {
    const FleetRules rules{50.0, 15.0, 60.0, buffer_s};
    Rng rng(3);
    int conflicts = 0, apart = 0;
    for (int k = 0; k < 20000; ++k) {
      const SegmentMotion m = random_flight(rng);
      const SegmentMotion r = k % 2 ? random_flight(rng) : crossing(m, rng);
      const WriteScope a = route_scope(flying(m), {}, rules, "a"), b = route_scope(flying(r), {}, rules, "b");
      if (conflict_within_buffer(m, r, rules)) {
        ++conflicts;
        INFO("buffer " << buffer_s << " s, pair " << k);
        CHECK(meet(a, b));
      } else if (!meet(a, b)) {
        ++apart;
      }
    }
    CHECK(conflicts > 2000);  // enough pairs to test something
    CHECK(apart > 5000);      // and most that do not conflict book side by side
  }
}

TEST_CASE("Pad holds meet on their hangar within the turnaround, a stay to the end meets every later one, and crossings apart in time do not", "[store][locks]") {
  const FleetRules rules{50.0, 15.0, 60.0, 0.0};
  const std::vector<Hangar> hangars{{"A", {1000.0, 1000.0, 0.0}, 1}, {"B", {1100.0, 1000.0, 0.0}, 1}, {"C", {9000.0, 1000.0, 0.0}, 1}};
  auto holding = [](int hangar, double from_s, std::optional<double> to_s) { return RouteFootprint{{hangar}, {{from_s, to_s}}, {}}; };
  const WriteScope first = route_scope(holding(0, 0.0, 100.0), hangars, rules, "first");
  CHECK(meet(first, route_scope(holding(0, 150.0, 200.0), hangars, rules, "second")));  // within the 60 s turnaround
  CHECK(meet(first, route_scope(holding(1, 150.0, 200.0), hangars, rules, "next door")));  // the same square (a key may cover more)
  CHECK_FALSE(meet(first, route_scope(holding(2, 50.0, 200.0), hangars, rules, "far")));
  CHECK_FALSE(meet(first, route_scope(holding(0, 4000.0, 4100.0), hangars, rules, "later")));
  const WriteScope parked = route_scope(holding(0, 0.0, std::nullopt), hangars, rules, "parked");
  CHECK(meet(parked, route_scope(holding(0, 86400.0, 86500.0), hangars, rules, "next day")));
  // Two flights crossing the same point an hour apart.
  const SegmentMotion east{{0.0, 3000.0, 30.0}, {6000.0, 3000.0, 30.0}, 0.0, 600.0};
  const SegmentMotion north{{3000.0, 0.0, 30.0}, {3000.0, 6000.0, 30.0}, 3600.0, 4200.0};
  CHECK_FALSE(meet(route_scope(flying(east), {}, rules, "east"), route_scope(flying(north), {}, rules, "north")));
  const SegmentMotion soon{{3000.0, 0.0, 30.0}, {3000.0, 6000.0, 30.0}, 0.0, 600.0};
  CHECK(meet(route_scope(flying(east), {}, rules, "east"), route_scope(flying(soon), {}, rules, "soon")));
  // The same id always meets (an order booked by two bookers at once).
  CHECK(meet(route_scope(holding(0, 0.0, 1.0), hangars, rules, "x"), route_scope(holding(2, 9000.0, 9001.0), hangars, rules, "x")));
}

TEST_CASE("A scope covers another when it holds each of its keys at least as strongly", "[store][locks]") {
  const FleetRules rules{50.0, 15.0, 60.0, 0.0};
  const WriteScope a = route_scope(flying({{0.0, 0.0, 30.0}, {3000.0, 0.0, 30.0}, 0.0, 300.0}), {}, rules, "m");
  const WriteScope b = route_scope(flying({{0.0, 0.0, 30.0}, {0.0, 3000.0, 30.0}, 0.0, 300.0}), {}, rules, "m");
  const WriteScope both = joined(a, b);
  CHECK(both.covers(a));
  CHECK(both.covers(b));
  CHECK_FALSE(a.covers(b));
  CHECK(WriteScope{}.covers(a));
  CHECK_FALSE(a.covers(WriteScope{}));
  WriteScope weaker = a;
  weaker.shared.insert(weaker.shared.end(), weaker.keys.begin(), weaker.keys.end() - 1);
  weaker.keys = {weaker.keys.back()};
  std::sort(weaker.shared.begin(), weaker.shared.end());
  CHECK(a.covers(weaker));
  CHECK_FALSE(weaker.covers(a));
}
