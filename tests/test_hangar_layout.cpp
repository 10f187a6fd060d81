#include <catch2/catch.hpp>

#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/hangar_layout.h"

using namespace hp;

namespace {

std::vector<Vec2> cell_centres(int n, double cell_m) {
  std::vector<Vec2> out;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out.push_back({(c + 0.5) * cell_m, (r + 0.5) * cell_m});
  return out;
}

}  // namespace

TEST_CASE("generated hangars keep the required sites, are spaced and connected", "[layout]") {
  const auto candidates = cell_centres(50, 2000.0);
  const std::vector<std::size_t> required{1 * 50 + 39, 46 * 50 + 0, 0 * 50 + 4, 48 * 50 + 48};
  Rng rng(7);
  const auto layout = generate_hangar_layout(candidates, required, 12000.0, 20400.0, rng);
  REQUIRE(layout.error.empty());
  for (std::size_t r : required)
    CHECK(std::find(layout.sites.begin(), layout.sites.end(), r) != layout.sites.end());

  std::vector<Hangar> hangars;
  for (std::size_t k : layout.sites) hangars.push_back({std::to_string(k), {candidates[k].x, candidates[k].y, 0}});
  const HangarGraph graph(hangars, 20400.0);
  const auto reach = graph.reachable_from(0);
  CHECK(std::all_of(reach.begin(), reach.end(), [](bool b) { return b; }));
  // Every candidate lies within the spacing of some hangar (the layout is maximal), and generated
  // hangars are at least the spacing apart unless one of them is a required site or a bridge.
  for (const Vec2& c : candidates) {
    double nearest = 1e18;
    for (const Hangar& h : hangars) nearest = std::min(nearest, distance(c, h.xy()));
    CHECK(nearest < 12000.0);
  }
  int close_pairs = 0;
  for (std::size_t a = 0; a < hangars.size(); ++a)
    for (std::size_t b = a + 1; b < hangars.size(); ++b) close_pairs += distance(hangars[a].xy(), hangars[b].xy()) < 12000.0;
  CHECK(close_pairs <= 4);
  CHECK(hangars.size() > 40);
  CHECK(hangars.size() < 90);
}

TEST_CASE("the layout bridges sites that the spacing alone leaves apart", "[layout]") {
  // Two required sites 30 km apart on a line of candidates every 1 km, range 12 km, spacing 40 km:
  // dart throwing adds nothing, bridges must.
  std::vector<Vec2> line;
  for (int k = 0; k <= 30; ++k) line.push_back({k * 1000.0, 0.0});
  Rng rng(3);
  const auto layout = generate_hangar_layout(line, {0, 30}, 40000.0, 12000.0, rng);
  REQUIRE(layout.error.empty());
  CHECK(layout.sites.size() >= 4);
}

TEST_CASE("the layout reports when no bridge can connect the sites", "[layout]") {
  const std::vector<Vec2> two{{0.0, 0.0}, {50000.0, 0.0}};
  Rng rng(3);
  const auto layout = generate_hangar_layout(two, {0, 1}, 10000.0, 20000.0, rng);
  CHECK_THAT(layout.error, Catch::Contains("cannot be connected"));
}
