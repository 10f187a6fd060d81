#include "hangarplan/planning/altitude_assignment.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hangarplan/planning/layer_space.h"

namespace hp {

PathFeatures path_features(const std::vector<Vec2>& polyline, const LayerSpace& buildings) {
  PathFeatures f;
  if (polyline.empty()) return f;
  Rect box{polyline.front(), polyline.front()};
  for (std::size_t k = 0; k < polyline.size(); ++k) {
    box.min = {std::min(box.min.x, polyline[k].x), std::min(box.min.y, polyline[k].y)};
    box.max = {std::max(box.max.x, polyline[k].x), std::max(box.max.y, polyline[k].y)};
    if (k == 0) continue;
    f.length_m += distance(polyline[k - 1], polyline[k]);
    if (k >= 2) {
      const Vec2 a = polyline[k - 1] - polyline[k - 2];
      const Vec2 b = polyline[k] - polyline[k - 1];
      double turn = std::fabs(std::atan2(b.y, b.x) - std::atan2(a.y, a.x));
      if (turn > M_PI) turn = 2.0 * M_PI - turn;
      f.turning_rad += turn;
    }
  }
  f.building_share = buildings.blocked_ratio(box);
  return f;
}

Priority combine_priority(double L, double C, double T, const PriorityWeights& w) {
  Priority p{L, C, T, 0.0, 0.0};
  p.G = w.alpha * L + (1.0 - w.alpha) * C;
  p.P = w.omega * p.G + (1.0 - w.omega) * T;
  return p;
}

std::vector<Priority> mission_priorities(const std::vector<PathFeatures>& missions, const PriorityWeights& w) {
  double length_sum = 0.0, turning_max = 0.0;
  for (const PathFeatures& f : missions) {
    length_sum += f.length_m;
    turning_max = std::max(turning_max, f.turning_rad);
  }
  std::vector<Priority> out;
  for (const PathFeatures& f : missions)
    out.push_back(combine_priority(length_sum > 0.0 ? f.length_m / length_sum : 0.0,
                                   turning_max > 0.0 ? f.turning_rad / turning_max : 0.0, w.gamma * f.building_share, w));
  return out;
}

std::vector<int> assign_layers(const std::vector<Priority>& priorities, const std::vector<int>& layers_m) {
  const std::size_t n = priorities.size();
  const std::size_t levels = layers_m.size();
  std::vector<std::size_t> rank(n);
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) { return priorities[a].P > priorities[b].P; });
  std::vector<int> layer(n, layers_m.empty() ? 0 : layers_m.back());
  for (std::size_t r = 0; r < n; ++r) {
    // Rank r counts down from the top layer; beyond one mission per layer, by quantile.
    const std::size_t from_top = n <= levels ? r : r * levels / n;
    layer[rank[r]] = layers_m[levels - 1 - from_top];
  }
  return layer;
}

}  // namespace hp
