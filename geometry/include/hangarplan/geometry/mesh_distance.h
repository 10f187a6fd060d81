#pragma once
// Distances to the original triangles (CGAL AABB tree), the exact re-check of mesh-mode legs: a leg is
// clear iff every segment stays at least the drone's radius from every triangle. Lives in its own
// library target (hp_exact): CGAL is slow to compile and needs -frounding-math.

#include <memory>
#include <optional>

#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  // The distance from segment a-b to the nearest triangle, or `cutoff` if none is nearer than that.
  double segment_distance(Vec3 a, Vec3 b, double cutoff) const;
  // The height of the highest triangle above (x, y), if any: where a pad on a roof or the ground sits.
  std::optional<double> top_at(double x, double y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hp
