#include "hangarplan/planning/flight_surface.h"

#include <tuple>

#include <algorithm>
#include <cmath>

namespace hp {

namespace {

std::pair<int, int> node_counts(const GroundModel& ground, double step_m) {
  return {static_cast<int>(std::ceil(ground.cols * ground.cell_m / step_m)) + 1, static_cast<int>(std::ceil(ground.rows * ground.cell_m / step_m)) + 1};
}

}  // namespace

std::size_t FlightSurface::bytes_over(const GroundModel& ground, double step_m) {
  const auto [nx, ny] = node_counts(ground, step_m);
  return static_cast<std::size_t>(nx) * ny * sizeof(double);
}

FlightSurface::FlightSurface(const GroundModel& ground, double step_m, double altitude_m, double ceiling_m)
    : origin_(ground.origin), step_(step_m) {
  std::tie(nx_, ny_) = node_counts(ground, step_m);
  z_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Vec2 p{origin_.x + i * step_, origin_.y + j * step_};
      // The node bounds the four cells around it: a column just inside their closed union still counts.
      const double inset = 1e-9 * step_;
      const auto [lowest, highest] = ground.range({{p.x - step_ + inset, p.y - step_ + inset}, {p.x + step_ - inset, p.y + step_ - inset}});
      // In whole metres (up for the altitude, down for the ceiling): ground that varies by less gives level flight.
      z_[static_cast<std::size_t>(j) * nx_ + i] = std::min(std::ceil(highest + altitude_m), std::floor(lowest + ceiling_m));
    }
  level_ = std::all_of(z_.begin(), z_.end(), [&](double z) { return z == z_.front(); });
}

double FlightSurface::height_at(Vec2 p) const {
  const double fx = std::clamp((p.x - origin_.x) / step_, 0.0, nx_ - 1.0), fy = std::clamp((p.y - origin_.y) / step_, 0.0, ny_ - 1.0);
  const int i = std::min(static_cast<int>(fx), nx_ - 2 < 0 ? 0 : nx_ - 2), j = std::min(static_cast<int>(fy), ny_ - 2 < 0 ? 0 : ny_ - 2);
  const int i1 = std::min(i + 1, nx_ - 1), j1 = std::min(j + 1, ny_ - 1);
  const double z00 = node(i, j), z10 = node(i1, j), z01 = node(i, j1), z11 = node(i1, j1);
  if (z00 == z10 && z00 == z01 && z00 == z11) return z00;  // exact over flat ground
  const double u = fx - i, v = fy - j;
  return (1 - u) * (1 - v) * z00 + u * (1 - v) * z10 + (1 - u) * v * z01 + u * v * z11;
}

std::pair<double, double> FlightSurface::range(const Rect& r) const {
  if (level_) return {z_.front(), z_.front()};
  auto cell = [&](double v, double o, int n) { return std::clamp(static_cast<int>(std::floor((v - o) / step_)), 0, std::max(0, n - 2)); };
  const int i0 = cell(r.min.x, origin_.x, nx_), i1 = cell(r.max.x, origin_.x, nx_) + 1;
  const int j0 = cell(r.min.y, origin_.y, ny_), j1 = cell(r.max.y, origin_.y, ny_) + 1;
  double lo = node(i0, j0), hi = lo;
  for (int j = j0; j <= std::min(j1, ny_ - 1); ++j)
    for (int i = i0; i <= std::min(i1, nx_ - 1); ++i) {
      lo = std::min(lo, node(i, j));
      hi = std::max(hi, node(i, j));
    }
  return {lo, hi};
}

std::vector<Vec3> FlightSurface::lift(const std::vector<Vec2>& path) const {
  std::vector<Vec3> out;
  if (path.empty()) return out;
  out.push_back({path.front().x, path.front().y, height_at(path.front()) });
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k];
    std::vector<double> ts;
    for (int axis = 0; axis < 2; ++axis) {
      const double pa = axis ? a.y : a.x, pb = axis ? b.y : b.x, o = axis ? origin_.y : origin_.x;
      if (pa == pb) continue;
      const double lo = std::min(pa, pb), hi = std::max(pa, pb);
      for (double line = std::floor((lo - o) / step_) + 1; o + line * step_ < hi; ++line) ts.push_back((o + line * step_ - pa) / (pb - pa));
    }
    std::sort(ts.begin(), ts.end());
    // A split point stays where the surface under it is not straight between its neighbours.
    std::vector<Vec3> split;
    for (double t : ts) {
      const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      split.push_back({p.x, p.y, height_at(p) });
    }
    split.push_back({b.x, b.y, height_at(b) });
    for (std::size_t s = 0; s + 1 < split.size(); ++s) {
      const Vec3 prev = out.back(), here = split[s], next = split[s + 1];
      const double whole = distance(Vec2{prev.x, prev.y}, Vec2{next.x, next.y});
      const double t = whole > 0 ? distance(Vec2{prev.x, prev.y}, Vec2{here.x, here.y}) / whole : 0.0;
      if (std::fabs(prev.z + t * (next.z - prev.z) - here.z) > 1e-9) out.push_back(here);
    }
    out.push_back(split.back());
  }
  return out;
}

}  // namespace hp
