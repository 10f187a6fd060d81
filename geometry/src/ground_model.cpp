#include "hangarplan/geometry/ground_model.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace hp {

std::size_t GroundModel::index(Vec2 p) const {
  const int c = std::clamp(static_cast<int>(std::floor((p.x - origin.x) / cell_m)), 0, cols - 1);
  const int r = std::clamp(static_cast<int>(std::floor((p.y - origin.y) / cell_m)), 0, rows - 1);
  return static_cast<std::size_t>(r) * cols + c;
}

GroundCover GroundModel::cover_at(Vec2 p) const {
  const double c = std::floor((p.x - origin.x) / cell_m), r = std::floor((p.y - origin.y) / cell_m);
  if (c < 0 || r < 0 || c >= cols || r >= rows) return GroundCover::none;
  return cover[index(p)];
}

std::pair<double, double> GroundModel::range(const Rect& r) const {
  const int c0 = std::clamp(static_cast<int>(std::floor((r.min.x - origin.x) / cell_m)), 0, cols - 1);
  const int c1 = std::clamp(static_cast<int>(std::floor((r.max.x - origin.x) / cell_m)), 0, cols - 1);
  const int r0 = std::clamp(static_cast<int>(std::floor((r.min.y - origin.y) / cell_m)), 0, rows - 1);
  const int r1 = std::clamp(static_cast<int>(std::floor((r.max.y - origin.y) / cell_m)), 0, rows - 1);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int row = r0; row <= r1; ++row)
    for (int col = c0; col <= c1; ++col) {
      const double h = height_m[static_cast<std::size_t>(row) * cols + col];
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  return {lo, hi};
}

double GroundModel::share(GroundCover c) const {
  return cover.empty() ? 0.0 : static_cast<double>(std::count(cover.begin(), cover.end(), c)) / static_cast<double>(cover.size());
}

GroundModel ground_model_shape(const Rect& area, double cell_m) {
  GroundModel g;
  g.origin = area.min;
  g.cell_m = cell_m;
  g.cols = std::max(1, static_cast<int>(std::ceil(area.width() / cell_m)));
  g.rows = std::max(1, static_cast<int>(std::ceil(area.height() / cell_m)));
  return g;
}

GroundModel build_ground_model(const TriangleMesh& solid, const std::vector<bool>& ground_class, const std::vector<bool>& water_class,
                               const Rect& area, double cell_m) {
  GroundModel g = ground_model_shape(area, cell_m);
  const std::size_t n = static_cast<std::size_t>(g.cols) * g.rows;
  const float unset = -std::numeric_limits<float>::infinity();
  std::vector<float> ground(n, unset), top(n, unset);
  g.cover.assign(n, GroundCover::none);
  g.top_class.assign(n, 0);
  // Each triangle that is not vertical, over the centres of the columns it covers (a centre on an
  // edge counts: neighbouring triangles leave no gap).
  for (std::size_t t = 0; t < solid.triangles.size(); ++t) {
    const auto [a, b, c] = solid.triangle(t);
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::fabs(det) < 1e-9) continue;
    const std::size_t cls = solid.triangle_class.empty() ? 0 : solid.triangle_class[t];
    const bool is_ground = cls < ground_class.size() && ground_class[cls];
    const bool is_water = cls < water_class.size() && water_class[cls];
    const int c0 = std::max(0, static_cast<int>(std::ceil((std::min({a.x, b.x, c.x}) - g.origin.x) / cell_m - 0.5)));
    const int c1 = std::min(g.cols - 1, static_cast<int>(std::floor((std::max({a.x, b.x, c.x}) - g.origin.x) / cell_m - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::ceil((std::min({a.y, b.y, c.y}) - g.origin.y) / cell_m - 0.5)));
    const int r1 = std::min(g.rows - 1, static_cast<int>(std::floor((std::max({a.y, b.y, c.y}) - g.origin.y) / cell_m - 0.5)));
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const double x = g.origin.x + (col + 0.5) * cell_m, y = g.origin.y + (row + 0.5) * cell_m;
        const double u = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
        const double v = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
        const double eps = -1e-9;
        if (u < eps || v < eps || u + v > 1.0 - eps) continue;
        const std::size_t k = static_cast<std::size_t>(row) * g.cols + col;
        const float z = static_cast<float>(a.z + u * (b.z - a.z) + v * (c.z - a.z));
        if (z >= top[k]) {
          top[k] = z;
          g.top_class[k] = static_cast<std::uint16_t>(cls);
        }
        if (!is_ground) {
          if (g.cover[k] == GroundCover::none) g.cover[k] = GroundCover::covered;
          continue;
        }
        if (z >= ground[k]) {
          ground[k] = z;
          g.cover[k] = is_water ? GroundCover::water : GroundCover::land;
        }
      }
  }
  // Columns without ground take their nearest neighbour's, breadth first from every column with
  // ground. Only those beside a column without can pass theirs on: the others start no path, and
  // leaving them out of the queue (a city's worth of columns) changes nothing else.
  std::deque<std::size_t> queue;
  g.from_classes = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (ground[k] == unset) continue;
    g.from_classes = true;
    const int row = static_cast<int>(k / g.cols), col = static_cast<int>(k % g.cols);
    if ((col > 0 && ground[k - 1] == unset) || (col + 1 < g.cols && ground[k + 1] == unset) || (row > 0 && ground[k - g.cols] == unset) ||
        (row + 1 < g.rows && ground[k + g.cols] == unset))
      queue.push_back(k);
  }
  if (!g.from_classes) {
    const Box3 b = solid.bounds();
    ground.assign(n, static_cast<float>(b.empty() ? 0.0 : b.min.z));
    for (GroundCover& c : g.cover)
      if (c == GroundCover::none) c = GroundCover::land;
  }
  while (!queue.empty()) {
    const std::size_t k = queue.front();
    queue.pop_front();
    const int row = static_cast<int>(k / g.cols), col = static_cast<int>(k % g.cols);
    const int next[4][2] = {{row, col - 1}, {row, col + 1}, {row - 1, col}, {row + 1, col}};
    for (const auto& [r, c] : next) {
      if (r < 0 || c < 0 || r >= g.rows || c >= g.cols) continue;
      const std::size_t m = static_cast<std::size_t>(r) * g.cols + c;
      if (ground[m] != unset) continue;
      ground[m] = ground[k];
      queue.push_back(m);
    }
  }
  g.height_m = std::move(ground);
  return g;
}

}  // namespace hp
