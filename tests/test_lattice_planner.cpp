#include <catch2/catch.hpp>

#include <thread>
#include <vector>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/lattice_moves.h"
#include "hangarplan/planning/lattice_planner.h"
#include "hangarplan/planning/optimal_planner.h"
#include "support/box_layer.h"
#include "support/brute_force_grid.h"

using namespace hp;

namespace {

constexpr double kCell = 1000.0;
Vec2 centre(int row, int col) { return {(col + 0.5) * kCell, (row + 0.5) * kCell}; }

GridWorld world_of(int rows, int cols, const std::vector<Cell>& blocked) {
  std::vector<int> h(static_cast<std::size_t>(rows) * cols, 0);
  for (Cell c : blocked) h[static_cast<std::size_t>(c.row) * cols + c.col] = 30;
  return GridWorld(rows, cols, kCell, h);
}

GridWorld random_world(Rng& rng, int n, double share) {
  std::vector<int> h(static_cast<std::size_t>(n) * n, 0);
  for (int& x : h) x = rng.uniform() < share ? 30 : 0;
  return GridWorld(n, n, kCell, h);
}

bool path_free(const GridWorld& w, const std::vector<Vec2>& path) {
  const CellMask mask = w.blocked_at(30);
  for (std::size_t k = 1; k < path.size(); ++k)
    if (test::brute_force_crosses(mask, w.to_grid_units(path[k - 1]), w.to_grid_units(path[k]))) return false;
  return true;
}

LegSolution lattice_leg(const LayerSpace& space, Vec2 a, Vec2 b) {
  LatticePlanner planner(space);
  return planner.solve({a, b, 0}, Termination(100000000, 600.0));
}

}  // namespace

TEST_CASE("lattice: known shortest paths on hand-made maps", "[lattice]") {
  SECTION("an empty map: the straight line") {
    const GridWorld w = world_of(5, 5, {});
    const GridLayerSpace space(w, 30);
    const LegSolution s = lattice_leg(space, centre(0, 0), centre(4, 3));
    REQUIRE(s.solved);
    CHECK(s.path == std::vector<Vec2>{centre(0, 0), centre(4, 3)});
    CHECK(s.length_m == Approx(5 * kCell));
  }
  SECTION("round one blocked cell, pulled taut onto its corner") {
    const GridWorld w = world_of(3, 3, {{1, 1}});
    const GridLayerSpace space(w, 30);
    const LegSolution s = lattice_leg(space, centre(0, 0), centre(2, 2));
    REQUIRE(s.solved);
    CHECK(s.length_m == Approx(2 * std::hypot(0.5, 1.5) * kCell).epsilon(1e-3));
    CHECK(path_free(w, s.path));
  }
  SECTION("a wall with one gap: through the gap") {
    std::vector<Cell> wall;
    for (int c = 0; c < 9; ++c)
      if (c != 7) wall.push_back({4, c});
    const GridWorld w = world_of(9, 9, wall);
    const GridLayerSpace space(w, 30);
    const LegSolution s = lattice_leg(space, centre(0, 1), centre(8, 1));
    REQUIRE(s.solved);
    CHECK(path_free(w, s.path));
    OptimalPlanner exact(space);
    CHECK(s.length_m == Approx(exact.solve({centre(0, 1), centre(8, 1), 0}, Termination(10000000)).length_m).epsilon(1e-3));
  }
  SECTION("a wall across the whole map: no path, and the search says it ran to the end") {
    // On the grid a path may run along edges between blocked cells, so nothing there is walled in.
    const test::BoxLayer space(30.0, {{900.0, -1001.0}, {1100.0, 1001.0}});
    const LegSolution s = lattice_leg(space, {-500.0, 0.0}, {2500.0, 0.0});
    CHECK_FALSE(s.solved);
    CHECK(s.stopped_by == StopReason::completed);
    CHECK(s.iterations > 0);
    OptimalPlanner exact(space);
    CHECK_FALSE(exact.solve({{-500.0, 0.0}, {2500.0, 0.0}, 0}, Termination(10000000)).solved);
    // A box with room round it: the path goes round.
    const test::BoxLayer open(30.0, {{900.0, -500.0}, {1100.0, 500.0}});
    const LegSolution round = lattice_leg(open, {-500.0, 0.0}, {2500.0, 0.0});
    REQUIRE(round.solved);
    CHECK(round.length_m == Approx(2 * std::hypot(1500.0, 500.0) - 0.0).epsilon(0.07));
  }
}

TEST_CASE("lattice: a path whenever the exact planner has one, collision-free, within the lattice's bound of the optimum",
          "[lattice][property]") {
  Rng rng(2024);
  int solved = 0;
  for (int round = 0; round < 60; ++round) {
    const int n = 8 + static_cast<int>(rng.below(17));
    const GridWorld w = random_world(rng, n, 0.2 + 0.25 * rng.uniform());
    const GridLayerSpace space(w, 30);
    const Vec2 a{rng.uniform() * n * kCell, rng.uniform() * n * kCell}, b{rng.uniform() * n * kCell, rng.uniform() * n * kCell};
    if (!space.segment_free(a, a) || !space.segment_free(b, b)) continue;  // an end inside a building
    INFO("round " << round);
    OptimalPlanner exact(space);
    const LegSolution best = exact.solve({a, b, 0}, Termination(100000000, 600.0));
    const LegSolution s = lattice_leg(space, a, b);
    REQUIRE(best.stopped_by == StopReason::completed);
    CHECK(s.solved == best.solved);
    if (!s.solved) continue;
    ++solved;
    CHECK(path_free(w, s.path));
    CHECK(s.path.front() == a);
    CHECK(s.path.back() == b);
    CHECK(s.length_m == Approx(polyline_length(s.path)));
    CHECK(s.length_m >= best.length_m * (1 - 1e-8));  // sums of many short pieces round differently
    // Never longer than the shortest 8-connected lattice path it pulls tight.
    CHECK(s.length_m <= exact.lattice_path({a, b, 0}, Termination(100000000, 600.0)).length_m * (1 + 1e-5));
  }
  CHECK(solved > 25);
}

TEST_CASE("lattice: the same path every time, and the move table the same bits built on every core as tested one by one",
          "[lattice][determinism][threads]") {
  Rng rng(77);
  const GridWorld w = random_world(rng, 40, 0.3);
  const GridLayerSpace space(w, 30);
  const Lattice& lattice = space.lattice();
  // Two threads ask for the table at once: one builds it, both get the same.
  const LatticeMoves* seen[2] = {nullptr, nullptr};
  std::thread other([&] { seen[1] = &space.lattice_moves(); });
  seen[0] = &space.lattice_moves();
  other.join();
  REQUIRE(seen[0] == seen[1]);
  for (int j = 0; j <= lattice.ny; ++j)
    for (int i = 0; i <= lattice.nx; ++i)
      for (int d = 0; d < 8; ++d) {
        const LatticeIndex m{i + kLatticeMoves[d].i, j + kLatticeMoves[d].j};
        const bool free = lattice.contains(m) && space.segment_free(lattice.point({i, j}), lattice.point(m));
        INFO(i << "," << j << " move " << d);
        REQUIRE(((seen[0]->free_moves(lattice.key({i, j})) >> d) & 1u) == (free ? 1u : 0u));
      }
  const LegSolution a = lattice_leg(space, centre(0, 0), centre(39, 39)), b = lattice_leg(space, centre(0, 0), centre(39, 39));
  CHECK(a.solved == b.solved);
  CHECK(a.path == b.path);
}
