#include "hangarplan/planning/hangar_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hp {
namespace {

// Component label of each chosen site under hops <= range.
std::vector<int> components(const std::vector<Vec2>& pts, double range) {
  std::vector<int> label(pts.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < pts.size(); ++s) {
    if (label[s] != -1) continue;
    std::vector<std::size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      for (std::size_t m = 0; m < pts.size(); ++m)
        if (label[m] == -1 && distance(pts[k], pts[m]) <= range) {
          label[m] = next;
          stack.push_back(m);
        }
    }
    ++next;
  }
  return label;
}

}  // namespace

HangarLayoutResult generate_hangar_layout(const std::vector<Vec2>& candidates,
                                          const std::vector<std::size_t>& required, double spacing_m,
                                          double charge_range_m, Rng& rng) {
  HangarLayoutResult out;
  std::vector<bool> chosen(candidates.size(), false);
  std::vector<Vec2> pts;
  auto take = [&](std::size_t k) {
    chosen[k] = true;
    out.sites.push_back(k);
    pts.push_back(candidates[k]);
  };
  for (std::size_t k : required)
    if (!chosen[k]) take(k);

  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  for (std::size_t k : order) {
    if (chosen[k]) continue;
    const bool far = std::all_of(pts.begin(), pts.end(),
                                 [&](Vec2 p) { return distance(p, candidates[k]) >= spacing_m; });
    if (far) take(k);
  }

  // Bridge components: between the closest pair of sites of different components, add the free
  // candidate that minimises the longer of its two hops. Each bridge strictly shortens that gap.
  for (std::size_t round = 0; round < candidates.size(); ++round) {
    const std::vector<int> label = components(pts, charge_range_m);
    if (std::all_of(label.begin(), label.end(), [](int l) { return l == 0; })) return out;
    double gap = std::numeric_limits<double>::infinity();
    std::size_t a = 0, b = 0;
    for (std::size_t i = 0; i < pts.size(); ++i)
      for (std::size_t j = 0; j < pts.size(); ++j)
        if (label[i] != label[j] && distance(pts[i], pts[j]) < gap) {
          gap = distance(pts[i], pts[j]);
          a = i;
          b = j;
        }
    double best_hop = gap;
    std::optional<std::size_t> bridge;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (chosen[k]) continue;
      const double hop = std::max(distance(candidates[k], pts[a]), distance(candidates[k], pts[b]));
      if (hop < best_hop) {
        best_hop = hop;
        bridge = k;
      }
    }
    if (!bridge) break;
    take(*bridge);
  }
  out.error = "the hangar sites cannot be connected with hops of at most " +
              std::to_string(static_cast<long long>(std::llround(charge_range_m))) + " m";
  return out;
}

}  // namespace hp
