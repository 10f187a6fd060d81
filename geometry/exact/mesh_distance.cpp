#include "hangarplan/geometry/mesh_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace hp {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Segment = K::Segment_3;
using Triangle = K::Triangle_3;
using Ray = K::Ray_3;
using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

Point point(Vec3 v) { return {v.x, v.y, v.z}; }

// Segment to triangle: zero if they meet; otherwise the nearest pair has a segment end or a triangle
// edge in it, so the minimum over those (point-triangle, segment-segment) distances is exact.
double squared_distance(const Segment& s, const Triangle& t) {
  if (CGAL::do_intersect(s, t)) return 0.0;
  double d = std::min(CGAL::to_double(CGAL::squared_distance(s.source(), t)), CGAL::to_double(CGAL::squared_distance(s.target(), t)));
  for (int e = 0; e < 3; ++e) d = std::min(d, CGAL::to_double(CGAL::squared_distance(s, Segment(t[e], t[(e + 1) % 3]))));
  return d;
}

}  // namespace

struct MeshDistance::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
  std::optional<std::pair<double, double>> ray_z;
};

std::pair<double, double> MeshDistance::vertical_extent(const TriangleMesh& mesh) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto [a, b, c] = mesh.triangle(k);
    if (Triangle(point(a), point(b), point(c)).is_degenerate()) continue;
    lo = std::min({lo, a.z, b.z, c.z});
    hi = std::max({hi, a.z, b.z, c.z});
  }
  return {lo, hi};
}

MeshDistance::MeshDistance(const TriangleMesh& mesh, std::optional<std::pair<double, double>> ray_z) : impl_(std::make_unique<Impl>()) {
  impl_->ray_z = ray_z;
  impl_->triangles.reserve(mesh.triangles.size());
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto [a, b, c] = mesh.triangle(k);
    Triangle t(point(a), point(b), point(c));
    if (!t.is_degenerate()) impl_->triangles.push_back(t);
  }
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  // Built now, not on the first query, so that threads may share it. The queries are box and ray
  // intersections: CGAL's distance accelerator (a KD-tree) would serve none of them.
  impl_->tree.build();
}

MeshDistance::~MeshDistance() = default;

double MeshDistance::segment_distance(Vec3 a, Vec3 b, double cutoff) const {
  if (impl_->triangles.empty()) return cutoff;
  const Segment s(point(a), point(b));
  const CGAL::Bbox_3 box(std::min(a.x, b.x) - cutoff, std::min(a.y, b.y) - cutoff, std::min(a.z, b.z) - cutoff,
                         std::max(a.x, b.x) + cutoff, std::max(a.y, b.y) + cutoff, std::max(a.z, b.z) + cutoff);
  std::vector<Primitive::Id> near;
  impl_->tree.all_intersected_primitives(box, std::back_inserter(near));
  double best = cutoff * cutoff;
  for (const auto& id : near) best = std::min(best, squared_distance(s, *id));
  return std::sqrt(best);
}

std::optional<double> MeshDistance::top_at(double x, double y) const {
  if (impl_->triangles.empty()) return std::nullopt;
  // A ray straight down from above the whole scene: the first hit is the top surface.
  const CGAL::Bbox_3 b = impl_->tree.bbox();
  const auto [z_lo, z_hi] = impl_->ray_z.value_or(std::pair<double, double>{b.zmin(), b.zmax()});
  const Ray down(Point(x, y, z_hi + 1.0), Point(x, y, z_lo - 1.0));
  std::vector<Tree::Intersection_and_primitive_id<Ray>::Type> hits;
  impl_->tree.all_intersections(down, std::back_inserter(hits));
  std::optional<double> top;
  for (const auto& h : hits)
    if (const Point* p = boost::get<Point>(&h.first)) top = std::max(top.value_or(-1e300), p->z());
    else if (const Segment* seg = boost::get<Segment>(&h.first))
      top = std::max({top.value_or(-1e300), seg->source().z(), seg->target().z()});
  return top;
}

}  // namespace hp
