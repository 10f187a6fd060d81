#include <catch2/catch.hpp>

#include <queue>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/leg_library.h"
#include "hangarplan/planning/mission_planner.h"
#include "hangarplan/planning/optimal_planner.h"
#include "hangarplan/planning/planner_registry.h"
#include "support/brute_force_grid.h"

using namespace hp;

namespace {

constexpr double kCell = 1000.0;
Vec2 centre(int row, int col) { return {(col + 0.5) * kCell, (row + 0.5) * kCell}; }

std::unique_ptr<LocalPlanner> optimal_planners(const LayerSpace& s) { return make_planner(PlannerKind::optimal, s, {}); }

GridWorld world_of(int rows, int cols, std::initializer_list<Cell> blocked) {
  std::vector<int> h(static_cast<std::size_t>(rows) * cols, 0);
  for (Cell c : blocked) h[static_cast<std::size_t>(c.row) * cols + c.col] = 30;
  return GridWorld(rows, cols, kCell, h);
}

double optimum(const GridWorld& w, Vec2 a, Vec2 b) {
  const GridLayerSpace space(w, 30);
  OptimalPlanner p(space);
  const LegSolution s = p.solve({a, b, 0}, Termination(10000000));
  REQUIRE(s.solved);
  return s.length_m;
}

// Reference optimum: Dijkstra over the full visibility graph of every lattice point (no pruning),
// with the independent per-cell segment test.
double reference_optimum(const GridWorld& w, Vec2 a, Vec2 b) {
  const CellMask mask = w.blocked_at(30);
  std::vector<Vec2> nodes{a, b};
  for (int j = 0; j <= w.rows(); ++j)
    for (int i = 0; i <= w.cols(); ++i) nodes.push_back({i * kCell, j * kCell});
  std::vector<double> dist(nodes.size(), 1e300);
  std::vector<bool> done(nodes.size(), false);
  dist[0] = 0;
  for (std::size_t round = 0; round < nodes.size(); ++round) {
    std::size_t u = nodes.size();
    for (std::size_t k = 0; k < nodes.size(); ++k)
      if (!done[k] && (u == nodes.size() || dist[k] < dist[u])) u = k;
    if (u == nodes.size() || dist[u] >= 1e300) break;
    done[u] = true;
    for (std::size_t v = 0; v < nodes.size(); ++v)
      if (!done[v] && dist[u] + distance(nodes[u], nodes[v]) < dist[v] &&
          !test::brute_force_crosses(mask, w.to_grid_units(nodes[u]), w.to_grid_units(nodes[v])))
        dist[v] = dist[u] + distance(nodes[u], nodes[v]);
  }
  return dist[1];
}

bool path_free(const GridWorld& w, const std::vector<Vec2>& path) {
  const CellMask mask = w.blocked_at(30);
  for (std::size_t k = 1; k < path.size(); ++k)
    if (test::brute_force_crosses(mask, w.to_grid_units(path[k - 1]), w.to_grid_units(path[k]))) return false;
  return true;
}

GridWorld random_world(Rng& rng, int n, double share, std::vector<Cell> keep_free) {
  std::vector<int> h(static_cast<std::size_t>(n) * n, 0);
  for (int& x : h) x = rng.uniform() < share ? 30 : 0;
  for (Cell c : keep_free) h[static_cast<std::size_t>(c.row) * n + c.col] = 0;
  return GridWorld(n, n, kCell, h);
}

}  // namespace

TEST_CASE("optimal: known shortest paths on hand-made maps", "[optimal]") {
  SECTION("empty map: the straight line") {
    CHECK(optimum(world_of(5, 5, {}), centre(0, 0), centre(4, 3)) == Approx(std::hypot(3, 4) * kCell));
  }
  SECTION("bending round one blocked cell touches its corner") {
    CHECK(optimum(world_of(3, 3, {{1, 1}}), centre(0, 0), centre(2, 2)) == Approx(2 * std::hypot(0.5, 1.5) * kCell));
  }
  SECTION("running along an edge between two blocked cells") {
    std::vector<Cell> wall;
    for (int r = 0; r <= 8; ++r) wall.push_back({r, 5});
    std::vector<int> h(100, 0);
    for (Cell c : wall) h[c.row * 10 + c.col] = 30;
    const GridWorld w(10, 10, kCell, h);
    CHECK(optimum(w, centre(7, 2), centre(7, 8)) == Approx((2 * std::hypot(2.5, 0.5) + 1) * kCell));
  }
  SECTION("through the corner shared by two diagonal blocked cells") {
    std::vector<int> h(100, 0);
    for (int k = 0; k < 10; ++k) h[k * 10 + k] = 30;
    const GridWorld w(10, 10, kCell, h);
    CHECK(optimum(w, centre(0, 5), centre(5, 0)) == Approx(5 * std::sqrt(2.0) * kCell));
  }
  SECTION("along the map border past a full-height block") {
    std::vector<Cell> block;
    for (int r = 0; r < 3; ++r)
      for (int c = 1; c <= 3; ++c) block.push_back({r, c});
    std::vector<int> h(15, 0);
    for (Cell c : block) h[c.row * 5 + c.col] = 30;
    const GridWorld w(3, 5, kCell, h);
    CHECK(optimum(w, centre(0, 0), centre(0, 4)) == Approx((2 * std::hypot(0.5, 0.5) + 3) * kCell));
  }
}

