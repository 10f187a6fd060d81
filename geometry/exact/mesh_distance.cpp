#include "hangarplan/geometry/mesh_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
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

// The squared distance from the segment p + t d, t in [0, 1], to the box: a convex function of t that
// is one quadratic between the t at which the segment crosses a face's plane, so its least is where
// one of those pieces has its vertex or at a piece's end.
double squared_distance(Point p, K::Vector_3 d, const CGAL::Bbox_3& box) {
  double cuts[8] = {0.0, 1.0};
  int n = 2;
  for (int a = 0; a < 3; ++a)
    if (d[a] != 0.0)
      for (double face : {box.min(a), box.max(a)})
        if (const double t = (face - p[a]) / d[a]; t > 0.0 && t < 1.0) cuts[n++] = t;
  std::sort(cuts, cuts + n);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    // On (cuts[k], cuts[k + 1]) each axis is below, inside or above the box throughout: sum its
    // a t^2 + b t + c.
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    double qa = 0.0, qb = 0.0, qc = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double at = p[a] + mid * d[a];
      const double face = at < box.min(a) ? box.min(a) : at > box.max(a) ? box.max(a) : at;
      if (face == at) continue;
      const double off = p[a] - face;  // (off + t d)^2
      qa += d[a] * d[a];
      qb += 2.0 * off * d[a];
      qc += off * off;
    }
    const double t = qa > 0.0 ? std::clamp(-qb / (2.0 * qa), cuts[k], cuts[k + 1]) : cuts[k];
    best = std::min(best, std::max(0.0, (qa * t + qb) * t + qc));
  }
  return best;
}

// A branch and bound over the tree for the least distance: a node whose box is no nearer than the
// best triangle so far is not opened, the nearer child first. The boxes' distances are only bounds
// (rounding can make one a hair too large: it is shrunk by a relative 1e-9 and an absolute 1e-9 m);
// the answer is the triangles' own distances, so it is the minimum over every triangle to the bit.
class NearestToSegment {
 public:
  using Priority = double;
  NearestToSegment(const Segment& s, double cutoff) : s_(s), p_(s.source()), d_(s.to_vector()), best_(cutoff * cutoff) {}
  bool go_further() const { return best_ > 0.0; }
  void intersection(const Segment&, const Primitive& primitive) {
    const Triangle& t = *primitive.id();
    if (may_be_nearer(t.bbox())) best_ = std::min(best_, squared_distance(s_, t));
  }
  template <class Node>
  bool do_intersect(const Segment&, const Node& node) const {
    return may_be_nearer(node.bbox());
  }
  template <class Node>
  std::pair<bool, Priority> do_intersect_with_priority(const Segment&, const Node& node) const {
    const double lower = bound(node.bbox());
    return {lower < best_, -lower};
  }
  double best() const { return best_; }

 private:
  double bound(const CGAL::Bbox_3& box) const { return squared_distance(p_, d_, box) * (1.0 - 1e-9) - 1e-9; }
  bool may_be_nearer(const CGAL::Bbox_3& box) const { return bound(box) < best_; }
  const Segment& s_;
  Point p_;
  K::Vector_3 d_;
  double best_;
};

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
  NearestToSegment nearest(s, cutoff);
  impl_->tree.traversal_with_priority(s, nearest);
  return std::sqrt(nearest.best());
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
