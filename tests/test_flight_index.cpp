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

// Traffic on the layers 30, 60, 90 and 120 m (two vertical separations apart), with climbs between
// them and at the hangars, long straight legs and short lattice steps, and drones hovering.
SegmentMotion layered_segment(Rng& rng) {
  const double layer = 30.0 * static_cast<double>(1 + static_cast<int>(rng.uniform() * 4.0));
  const Vec3 a{rng.uniform() * 3000.0, rng.uniform() * 3000.0, layer};
  const double kind = rng.uniform();
  const double t0 = rng.uniform() * 2000.0;
  if (kind < 0.15) return {a, {a.x, a.y, rng.uniform() < 0.5 ? 0.0 : 30.0 * static_cast<double>(1 + static_cast<int>(rng.uniform() * 4.0))}, t0, t0 + 6.0};
  if (kind < 0.25) return {a, a, t0, t0 + rng.uniform() * 120.0};
  const double heading = rng.uniform() * 6.283185307179586;
  const double length = kind < 0.6 ? 5.0 + rng.uniform() * 20.0 : rng.uniform() * 2500.0;
  const Vec3 b{a.x + length * std::cos(heading), a.y + length * std::sin(heading), layer};
  return {a, b, t0, t0 + length / 15.0};
}

// The first reserved segment a query conflicts with, by the buffered rule (which is segment_conflict's
// with no buffer), scanning all of them in order.
std::optional<FlightIndex::Conflict> scan(const std::vector<SegmentMotion>& all, const SegmentMotion& m, const FleetRules& rules) {
  for (const SegmentMotion& r : all)
    if (r.t0 <= m.t1 + rules.time_buffer_s && m.t0 - rules.time_buffer_s <= r.t1)
      if (auto c = conflict_within_buffer(m, r, rules)) return FlightIndex::Conflict{r, c->encounter};
  return std::nullopt;
}

bool same_segment(const SegmentMotion& p, const SegmentMotion& q) { return p.a == q.a && p.b == q.b && p.t0 == q.t0 && p.t1 == q.t1; }

// Asks the index and the scan of all reserved segments about m: the same answer. Whether m conflicts.
bool ask_both(const FlightIndex& index, const std::vector<SegmentMotion>& all, const SegmentMotion& m, const FleetRules& rules) {
  const auto expected = scan(all, m, rules);
  const auto found = index.first_conflict(m);
  REQUIRE(found.has_value() == expected.has_value());
  if (!expected) return false;
  CHECK(same_segment(found->reserved, expected->reserved));
  CHECK(found->encounter.from_s == expected->encounter.from_s);
  CHECK(found->encounter.to_s == expected->encounter.to_s);
  CHECK(found->encounter.horizontal_m == expected->encounter.horizontal_m);
  return true;
}

// Reserves `reserved` segments of the traffic, then asks `queries` more of the index and of the scan:
// the same answer every time. How many queries met a conflict.
int compare_with_scan(const FleetRules& rules, double bin_s, double cell_m, SegmentMotion (*traffic)(Rng&), std::uint64_t seed, int reserved,
                      int queries) {
  Rng rng(seed);
  FlightIndex index(rules, bin_s, cell_m);
  std::vector<SegmentMotion> all;
  for (int k = 0; k < reserved; ++k) {
    const SegmentMotion m = traffic(rng);
    all.push_back(m);
    index.add(m);
  }
  int conflicts = 0;
  for (int q = 0; q < queries; ++q) conflicts += ask_both(index, all, traffic(rng), rules);
  return conflicts;
}

}  // namespace

TEST_CASE("the flight index finds the same first conflict as a scan of every reserved segment", "[fleet][index]") {
  const FleetRules rules{100.0, 15.0, 60.0};
  for (const auto& [bin_s, cell_m] : {std::pair{60.0, 1000.0}, std::pair{7.0, 90.0}, std::pair{1000.0, 50000.0}})
    CHECK(compare_with_scan(rules, bin_s, cell_m, random_segment, 42, 400, 2000) > 30);  // the traffic is dense enough to test something
}