TEST_CASE("optimal equals the unpruned visibility graph optimum on random maps", "[optimal][property]") {
  Rng rng(99);
  for (int round = 0; round < 30; ++round) {
    const int n = 6 + static_cast<int>(rng.below(5));
    const Cell a{static_cast<int>(rng.below(n)), static_cast<int>(rng.below(n))};
    const Cell b{static_cast<int>(rng.below(n)), static_cast<int>(rng.below(n))};
    if (a == b) continue;
    const GridWorld w = random_world(rng, n, 0.35, {a, b});
    const double fast = optimum(w, centre(a.row, a.col), centre(b.row, b.col));
    CHECK(fast == Approx(reference_optimum(w, centre(a.row, a.col), centre(b.row, b.col))).epsilon(1e-12));
  }
}

TEST_CASE("optimal scales to a 500 x 500 grid", "[optimal]") {
  // A leg across half the map's diagonal (354 km of 1 km cells, 20 % blocked); hangar legs are far
  // shorter. The search stays within the ellipse of its bound, so memory is linear in the lattice.
  Rng rng(3);
  const GridWorld w = random_world(rng, 500, 0.2, {{0, 0}, {249, 249}});
  const GridLayerSpace space(w, 30);
  OptimalPlanner p(space);
  const Vec2 a = centre(0, 0), b = centre(249, 249);
  const LegSolution s = p.solve({a, b, 0}, Termination(100000000, 600.0));
  REQUIRE(s.solved);
  CHECK(s.stopped_by == StopReason::completed);
  CHECK(path_free(w, s.path));
  CHECK(s.length_m >= distance(a, b));
  CHECK(s.length_m <= p.lattice_path({a, b, 0}, Termination(100000000), true).length_m);
  CHECK(s.length_m <= 1.01 * distance(a, b));
}

TEST_CASE("every planner's path is collision-free and no shorter than the optimum", "[planners][property]") {
  Rng rng(4242);
  PlannerParams params;
  for (int round = 0; round < 12; ++round) {
    const Cell a{static_cast<int>(rng.below(20)), static_cast<int>(rng.below(20))};
    const Cell b{static_cast<int>(rng.below(20)), static_cast<int>(rng.below(20))};
    if (a == b) continue;
    const GridWorld w = random_world(rng, 20, 0.25, {a, b});
    const GridLayerSpace space(w, 30);
    const double best = optimum(w, centre(a.row, a.col), centre(b.row, b.col));
    for (const std::string& name : planner_names()) {
      INFO(name << " round " << round);
      auto planner = make_planner(*parse_planner(name), space, params);
      const LegSolution s = planner->solve({centre(a.row, a.col), centre(b.row, b.col), 7}, Termination(50000));
      if (!s.solved) continue;  // allowed for the continuous baselines; reported, not hidden
      CHECK(path_free(w, s.path));
      CHECK(s.path.front() == centre(a.row, a.col));
      CHECK(s.path.back() == centre(b.row, b.col));
      CHECK(s.length_m >= best - 1e-6);
      CHECK(s.length_m == Approx(polyline_length(s.path)));
    }
  }
}

TEST_CASE("every planner reproduces its path from the same seed", "[planners][determinism]") {
  Rng rng(8);
  const GridWorld w = random_world(rng, 15, 0.25, {{0, 0}, {14, 14}});
  const GridLayerSpace space(w, 30);
  for (const std::string& name : planner_names()) {
    INFO(name);
    const LegSolution a = make_planner(*parse_planner(name), space, {})->solve({centre(0, 0), centre(14, 14), 5}, Termination(50000));
    const LegSolution b = make_planner(*parse_planner(name), space, {})->solve({centre(0, 0), centre(14, 14), 5}, Termination(50000));
    CHECK(a.solved == b.solved);
    CHECK(a.path == b.path);
  }
}

TEST_CASE("the mission planner never returns a leg over the range", "[mission][property]") {
  Rng rng(61);
  for (int round = 0; round < 8; ++round) {
    const GridWorld w = random_world(rng, 30, 0.25, {});
    const GridLayerSpace space(w, 30);
    std::vector<Hangar> hangars;
    for (int k = 0; k < 25; ++k) {
      const Cell c{static_cast<int>(rng.below(30)), static_cast<int>(rng.below(30))};
      if (w.height_m(c) == 0) hangars.push_back({"H" + std::to_string(k), {centre(c.row, c.col).x, centre(c.row, c.col).y, 0}});
    }
    if (hangars.size() < 2) continue;
    const double range = 9000.0;
    const HangarGraph graph(hangars, 0.85 * range);
    for (const std::string& name : planner_names()) {
      LegLibraryConfig config;
      config.max_leg_m = range;
      config.leg_iterations = 20000;
      LegLibrary legs(hangars, {{30, &space}}, [&](const LayerSpace& s) { return make_planner(*parse_planner(name), s, {}); }, config);
      MissionPlanner planner(graph, legs, {range, 20});
      const MissionOutcome o = planner.plan({"m", 0, static_cast<int>(hangars.size()) - 1, 30});
      if (!o.plan) {
        CHECK_THAT(o.failure, Catch::Contains("mission m"));
        continue;
      }
      for (const PlannedLeg& leg : o.plan->legs) CHECK(leg.length_m <= range);
      CHECK(o.plan->hangar_sequence.front() == 0);
      CHECK(o.plan->hangar_sequence.back() == static_cast<int>(hangars.size()) - 1);
    }
  }
}

