#include <catch2/catch.hpp>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/flight_index.h"

// The index only narrows the candidates: on random traffic it finds exactly the first conflicting
// segment a scan of all of them finds, at any bin and cell size.

using namespace hp;

namespace {

SegmentMotion random_segment(Rng& rng) {
  const Vec3 a{rng.uniform() * 5000.0 - 1000.0, rng.uniform() * 5000.0 - 1000.0, rng.uniform() * 120.0};
  const double heading = rng.uniform() * 6.283185307179586;
  const double length = rng.uniform() < 0.2 ? 0.0 : rng.uniform() * 3000.0;
  const Vec3 b = rng.uniform() < 0.2 ? Vec3{a.x, a.y, rng.uniform() * 120.0}  // a climb or descent
                                      : Vec3{a.x + length * std::cos(heading), a.y + length * std::sin(heading), a.z};
  const double t0 = rng.uniform() * 3000.0;
  return {a, b, t0, t0 + distance(a, b) / 10.0};
}

std::optional<Encounter> scan(const std::vector<SegmentMotion>& all, const SegmentMotion& m, const FleetRules& rules) {
  for (const SegmentMotion& r : all)
    if (r.t0 <= m.t1 && m.t0 <= r.t1)
      if (auto e = segment_conflict(m, r, rules)) return e;
  return std::nullopt;
}

}  // namespace

TEST_CASE("the flight index finds the same first conflict as a scan of every reserved segment", "[fleet][index]") {
  const FleetRules rules{100.0, 15.0, 60.0};
  for (const auto& [bin_s, cell_m] : {std::pair{60.0, 1000.0}, std::pair{7.0, 90.0}, std::pair{1000.0, 50000.0}}) {
    Rng rng(42);
    FlightIndex index(rules, bin_s, cell_m);
    std::vector<SegmentMotion> all;
    for (int k = 0; k < 400; ++k) {
      const SegmentMotion m = random_segment(rng);
      all.push_back(m);
      index.add(m);
    }
    int conflicts = 0;
    for (int q = 0; q < 2000; ++q) {
      const SegmentMotion m = random_segment(rng);
      const auto expected = scan(all, m, rules);
      const auto found = index.first_conflict(m);
      REQUIRE(found.has_value() == expected.has_value());
      if (!expected) continue;
      ++conflicts;
      CHECK(found->encounter.from_s == expected->from_s);
      CHECK(found->encounter.to_s == expected->to_s);
      CHECK(found->encounter.horizontal_m == expected->horizontal_m);
    }
    CHECK(conflicts > 30);  // the traffic is dense enough to test something
  }
}
