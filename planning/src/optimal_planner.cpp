#include "hangarplan/planning/optimal_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <queue>
#include <tuple>

#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/path_shortcut.h"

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

LegSolution OptimalPlanner::lattice_path(const LegQuery& query, const Termination& termination, bool any_angle) const {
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
    // Theta*: first try to reach `to` straight from `from`'s parent (any angle), then from `from`.
    if (any_angle && parent[from] != -1) {
      const std::int64_t p = parent[from];
      const double candidate = g[p] + distance(point(p), point(to));
      if (candidate < g[to] && space_.segment_free(point(p), point(to))) {
        g[to] = candidate;
        parent[to] = p;
        open.push({candidate + distance(point(to), query.goal), -candidate, to});
        return;
      }
    }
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
    if (termination.should_stop(expansions, out.stopped_by)) {
      out.iterations = expansions;
      return out;
    }
    ++expansions;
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

namespace {

// The lattice points p with |p - f1| + |p - f2| <= major (an ellipse with foci f1, f2), row by row:
// for each lattice row, the column range that may hold such points (widened by a column, so that no
// point is missed to rounding; callers still test each point exactly).
template <class Visit>
void for_each_in_ellipse(const Lattice& lattice, Vec2 f1, Vec2 f2, double major, Visit visit) {
  const double a = 0.5 * major;
  const double c = 0.5 * distance(f1, f2);
  if (a < c) return;
  const double b = std::sqrt(std::max(0.0, a * a - c * c));
  const Vec2 centre = 0.5 * (f1 + f2);
  const Vec2 e = c > 0.0 ? (1.0 / (2.0 * c)) * (f2 - f1) : Vec2{1.0, 0.0};
  const double step = lattice.step_m;
  const double y_extent = std::sqrt(a * a * e.y * e.y + b * b * e.x * e.x);
  const int j_lo = std::max(0, static_cast<int>(std::floor((centre.y - y_extent - lattice.origin.y) / step)) - 1);
  const int j_hi = std::min(lattice.ny, static_cast<int>(std::ceil((centre.y + y_extent - lattice.origin.y) / step)) + 1);
  // In the ellipse's frame: u = (p - centre) . e, v = (p - centre) . e_perp; u^2/a^2 + v^2/b^2 <= 1.
  // For fixed y (dy = y - centre.y) and x = centre.x + dx: a quadratic in dx.
  const double ia = 1.0 / (a * a), ib = b > 0.0 ? 1.0 / (b * b) : 0.0;
  const double A = e.x * e.x * ia + e.y * e.y * ib;
  for (int j = j_lo; j <= j_hi; ++j) {
    const double dy = lattice.origin.y + j * step - centre.y;
    int i_lo = 0, i_hi = lattice.nx;
    if (b > 0.0) {
      const double B = 2.0 * dy * e.x * e.y * (ia - ib);
      const double C = dy * dy * (e.y * e.y * ia + e.x * e.x * ib) - 1.0;
      const double disc = B * B - 4.0 * A * C;
      if (disc < 0.0) continue;
      const double r = std::sqrt(disc);
      const double x0 = centre.x + (-B - r) / (2.0 * A), x1 = centre.x + (-B + r) / (2.0 * A);
      i_lo = std::max(0, static_cast<int>(std::floor((x0 - lattice.origin.x) / step)) - 1);
      i_hi = std::min(lattice.nx, static_cast<int>(std::ceil((x1 - lattice.origin.x) / step)) + 1);
    }
    for (int i = i_lo; i <= i_hi; ++i) visit(LatticeIndex{i, j});
  }
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
bool same_direction(Vec2 a, Vec2 b) { return cross(a, b) == 0.0 && dot(a, b) > 0.0; }
// d strictly inside the counter-clockwise arc from a to b (an arc of less than 180 degrees).
bool inside_arc(Vec2 d, Vec2 a, Vec2 b) { return cross(a, d) > 0.0 && cross(d, b) > 0.0; }

// Bits of the blocked cells around a lattice point, and their arcs of directions (counter-clockwise).
constexpr Vec2 kQuadrantArcs[4][2] = {{{1, 0}, {0, 1}}, {{0, 1}, {-1, 0}}, {{-1, 0}, {0, -1}}, {{0, -1}, {1, 0}}};

// A shortest path bends at a corner only round an obstacle: going from p through u on to v, some
// blocked cell at u must lie inside the turn (the open arc between u->p and u->v). Straight on is
// kept (it is never needed, but harmless); turning back is never taut.
bool taut_turn(Vec2 p, Vec2 u, Vec2 v, unsigned blocked_quadrants) {
  Vec2 a = p - u, b = v - u;
  const double turn = cross(a, b);
  if (turn == 0.0) return dot(a, b) < 0.0;
  if (turn < 0.0) std::swap(a, b);
  for (int q = 0; q < 4; ++q) {
    if (!(blocked_quadrants & (1u << q))) continue;
    const Vec2 c = kQuadrantArcs[q][0], d = kQuadrantArcs[q][1];
    if (inside_arc(c, a, b) || inside_arc(a, c, d) || same_direction(a, c) || same_direction(b, d)) return true;
  }
  return false;
}

}  // namespace

LegSolution OptimalPlanner::solve(const LegQuery& query, const Termination& termination) {
  // A feasible path close to the optimum bounds the search: every corner on a path no longer than
  // the bound lies in the ellipse with the leg's ends as foci. Theta* paths are within about 1 %.
  LegSolution bound = lattice_path(query, termination, true);
  if (!bound.solved) return bound;
  bound.path = shortcut_path(space_, bound.path);
  bound.length_m = polyline_length(bound.path);
  return shortest_within(query, std::move(bound), termination);
}

double OptimalPlanner::ellipse_points(const LegQuery& query, double bound_m) const {
  const double a = 0.5 * bound_m, c = 0.5 * distance(query.start, query.goal);
  const double step = space_.lattice().step_m;
  return a <= c ? 0.0 : std::numbers::pi * a * std::sqrt(a * a - c * c) / (step * step);
}

LegSolution OptimalPlanner::shortest_within(const LegQuery& query, LegSolution bound, const Termination& termination) const {
  const double upper = bound.length_m * (1.0 + 1e-12) + 1e-9;
  const Lattice& lattice = space_.lattice();

  // Nodes: start, goal, then the corners of blocked cells inside the ellipse, in lattice order;
  // node_at maps a lattice point to its node.
  std::vector<Vec2> nodes{query.start, query.goal};
  std::vector<unsigned> quadrants{0u, 0u};  // blocked cells around each node: NE, NW, SW, SE bits
  std::vector<int> node_at(static_cast<std::size_t>(lattice.nx + 1) * (lattice.ny + 1), -1);
  for_each_in_ellipse(lattice, query.start, query.goal, upper, [&](LatticeIndex k) {
    const Vec2 p = lattice.point(k);
    if (distance(p, query.start) + distance(p, query.goal) > upper || p == query.start || p == query.goal) return;
    const unsigned q = (space_.lattice_cell_blocked(k) ? 1u : 0u) | (space_.lattice_cell_blocked({k.i - 1, k.j}) ? 2u : 0u) |
                       (space_.lattice_cell_blocked({k.i - 1, k.j - 1}) ? 4u : 0u) |
                       (space_.lattice_cell_blocked({k.i, k.j - 1}) ? 8u : 0u);
    if (q == 0) return;
    node_at[lattice.key(k)] = static_cast<int>(nodes.size());
    nodes.push_back(p);
    quadrants.push_back(q);
  });

  const std::size_t n = nodes.size();
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  MinHeap open;
  g[0] = 0.0;
  open.push({distance(query.start, query.goal), -0.0, 0});
  std::size_t expansions = bound.iterations;
  auto relax = [&](int u, int v) {
    if (closed[v]) return;
    if (parent[u] != -1 && !taut_turn(nodes[parent[u]], nodes[u], nodes[v], quadrants[u])) return;
    const double candidate = g[u] + distance(nodes[u], nodes[v]);
    if (candidate >= g[v] || candidate + distance(nodes[v], query.goal) > upper) return;
    if (!space_.segment_free(nodes[u], nodes[v])) return;
    g[v] = candidate;
    parent[v] = u;
    open.push({candidate + distance(nodes[v], query.goal), -candidate, static_cast<std::int64_t>(v)});
  };
  while (!open.empty()) {
    const int u = static_cast<int>(std::get<2>(open.top()));
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) break;
    if (termination.should_stop(expansions, bound.stopped_by)) {
      bound.iterations = expansions;  // fall back to the feasible (taut lattice) path
      return bound;
    }
    ++expansions;
    // Successors v must satisfy g(u) + |uv| + |vg| <= upper: the ellipse with foci u and the goal.
    relax(u, 1);
    for_each_in_ellipse(lattice, nodes[u], query.goal, upper - g[u], [&](LatticeIndex k) {
      const int v = node_at[lattice.key(k)];
      if (v > 1 && v != u) relax(u, v);
    });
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
