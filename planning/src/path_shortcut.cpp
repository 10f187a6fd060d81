#include "hangarplan/planning/path_shortcut.h"

#include <algorithm>

#include "hangarplan/planning/local_planner.h"

namespace hp {

std::vector<Vec2> shortcut_path(const LayerSpace& space, const std::vector<Vec2>& path) {
  if (path.size() < 3) return path;
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !space.segment_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

namespace {

constexpr int kMaxTightenRounds = 32;
constexpr int kChordHalvings = 12;  // the longest free cut to 1/4096 of its largest

Vec2 towards(Vec2 from, Vec2 to, double s) {
  const double d = distance(from, to);
  return d > 0.0 ? from + (s / d) * (to - from) : from;
}

}  // namespace

std::vector<Vec2> tighten_path(const LayerSpace& space, const std::vector<Vec2>& path, double tolerance_m) {
  std::vector<Vec2> tight = shortcut_path(space, path);
  for (int round = 0; round < kMaxTightenRounds && tight.size() > 2; ++round) {
    const double before = polyline_length(tight);
    // The cut points lie on the path's own segments, but rounded: the pieces that join them to the
    // rest are checked too (a segment through a corner point between two blocked cells is free, one
    // a rounding off it need not be).
    std::vector<Vec2> cut{tight.front()};
    for (std::size_t i = 1; i + 1 < tight.size(); ++i) {
      const Vec2 back = cut.back(), corner = tight[i], ahead = tight[i + 1];
      const double largest = std::min(distance(back, corner), 0.5 * distance(corner, ahead));
      bool chord = false;
      double s = largest;
      for (int k = 0; k < kChordHalvings && s > 0.0 && !chord; ++k, s *= 0.5) {
        const Vec2 p = towards(corner, back, s), q = towards(corner, ahead, s);
        if (space.segment_free(p, q) && space.segment_free(back, p) && space.segment_free(q, ahead)) {
          cut.push_back(p);
          cut.push_back(q);
          chord = true;
        }
      }
      if (!chord) cut.push_back(corner);
    }
    cut.push_back(tight.back());
    std::vector<Vec2> next = shortcut_path(space, cut);
    const double after = polyline_length(next);
    if (!(after < before)) break;
    tight = std::move(next);
    if (before - after < tolerance_m) break;
  }
  return tight;
}

}  // namespace hp
