#pragma once
// Distances to the original triangles (CGAL AABB tree), the exact re-check of mesh-mode legs: a leg is
// clear iff every segment stays at least the drone's radius from every triangle. Lives in its own
// library target (hp_exact): CGAL is slow to compile and needs -frounding-math.
//
// Threads: once constructed, its queries may be called from several threads at once (the tree is
// built in the constructor; the queries only read it).

#include <memory>
#include <optional>
#include <utility>

#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

class MeshDistance {
 public:
  // ray_z: the heights top_at's vertical ray runs between (none: over the mesh's own triangles). A
  // part of a scene asked with the scene's extent answers to the bit as the whole scene would.
  explicit MeshDistance(const TriangleMesh& mesh, std::optional<std::pair<double, double>> ray_z = std::nullopt);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  // The lowest and highest z of the mesh's non-degenerate triangles (what top_at's ray spans).
  static std::pair<double, double> vertical_extent(const TriangleMesh& mesh);

  // The distance from segment a-b to the nearest triangle, or `cutoff` if none is nearer than that.
  double segment_distance(Vec3 a, Vec3 b, double cutoff) const;
  // The height of the highest triangle above (x, y), if any: where a pad on a roof or the ground sits.
  std::optional<double> top_at(double x, double y) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hp