TEST_CASE("the flight index agrees with the scan on layered traffic, with and without a time buffer", "[fleet][index]") {
  for (const double buffer_s : {0.0, 20.0})
    for (const auto& [bin_s, cell_m] : {std::pair{30.0, 400.0}, std::pair{5.0, 40.0}, std::pair{900.0, 20000.0}})
      CHECK(compare_with_scan({30.0, 15.0, 60.0, buffer_s}, bin_s, cell_m, layered_segment, 7, 3000, 3000) > 100);
}

TEST_CASE("the flight index keeps drones one layer apart out of each other's lists but not a climb", "[fleet][index]") {
  // Two drones crossing at 30 m and 60 m are separated (30 m apart, the separation 15 m); a third
  // climbing from 30 m to 60 m through the crossing is not.
  const FleetRules rules{30.0, 15.0, 60.0, 0.0};
  FlightIndex index(rules);
  index.add({{0.0, 500.0, 30.0}, {1000.0, 500.0, 30.0}, 0.0, 100.0});
  CHECK_FALSE(index.first_conflict({{500.0, 0.0, 60.0}, {500.0, 1000.0, 60.0}, 0.0, 100.0}));
  CHECK_FALSE(index.first_conflict({{500.0, 0.0, 45.0}, {500.0, 1000.0, 45.0}, 0.0, 100.0}));  // exactly the vertical separation
  CHECK(index.first_conflict({{500.0, 0.0, 44.9}, {500.0, 1000.0, 44.9}, 0.0, 100.0}));
  CHECK(index.first_conflict({{500.0, 500.0, 0.0}, {500.0, 500.0, 60.0}, 45.0, 55.0}));
}

namespace {

// Sparse traffic: segments over 200 km x 200 km and 8 h, a few kilometres long, on the layers.
SegmentMotion sparse_segment(Rng& rng) {
  const double layer = 30.0 * static_cast<double>(1 + static_cast<int>(rng.uniform() * 4.0));
  const Vec3 a{rng.uniform() * 200000.0, rng.uniform() * 200000.0, layer};
  const double heading = rng.uniform() * 6.283185307179586;
  const double length = rng.uniform() * 4000.0;
  const double t0 = rng.uniform() * 28800.0;
  return {a, {a.x + length * std::cos(heading), a.y + length * std::sin(heading), layer}, t0, t0 + length / 10.0};
}

// A query near a reserved segment: shifted by up to the separation across and half a minute, so
// that many of them conflict.
SegmentMotion near(const SegmentMotion& r, Rng& rng) {
  const Vec3 d{(rng.uniform() - 0.5) * 60.0, (rng.uniform() - 0.5) * 60.0, 0.0};
  const double dt = (rng.uniform() - 0.5) * 60.0;
  return {r.a + d, r.b + d, r.t0 + dt, r.t1 + dt};
}

}  // namespace

TEST_CASE("the flight index coarsens its keys on sparse traffic, finer again where it crowds, and answers as the scan does", "[fleet][index]") {
  const FleetRules rules{30.0, 15.0, 60.0, 10.0};
  Rng rng(5);
  FlightIndex index(rules);
  std::vector<SegmentMotion> all;
  auto reserve = [&](const SegmentMotion& m) {
    all.push_back(m);
    index.add(m);
  };
  auto agree = [&] {
    int conflicts = 0;
    for (int q = 0; q < 1500; ++q) {
      const SegmentMotion m = q % 2 ? sparse_segment(rng) : near(all[static_cast<std::size_t>(rng.uniform() * static_cast<double>(all.size()))], rng);
      conflicts += ask_both(index, all, m, rules);
    }
    return conflicts;
  };
  for (int k = 0; k < 9000; ++k) reserve(sparse_segment(rng));
  CHECK(index.bin_s() > 30.0);  // looked at after 4 096 and 8 192 segments: nearly every key was a bucket of its own
  CHECK(index.cell_m() / index.bin_s() == 400.0 / 30.0);
  const double sparse_bin_s = index.bin_s();
  CHECK(agree() > 200);
  // A rush in 3 km x 3 km over half an hour: the buckets crowd, and the next review makes them finer.
  while (all.size() < 16384) reserve(layered_segment(rng));
  CHECK(index.bin_s() < sparse_bin_s);
  CHECK(index.bin_s() >= 30.0);
  CHECK(agree() > 200);
}
