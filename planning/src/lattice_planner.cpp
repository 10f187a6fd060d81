#include "hangarplan/planning/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "hangarplan/planning/lattice_moves.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/path_shortcut.h"

namespace hp {
namespace {

constexpr std::uint32_t kAxis = 408, kDiagonal = 577;
constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint8_t kFromStart = 8, kNone = 0xFF;

// A point off the lattice joins it through the corners of its cell; a lattice point is its own.
struct Attachment {
  LatticeIndex point;
  std::uint32_t cost = 0;  // the straight piece to the end, in cost units
};

std::vector<Attachment> attachments(const LayerSpace& space, Vec2 p) {
  const Lattice& lattice = space.lattice();
  if (auto k = lattice.index_of(p)) return {{*k, 0}};
  const LatticeIndex c = lattice.cell_of(p);
  std::vector<Attachment> out;
  for (LatticeIndex k : {LatticeIndex{c.i, c.j}, LatticeIndex{c.i + 1, c.j}, LatticeIndex{c.i, c.j + 1}, LatticeIndex{c.i + 1, c.j + 1}}) {
    if (!lattice.contains(k)) continue;
    const Vec2 q = lattice.point(k);
    if (!space.segment_free(p, q)) continue;
    out.push_back({k, static_cast<std::uint32_t>(std::ceil(distance(p, q) / lattice.step_m * kAxis))});
  }
  return out;
}

std::uint64_t octile(LatticeIndex a, LatticeIndex b) {
  const std::uint64_t dx = static_cast<std::uint64_t>(std::abs(a.i - b.i)), dy = static_cast<std::uint64_t>(std::abs(a.j - b.j));
  return std::max(dx, dy) * kAxis + std::min(dx, dy) * (kDiagonal - kAxis);
}

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// The points where the lattice path turns (and its ends).
std::vector<Vec2> turns(const std::vector<Vec2>& path) {
  std::vector<Vec2> out{path.front()};
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
    if (cross(path[i] - out.back(), path[i + 1] - path[i]) != 0.0) out.push_back(path[i]);
  out.push_back(path.back());
  return out;
}

// A search's arrays, kept by the thread between its searches and given back as they were (every
// point unreached) by resetting only the points a search reached: a relay leg of a kilometre visits
// a few thousand points of a lattice of millions, and filling the arrays anew took most of its time.
struct Scratch {
  std::vector<std::uint32_t> g;
  std::vector<std::uint8_t> via;
  std::vector<std::uint32_t> touched;  // a lattice of 2^32 points would take 40 GB of these arrays
};

Scratch& thread_scratch(std::int64_t points) {
  thread_local Scratch scratch;
  if (scratch.g.size() < static_cast<std::size_t>(points)) {
    scratch.g.assign(static_cast<std::size_t>(points), kUnreached);
    scratch.via.assign(static_cast<std::size_t>(points), kNone);
  }
  return scratch;
}

struct ScratchReset {
  Scratch& scratch;
  ~ScratchReset() {
    for (std::uint32_t k : scratch.touched) {
      scratch.g[static_cast<std::size_t>(k)] = kUnreached;
      scratch.via[static_cast<std::size_t>(k)] = kNone;
    }
    scratch.touched.clear();
  }
};

// From each point, on to the last of the points after it that the next one on still sees: one
// segment test a point. The farthest visible point (shortcut_path) costs a test of every later point
// from each one, and a lattice path of kilometres turns at hundreds of them.
std::vector<Vec2> pull_forward(const LayerSpace& space, const std::vector<Vec2>& path) {
  std::vector<Vec2> out{path.front()};
  for (std::size_t j = 1; j + 1 < path.size(); ++j)
    if (!space.segment_free(out.back(), path[j + 1])) out.push_back(path[j]);
  out.push_back(path.back());
  return out;
}

}  // namespace

LegSolution LatticePlanner::solve(const LegQuery& query, const Termination& termination) {
  const Lattice& lattice = space_.lattice();
  const std::int64_t n = static_cast<std::int64_t>(lattice.nx + 1) * (lattice.ny + 1);
  LegSolution out;
  const std::vector<Attachment> from = attachments(space_, query.start), to = attachments(space_, query.goal);
  if (from.empty() || to.empty()) return out;
  const LatticeMoves& moves = space_.lattice_moves();

  Scratch& scratch = thread_scratch(n);
  const ScratchReset reset{scratch};
  std::vector<std::uint32_t>& g = scratch.g;
  std::vector<std::uint8_t>& via = scratch.via;  // the move that reached a point
  std::vector<std::uint32_t>& touched = scratch.touched;
  auto h = [&](LatticeIndex k) {
    std::uint64_t best = std::numeric_limits<std::uint64_t>::max();
    for (const Attachment& a : to) best = std::min(best, octile(k, a.point) + a.cost);
    return best;
  };
  // A min-heap of (f, then the larger g first, then the point): the order fixed to the bit.
  using Entry = std::pair<std::uint64_t, std::uint64_t>;  // f << 32 | ~g, point
  std::vector<Entry> open;
  const auto push = [&](std::int64_t k, std::uint64_t cost, LatticeIndex at) {
    const std::uint64_t f = h(at) + cost;
    if (f >> 32) return;  // beyond any lattice a layer has (2^32 / 577 steps)
    open.push_back({f << 32 | (kUnreached - cost), static_cast<std::uint64_t>(k)});
    std::push_heap(open.begin(), open.end(), std::greater<>());
  };
  for (const Attachment& a : from) {
    const std::int64_t k = lattice.key(a.point);
    if (a.cost >= g[static_cast<std::size_t>(k)]) continue;
    if (g[static_cast<std::size_t>(k)] == kUnreached) touched.push_back(static_cast<std::uint32_t>(k));
    g[static_cast<std::size_t>(k)] = a.cost;
    via[static_cast<std::size_t>(k)] = kFromStart;
    push(k, a.cost, a.point);
  }
  std::uint64_t goal_cost = std::numeric_limits<std::uint64_t>::max();
  LatticeIndex goal_from{};
  std::size_t expansions = 0;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const auto [key, point] = open.back();
    open.pop_back();
    if ((key >> 32) >= goal_cost) break;  // nothing left can reach the goal cheaper
    const std::uint32_t cost = kUnreached - static_cast<std::uint32_t>(key & 0xFFFFFFFFu);
    const std::int64_t u = static_cast<std::int64_t>(point);
    if (cost != g[static_cast<std::size_t>(u)]) continue;  // reached cheaper since
    if (termination.should_stop(expansions, out.stopped_by)) {
      out.iterations = expansions;
      return out;
    }
    ++expansions;
    const LatticeIndex k{static_cast<int>(u % (lattice.nx + 1)), static_cast<int>(u / (lattice.nx + 1))};
    for (const Attachment& a : to)
      if (a.point == k && cost + static_cast<std::uint64_t>(a.cost) < goal_cost) {
        goal_cost = cost + static_cast<std::uint64_t>(a.cost);
        goal_from = k;
      }
    const std::uint8_t free = moves.free_moves(u);
    for (int d = 0; d < 8; ++d) {
      if (!(free & (1u << d))) continue;
      const LatticeIndex m{k.i + kLatticeMoves[d].i, k.j + kLatticeMoves[d].j};
      const std::int64_t v = lattice.key(m);
      const std::uint64_t next = static_cast<std::uint64_t>(cost) + ((d & 1) ? kDiagonal : kAxis);
      if (next >= g[static_cast<std::size_t>(v)]) continue;  // also: a cost past 32 bits is never kept
      if (g[static_cast<std::size_t>(v)] == kUnreached) touched.push_back(static_cast<std::uint32_t>(v));
      g[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(next);
      via[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(d);
      push(v, next, m);
    }
  }
  out.iterations = expansions;
  if (goal_cost == std::numeric_limits<std::uint64_t>::max()) return out;
  std::vector<Vec2> path{query.goal};
  for (LatticeIndex k = goal_from;;) {
    path.push_back(lattice.point(k));
    const std::uint8_t d = via[static_cast<std::size_t>(lattice.key(k))];
    if (d == kFromStart) break;
    k = {k.i - kLatticeMoves[d].i, k.j - kLatticeMoves[d].j};
  }
  path.push_back(query.start);
  std::reverse(path.begin(), path.end());
  path.erase(std::unique(path.begin(), path.end()), path.end());  // an end that is a lattice point
  out.path = path.size() > 2 ? tighten_path(space_, pull_forward(space_, turns(path))) : path;
  out.length_m = polyline_length(out.path);
  out.solved = true;
  out.paths_found = 1;
  return out;
}

}  // namespace hp
