#include "hangarplan/planning/hangar_graph.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <tuple>

namespace hp {

HangarGraph::HangarGraph(const std::vector<Hangar>& hangars, double charge_range_m)
    : hangars_(hangars), charge_range_m_(charge_range_m), adjacency_(hangars.size()) {
  for (int a = 0; a < size(); ++a)
    for (int b = 0; b < size(); ++b)
      if (a != b && straight_m(a, b) <= charge_range_m) adjacency_[a].push_back({b, straight_m(a, b), false});
}

HangarGraph::Edge* HangarGraph::find(int from, int to) {
  for (Edge& e : adjacency_[from])
    if (e.to == to) return &e;
  return nullptr;
}

void HangarGraph::set_cost(int from, int to, double cost_m) {
  if (Edge* e = find(from, to)) e->cost_m = std::max(cost_m, straight_m(from, to));
}

void HangarGraph::remove_edge(int from, int to) {
  if (Edge* e = find(from, to)) e->removed = true;
}

void HangarGraph::set_cost_at(int from, std::size_t k, double cost_m) {
  Edge& e = adjacency_[from][k];
  e.cost_m = std::max(cost_m, straight_m(from, e.to));
}

void HangarGraph::remove_edge_at(int from, std::size_t k) { adjacency_[from][k].removed = true; }

std::vector<bool> HangarGraph::reachable_from(int from) const {
  std::vector<bool> seen(hangars_.size(), false);
  std::vector<int> stack{from};
  seen[from] = true;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    for (const Edge& e : adjacency_[k])
      if (!e.removed && !seen[e.to]) {
        seen[e.to] = true;
        stack.push_back(e.to);
      }
  }
  return seen;
}

std::optional<std::vector<int>> hangar_astar(const HangarGraph& graph, int start, int goal) {
  const int n = graph.size();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<bool> closed(n, false);
  // (f, -g, index): the smallest f first, then the largest g, then the smallest index.
  using Entry = std::tuple<double, double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[start] = 0.0;
  open.push({graph.straight_m(start, goal), -0.0, start});
  while (!open.empty()) {
    const int k = std::get<2>(open.top());
    open.pop();
    if (closed[k]) continue;
    closed[k] = true;
    if (k == goal) {
      std::vector<int> path;
      for (int v = goal; v != -1; v = parent[v]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (const HangarGraph::Edge& e : graph.edges(k)) {
      if (e.removed || closed[e.to]) continue;
      const double candidate = g[k] + e.cost_m;
      if (candidate < g[e.to]) {
        g[e.to] = candidate;
        parent[e.to] = k;
        open.push({candidate + graph.straight_m(e.to, goal), -candidate, e.to});
      }
    }
  }
  return std::nullopt;
}

}  // namespace hp
