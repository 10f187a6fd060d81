#include "hangarplan/geometry/octree_collision.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "hangarplan/geometry/voxel_columns.h"

namespace hp {
namespace {

Vec3 lerp(Vec3 a, Vec3 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)}; }

}  // namespace

struct OctreeCollision::Impl {
  std::shared_ptr<const octomap::OcTree> tree;
  Vec3 offset;
  std::unique_ptr<fcl::CollisionObjectd> object;  // null for an empty tree
  VoxelColumns columns;
  // One capsule reused for every query (reshaped in place): building FCL objects per query costs
  // about a third of the check.
  std::shared_ptr<fcl::Capsuled> capsule = std::make_shared<fcl::Capsuled>(1.0, 1.0);
  std::unique_ptr<fcl::CollisionObjectd> drone = std::make_unique<fcl::CollisionObjectd>(capsule);

  std::vector<std::pair<int, int>> undecided;  // reused by capsule_hits
  std::uint64_t fcl_queries = 0;

  bool fcl_hits(Vec3 a, Vec3 b, double radius);  // tree frame
};

OctreeCollision::OctreeCollision(std::shared_ptr<const octomap::OcTree> tree, Vec3 tree_offset_m)
    : impl_(std::make_unique<Impl>()) {
  impl_->tree = std::move(tree);
  impl_->offset = tree_offset_m;
  if (impl_->tree) impl_->columns = VoxelColumns(*impl_->tree);
  if (impl_->tree && impl_->tree->getRoot()) {
    auto geometry = std::make_shared<fcl::OcTreed>(impl_->tree);
    impl_->object = std::make_unique<fcl::CollisionObjectd>(geometry);
    impl_->object->computeAABB();
  }
}

const VoxelColumns& OctreeCollision::voxels() const { return impl_->columns; }

OctreeCollision::~OctreeCollision() = default;

std::uint64_t OctreeCollision::fcl_queries() const { return impl_->fcl_queries; }

bool OctreeCollision::Impl::fcl_hits(Vec3 a, Vec3 b, double radius) {
  ++fcl_queries;
  const Eigen::Vector3d pa(a.x, a.y, a.z), pb(b.x, b.y, b.z);
  const Eigen::Vector3d axis = pb - pa;
  const double length = axis.norm();
  // FCL's capsule lies along its local z axis, centred on the origin; a zero-length one is a sphere.
  capsule->radius = radius;
  capsule->lz = length;
  capsule->computeLocalAABB();
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = 0.5 * (pa + pb);
  if (length > 0.0) pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  drone->setTransform(pose);
  drone->computeAABB();
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;  // FCL's own GJK: faster than libccd here
  fcl::CollisionResultd result;
  fcl::collide(drone.get(), object.get(), request, result);
  return result.isCollision();
}

bool OctreeCollision::fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const {
  return impl_->object && impl_->fcl_hits(a - impl_->offset, b - impl_->offset, radius);
}

bool OctreeCollision::capsule_hits(Vec3 a, Vec3 b, double radius) const {
  if (!impl_->object) return false;
  const Vec3 pa = a - impl_->offset, pb = b - impl_->offset;
  const double voxel_m = impl_->tree->getResolution();
  // The capsule is the union of the capsules around the pieces of its segment; short pieces keep
  // each piece's bounding box tight around a slanted segment.
  const double pieces_real = std::ceil(distance(pa, pb) / std::max(2.0 * radius, 4.0 * voxel_m));
  if (!(pieces_real <= 1e5)) return impl_->fcl_hits(pa, pb, radius);  // beyond any city (or not a number): FCL alone
  const int pieces = std::max(1, static_cast<int>(pieces_real));
  auto point = [&](int k) { return k == pieces ? pb : lerp(pa, pb, static_cast<double>(k) / pieces); };
  // A hair over the radius, so that no contact FCL's tolerances could report lies outside the box.
  const double grow = radius + 1e-3 * voxel_m;
  std::vector<std::pair<int, int>>& undecided = impl_->undecided;  // runs of pieces [first, last)
  undecided.clear();
  for (int k = 0; k < pieces; ++k) {
    const Vec3 p = point(k), q = point(k + 1);
    const Vec3 lo{std::min(p.x, q.x) - grow, std::min(p.y, q.y) - grow, std::min(p.z, q.z) - grow};
    const Vec3 hi{std::max(p.x, q.x) + grow, std::max(p.y, q.y) + grow, std::max(p.z, q.z) + grow};
    if (!impl_->columns.any_occupied(lo, hi)) continue;  // no occupied voxel near: FCL has nothing to find
    // A point of the segment inside an occupied voxel: the capsule around it overlaps that voxel by
    // its whole radius, a contact FCL reports.
    const int samples = static_cast<int>(std::ceil(distance(p, q) / (0.5 * voxel_m)));
    for (int i = 0; i <= samples; ++i)
      if (impl_->columns.occupied_at(lerp(p, q, samples ? static_cast<double>(i) / samples : 0.0))) return true;
    if (!undecided.empty() && undecided.back().second == k)
      undecided.back().second = k + 1;
    else
      undecided.emplace_back(k, k + 1);
  }
  // Near a building but not through it: FCL decides.
  for (auto [first, last] : undecided)
    if (impl_->fcl_hits(point(first), point(last), radius)) return true;
  return false;
}

}  // namespace hp
