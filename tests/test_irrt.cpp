#include <catch2/catch.hpp>

#include <cmath>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/irrt.h"
#include "hangarplan/planning/optimal_planner.h"
#include "hangarplan/planning/path_shortcut.h"
#include "support/box_layer.h"
#include "support/brute_force_grid.h"

using namespace hp;

namespace {

constexpr double kCell = 1000.0;

GridWorld world_with(int n, std::initializer_list<Cell> buildings, int height = 30) {
  std::vector<int> h(static_cast<std::size_t>(n) * n, 0);
  for (Cell c : buildings) h[static_cast<std::size_t>(c.row) * n + c.col] = height;
  return GridWorld(n, n, kCell, h);
}

Vec2 centre(int row, int col) { return {(col + 0.5) * kCell, (row + 0.5) * kCell}; }

LegSolution run(const GridLayerSpace& space, Vec2 a, Vec2 b, std::uint64_t seed, IrrtParams params = {}) {
  Irrt irrt(space, params);
  return irrt.solve({a, b, seed}, Termination(200000));
}

// Checks the path with the independent per-cell implementation.
void require_free(const GridWorld& world, const CellMask& mask, const LegSolution& s, Vec2 a, Vec2 b) {
  REQUIRE(s.solved);
  REQUIRE(s.path.front() == a);
  REQUIRE(s.path.back() == b);
  for (std::size_t k = 1; k < s.path.size(); ++k)
    REQUIRE_FALSE(test::brute_force_crosses(mask, world.to_grid_units(s.path[k - 1]), world.to_grid_units(s.path[k])));
}

}  // namespace

TEST_CASE("IRRT on an empty map finds the straight diagonal", "[irrt]") {
  const GridWorld w = world_with(10, {});
  const GridLayerSpace space(w, 30);
  const auto s = run(space, centre(0, 0), centre(9, 9), 1);
  require_free(w, space.blocked(), s, centre(0, 0), centre(9, 9));
  CHECK(s.length_m == Approx(9 * std::sqrt(2.0) * kCell).epsilon(1e-9));
}

TEST_CASE("IRRT bends round a blocked cell at its corner", "[irrt]") {
  // The straight line from centre (0,0) to centre (2,2) runs through the blocked (1,1); the shortest
  // path touches its corner (1,2) (or (2,1)): 2 * sqrt(0.5^2 + 1.5^2) cells.
  const GridWorld w = world_with(3, {{1, 1}});
  const GridLayerSpace space(w, 30);
  const Vec2 a = centre(0, 0), b = centre(2, 2);
  const double optimum = 2 * std::hypot(0.5, 1.5) * kCell;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto s = run(space, a, b, seed);
    require_free(w, space.blocked(), s, a, b);
    CHECK(s.length_m >= optimum - 1e-6);
    CHECK(s.length_m <= 1.12 * optimum);
  }
}

TEST_CASE("IRRT crosses a wall along a grid line between its cells, as the edge rule allows", "[irrt]") {
  // Column 5 blocked in rows 0..8 of a 10 x 10 map. From row 7 to row 7 across it, the shortest path
  // runs along the edge y = 8 between two wall cells: via (5, 8) and (6, 8).
  std::vector<int> h(100, 0);
  for (int r = 0; r <= 8; ++r) h[r * 10 + 5] = 60;
  const GridWorld w(10, 10, kCell, h);
  const GridLayerSpace space(w, 30);
  const Vec2 a = centre(7, 2), b = centre(7, 8);
  const double optimum = (2 * std::hypot(2.5, 0.5) + 1.0) * kCell;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto s = run(space, a, b, seed);
    require_free(w, space.blocked(), s, a, b);
    CHECK(s.length_m >= optimum - 1e-6);
    CHECK(s.length_m <= 1.12 * optimum);
  }
  // At 90 m the wall (60 m) is no obstacle; IRRT stays on the lattice, so it is a little longer than
  // the straight 6 cells, but never shorter.
  const GridLayerSpace high(w, 90);
  const auto straight = run(high, a, b, 1);
  CHECK(straight.length_m >= 6 * kCell);
  CHECK(straight.length_m <= 1.07 * 6 * kCell);
}

TEST_CASE("IRRT passes between blocked cells that share only a corner", "[irrt]") {
  // A diagonal wall across the whole map: the only way across is through its corners.
  std::vector<int> h(100, 0);
  for (int k = 0; k < 10; ++k) h[k * 10 + k] = 30;
  const GridWorld w(10, 10, kCell, h);
  const GridLayerSpace space(w, 30);
  const Vec2 a = centre(0, 5), b = centre(5, 0);  // the straight line runs through the corner (3, 3)
  const auto s = run(space, a, b, 11);
  require_free(w, space.blocked(), s, a, b);
  CHECK(s.length_m <= 1.1 * distance(a, b));
}

TEST_CASE("IRRT is reproducible from its seed", "[irrt]") {
  Rng rng(5);
  std::vector<int> h(400, 0);
  for (int& x : h) x = rng.uniform() < 0.25 ? 30 : 0;
  h[0] = h[399] = 0;
  const GridWorld w(20, 20, kCell, h);
  const GridLayerSpace space(w, 30);
  const auto first = run(space, centre(0, 0), centre(19, 19), 42);
  const auto again = run(space, centre(0, 0), centre(19, 19), 42);
  REQUIRE(first.solved);
  CHECK(first.path == again.path);
  CHECK(first.iterations == again.iterations);
}

