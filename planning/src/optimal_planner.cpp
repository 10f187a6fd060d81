#include "hangarplan/planning/optimal_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "hangarplan/planning/layer_space.h"

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr LatticeIndex kDirections[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

// The lattice points a free point joins the lattice through: itself, or the corners of its cell.
std::vector<LatticeIndex> attachments(const Lattice& lattice, Vec2 p) {
  if (auto k = lattice.index_of(p)) return {*k};
  const LatticeIndex c = lattice.cell_of(p);
  return {{c.i, c.j}, {c.i + 1, c.j}, {c.i, c.j + 1}, {c.i + 1, c.j + 1}};
}

using Entry = std::tuple<double, double, std::int64_t>;  // f, -g, node
using MinHeap = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

}  // namespace

LegSolution OptimalPlanner::lattice_path(const LegQuery& query, const Termination& termination) const {
  const Lattice& lattice = space_.lattice();
  const std::int64_t n = static_cast<std::int64_t>(lattice.nx + 1) * (lattice.ny + 1);
  const std::int64_t start = n, goal = n + 1;
  std::vector<double> g(static_cast<std::size_t>(n + 2), kInf);
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n + 2), -1);
  std::vector<std::uint8_t> closed(static_cast<std::size_t>(n + 2), 0);
  std::vector<std::uint8_t> joins_goal(static_cast<std::size_t>(n), 0);
  auto point = [&](std::int64_t k) {
    if (k == start) return query.start;
    if (k == goal) return query.goal;
    return lattice.point({static_cast<int>(k % (lattice.nx + 1)), static_cast<int>(k / (lattice.nx + 1))});
  };
  for (LatticeIndex a : attachments(lattice, query.goal))
    if (lattice.contains(a)) joins_goal[lattice.key(a)] = 1;

  MinHeap open;
  auto relax = [&](std::int64_t from, std::int64_t to) {
    const double candidate = g[from] + distance(point(from), point(to));
    if (candidate >= g[to] || !space_.segment_free(point(from), point(to))) return;
    g[to] = candidate;
    parent[to] = from;
    open.push({candidate + distance(point(to), query.goal), -candidate, to});
  };
  g[start] = 0.0;
  for (LatticeIndex a : attachments(lattice, query.start))
    if (lattice.contains(a)) relax(start, lattice.key(a));

  LegSolution out;
  std::size_t expansions = 0;
  while (!open.empty()) {
    const std::int64_t u = std::get<2>(open.top());
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == goal) break;
    if (termination.out_of_iterations(++expansions) || ((expansions & 1023) == 0 && termination.out_of_time())) {
      out.stopped_by_time = termination.out_of_time();
      out.iterations = expansions;
      return out;
    }
    if (joins_goal[u]) relax(u, goal);
    const LatticeIndex k{static_cast<int>(u % (lattice.nx + 1)), static_cast<int>(u / (lattice.nx + 1))};
    for (LatticeIndex d : kDirections) {
      const LatticeIndex m{k.i + d.i, k.j + d.j};
      if (lattice.contains(m) && !closed[lattice.key(m)]) relax(u, lattice.key(m));
    }
  }
  out.iterations = expansions;
  if (g[goal] == kInf) return out;
  for (std::int64_t v = goal; v != -1; v = parent[v]) out.path.push_back(point(v));
  std::reverse(out.path.begin(), out.path.end());
  out.solved = true;
  out.length_m = g[goal];
  return out;
}

LegSolution OptimalPlanner::solve(const LegQuery& query, const Termination& termination) {
  LegSolution bound = lattice_path(query, termination);
  if (!bound.solved) return bound;
  const double upper = bound.length_m * (1.0 + 1e-12) + 1e-9;
  const Lattice& lattice = space_.lattice();

  // Nodes: start, goal, then the corners of blocked cells inside the ellipse, in lattice order.
  std::vector<Vec2> nodes{query.start, query.goal};
  const Vec2 centre = 0.5 * (query.start + query.goal);
  const double a = 0.5 * upper;
  const LatticeIndex lo = lattice.cell_of({centre.x - a, centre.y - a});
  const LatticeIndex hi = lattice.cell_of({centre.x + a, centre.y + a});
  for (int j = lo.j; j <= std::min(hi.j + 1, lattice.ny); ++j)
    for (int i = lo.i; i <= std::min(hi.i + 1, lattice.nx); ++i) {
      const Vec2 p = lattice.point({i, j});
      if (distance(p, query.start) + distance(p, query.goal) > upper) continue;
      const bool corner = space_.lattice_cell_blocked({i - 1, j - 1}) || space_.lattice_cell_blocked({i, j - 1}) ||
                          space_.lattice_cell_blocked({i - 1, j}) || space_.lattice_cell_blocked({i, j});
      if (corner && !(p == query.start) && !(p == query.goal)) nodes.push_back(p);
    }

  const std::size_t n = nodes.size();
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  MinHeap open;
  g[0] = 0.0;
  open.push({distance(query.start, query.goal), -0.0, 0});
  std::size_t expansions = bound.iterations;
  while (!open.empty()) {
    const int u = static_cast<int>(std::get<2>(open.top()));
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) break;
    if (termination.out_of_iterations(++expansions) || ((expansions & 255) == 0 && termination.out_of_time())) {
      bound.iterations = expansions;  // fall back to the feasible lattice path
      bound.stopped_by_time = termination.out_of_time();
      return bound;
    }
    for (std::size_t v = 1; v < n; ++v) {
      if (closed[v]) continue;
      const double candidate = g[u] + distance(nodes[u], nodes[v]);
      if (candidate >= g[v] || candidate + distance(nodes[v], query.goal) > upper) continue;
      if (!space_.segment_free(nodes[u], nodes[v])) continue;
      g[v] = candidate;
      parent[v] = u;
      open.push({candidate + distance(nodes[v], query.goal), -candidate, static_cast<std::int64_t>(v)});
    }
  }
  LegSolution out;
  out.iterations = expansions;
  // On cell obstacles the corner graph always holds the optimum; on other obstacles (mesh mode) it
  // may miss a path that the lattice has: keep the lattice path then.
  if (g[1] == kInf) return bound;
  for (int v = 1; v != -1; v = parent[v]) out.path.push_back(nodes[v]);
  std::reverse(out.path.begin(), out.path.end());
  out.solved = true;
  out.paths_found = 1;
  out.length_m = polyline_length(out.path);
  return out;
}

}  // namespace hp
