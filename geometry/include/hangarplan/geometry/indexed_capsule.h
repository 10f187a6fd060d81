#pragma once
// FCL's answer to a capsule check, faster: an index of the voxels FCL can report (VoxelColumns)
// settles the pieces of the segment with no occupied voxel in reach (free) and those that pass
// through an occupied voxel (a hit); fcl(p, q) decides the runs of pieces in between, the ones that
// pass near a building. OctreeCollision::capsule_hits is this with its own FCL object; the scene's
// tiles use it with an index always in memory and an octree loaded only when FCL is asked.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "hangarplan/geometry/vec.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace hp {

// a, b in the index's frame (the tree's); radius > 0; undecided: scratch, reused between calls.
template <class Fcl>
bool indexed_capsule_hits(const VoxelColumns& index, double voxel_m, Vec3 a, Vec3 b, double radius, Fcl&& fcl,
                          std::vector<std::pair<int, int>>& undecided) {
  auto lerp = [](Vec3 p, Vec3 q, double t) { return Vec3{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)}; };
  // The capsule is the union of the capsules around the pieces of its segment; short pieces keep
  // each piece's bounding box tight around a slanted segment.
  const double pieces_real = std::ceil(distance(a, b) / std::max(2.0 * radius, 4.0 * voxel_m));
  if (!(pieces_real <= 1e5)) return fcl(a, b);  // beyond any city (or not a number): FCL alone
  const int pieces = std::max(1, static_cast<int>(pieces_real));
  auto point = [&](int k) { return k == pieces ? b : lerp(a, b, static_cast<double>(k) / pieces); };
  // A hair over the radius, so that no contact FCL's tolerances could report lies outside the box.
  const double grow = radius + 1e-3 * voxel_m;
  undecided.clear();  // runs of pieces [first, last)
  for (int k = 0; k < pieces; ++k) {
    const Vec3 p = point(k), q = point(k + 1);
    const Vec3 lo{std::min(p.x, q.x) - grow, std::min(p.y, q.y) - grow, std::min(p.z, q.z) - grow};
    const Vec3 hi{std::max(p.x, q.x) + grow, std::max(p.y, q.y) + grow, std::max(p.z, q.z) + grow};
    if (!index.any_occupied(lo, hi)) continue;  // no occupied voxel near: FCL has nothing to find
    // A point of the segment inside an occupied voxel: the capsule around it overlaps that voxel by
    // its whole radius, a contact FCL reports.
    const int samples = static_cast<int>(std::ceil(distance(p, q) / (0.5 * voxel_m)));
    for (int i = 0; i <= samples; ++i)
      if (index.occupied_at(lerp(p, q, samples ? static_cast<double>(i) / samples : 0.0))) return true;
    if (!undecided.empty() && undecided.back().second == k)
      undecided.back().second = k + 1;
    else
      undecided.emplace_back(k, k + 1);
  }
  for (auto [first, last] : undecided)
    if (fcl(point(first), point(last))) return true;
  return false;
}

}  // namespace hp