TEST_CASE("IRRT paths on random maps are collision-free and no shorter than the straight line", "[irrt][property]") {
  Rng rng(2024);
  for (int round = 0; round < 25; ++round) {
    std::vector<int> h(400, 0);
    for (int& x : h) x = rng.uniform() < 0.3 ? 30 : 0;
    const Cell a{static_cast<int>(rng.below(20)), static_cast<int>(rng.below(20))};
    const Cell b{static_cast<int>(rng.below(20)), static_cast<int>(rng.below(20))};
    if (a == b) continue;
    h[a.row * 20 + a.col] = h[b.row * 20 + b.col] = 0;
    const GridWorld w(20, 20, kCell, h);
    const GridLayerSpace space(w, 30);
    const auto s = run(space, centre(a.row, a.col), centre(b.row, b.col), round);
    require_free(w, space.blocked(), s, centre(a.row, a.col), centre(b.row, b.col));
    CHECK(s.length_m >= distance(centre(a.row, a.col), centre(b.row, b.col)) - 1e-6);
  }
}

TEST_CASE("the goal probability follows the corridor's blocked ratio", "[irrt]") {
  const GridWorld w = world_with(4, {});
  const GridLayerSpace space(w, 30);
  const Irrt irrt(space);
  CHECK(irrt.goal_probability(0.0) == 0.1);
  CHECK(irrt.goal_probability(0.2) == 0.2);
  CHECK(irrt.goal_probability(0.29) == 0.2);
  CHECK(irrt.goal_probability(0.3) == 0.3);
  CHECK(irrt.goal_probability(0.9) == 0.3);
}

TEST_CASE("the blocked ratio counts the cells whose centres are in the rectangle", "[layer_space]") {
  const GridWorld w = world_with(4, {{0, 0}, {1, 1}, {3, 3}});
  const GridLayerSpace space(w, 30);
  // From the centre of (0,0) to the centre of (1,2): 2 x 3 cells, two blocked.
  CHECK(space.blocked_ratio(bounding_rect(centre(0, 0), centre(1, 2))) == Approx(2.0 / 6.0));
  CHECK(space.blocked_ratio(bounding_rect(centre(2, 2), centre(2, 2))) == 0.0);
  CHECK(space.blocked_ratio(bounding_rect(centre(3, 3), centre(3, 3))) == 1.0);
}

TEST_CASE("IRRT widens its sampling box when the way on leaves it, where it used to answer no path", "[irrt]") {
  // A wall 100 m thick across x 950..1050 m from below the map to y 700 m: from (0, 0) to (2000, 0) the
  // only way is over its end, 700 m north, far outside the start-goal box padded by two steps (300 m).
  const test::BoxLayer wall(30.0, {{950.0, -5000.0}, {1050.0, 700.0}});
  const Vec2 a{0.0, 0.0}, b{2000.0, 0.0};
  OptimalPlanner exact(wall);
  const LegSolution best = exact.solve({a, b, 1}, Termination(1000000));
  REQUIRE(best.solved);
  const double over_the_wall_m = 2.0 * std::hypot(950.0, 700.0) + 100.0;
  CHECK(best.length_m >= over_the_wall_m);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Irrt irrt(wall);
    const LegSolution s = irrt.solve({a, b, seed}, Termination(200000));
    INFO("seed " << seed);
    REQUIRE(s.solved);
    for (std::size_t k = 1; k < s.path.size(); ++k) CHECK(wall.segment_free(s.path[k - 1], s.path[k]));
    // The shortest way is over the wall's two corners; the exact planner bends at lattice corners
    // (an upper bound off the lattice), IRRT's path pulled tight comes within a metre of the corners.
    CHECK(s.length_m >= over_the_wall_m - 1e-6);
    CHECK(s.length_m <= over_the_wall_m + 1.0);
    CHECK(s.length_m <= best.length_m);
  }
  // Never widened, it cannot get round.
  IrrtParams boxed;
  boxed.widen_after_steps = 1000000;
  Irrt irrt(wall, boxed);
  CHECK_FALSE(irrt.solve({a, b, 1}, Termination(200000)).solved);
}

TEST_CASE("a path pulled tight comes to the taut path round a box's corners, never longer, every segment free", "[irrt][shortcut]") {
  // Over the box x 500..1500, y -200..200 from (0, 0) to (2000, 0): the taut path bends at (500, 200)
  // and (1500, 200). A detour far north keeps its corners under shortcutting alone (neither jump
  // clears the box).
  const test::BoxLayer box(30.0, {{500.0, -200.0}, {1500.0, 200.0}});
  const std::vector<Vec2> detour{{0, 0}, {0, 600}, {2000, 600}, {2000, 0}};
  const double taut_m = 2.0 * std::hypot(500.0, 200.0) + 1000.0;
  CHECK(polyline_length(shortcut_path(box, detour)) == Approx(3200.0));
  const std::vector<Vec2> tight = tighten_path(box, detour);
  CHECK(tight.front() == detour.front());
  CHECK(tight.back() == detour.back());
  for (std::size_t k = 1; k < tight.size(); ++k) CHECK(box.segment_free(tight[k - 1], tight[k]));
  CHECK(polyline_length(tight) >= taut_m - 1e-9);
  CHECK(polyline_length(tight) <= taut_m + 1.0);
  // A path that is taut already stays as it is; one of a single segment too.
  CHECK(tighten_path(box, {{0, 0}, {0, 600}}) == std::vector<Vec2>{{0, 0}, {0, 600}});
  const std::vector<Vec2> taut{{0, 0}, {500, 200}, {1500, 200}, {2000, 0}};
  CHECK(polyline_length(tighten_path(box, taut)) == Approx(taut_m));
}