TEST_CASE("a leg over the range makes the mission planner take another chain", "[mission]") {
  // A -> B straight is 8 km (within d_charge 8.5 km), but buildings fill row 0 between them, so the
  // shortest leg runs along the grid line y = 0: 7 km + 2 x 0.71 km, plus 60 m of climbs = 8.47 km,
  // over the 8.3 km range. Only the fine plan shows it: the planner must drop A -> B and take A -> C -> B.
  const GridWorld w = world_of(10, 10, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {0, 6}, {0, 7}});
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars{{"A", {500, 500, 0}}, {"B", {8500, 500, 0}}, {"C", {4500, 2500, 0}}};
  const HangarGraph graph(hangars, 8500.0);
  LegLibraryConfig config;
  config.max_leg_m = 8300.0;
  LegLibrary legs(hangars, {{30, &space}}, optimal_planners, config);
  MissionPlanner planner(graph, legs, {8300.0, 20});
  const MissionOutcome o = planner.plan({"m", 0, 1, 30});
  REQUIRE(o.plan);
  CHECK(o.plan->hangar_sequence == std::vector<int>{0, 2, 1});
  CHECK(o.plan->replans == 1);
  for (const PlannedLeg& leg : o.plan->legs) CHECK(leg.length_m <= 8300.0);
  // With nothing in between, the failure names the mission, the leg and why.
  const std::vector<Hangar> two_hangars{hangars[0], hangars[1]};
  const HangarGraph two(two_hangars, 8500.0);
  LegLibrary two_legs(two_hangars, {{30, &space}}, optimal_planners, config);
  MissionPlanner alone(two, two_legs, {8300.0, 20});
  const MissionOutcome f = alone.plan({"m", 0, 1, 30});
  REQUIRE_FALSE(f.plan);
  CHECK_THAT(f.failure, Catch::Contains("mission m") && Catch::Contains("A->B") && Catch::Contains("> range 8300 m"));
}

TEST_CASE("legs whose climbs alone exceed the range are dropped before fine planning", "[mission]") {
  const GridWorld w = world_of(10, 10, {});
  const GridLayerSpace space(w, 120);
  const std::vector<Hangar> hangars{{"A", {500, 500, 0}}, {"B", {8500, 500, 0}}, {"C", {4500, 1500, 0}}};
  const HangarGraph graph(hangars, 8500.0);
  LegLibraryConfig config;
  config.max_leg_m = 8100.0;  // 8 km + 240 m of climbs does not fit; 4.1 km + 240 m does
  LegLibrary legs(hangars, {{120, &space}}, optimal_planners, config);
  MissionPlanner planner(graph, legs, {8100.0, 20});
  const MissionOutcome o = planner.plan({"m", 0, 1, 120});
  REQUIRE(o.plan);
  CHECK(o.plan->hangar_sequence == std::vector<int>{0, 2, 1});
  CHECK(o.plan->replans == 0);
}

TEST_CASE("every planner honours the termination rule and says what stopped it", "[planners][termination]") {
  // A wall across the west half of the map: no planner gets round it in its first few iterations.
  std::initializer_list<Cell> wall{{5, 0}, {5, 1}, {5, 2}, {5, 3}, {5, 4}};
  const GridWorld w = world_of(11, 11, wall);
  const GridLayerSpace space(w, 30);
  const PlannerParams params;
  for (const std::string& name : planner_names()) {
    INFO(name);
    const auto planner = make_planner(*parse_planner(name), space, params);
    const LegQuery query{centre(0, 1), centre(10, 1), 5};
    const LegSolution by_iterations = planner->solve(query, Termination(3, 600.0));
    CHECK(by_iterations.stopped_by == StopReason::iterations);
    CHECK(by_iterations.iterations <= 3);
    planner->clear();
    const LegSolution by_clock = planner->solve(query, Termination(100000000, 0.0));
    CHECK(by_clock.stopped_by == StopReason::clock);
    planner->clear();
    const GridWorld open = world_of(11, 11, {});
    const GridLayerSpace open_space(open, 30);
    const LegSolution done = make_planner(*parse_planner(name), open_space, params)->solve(query, Termination(200000, 600.0));
    CHECK(done.solved);
    CHECK(done.stopped_by == StopReason::completed);
  }
}
