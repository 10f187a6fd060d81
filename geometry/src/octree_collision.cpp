#include "hangarplan/geometry/octree_collision.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "hangarplan/geometry/indexed_capsule.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace hp {
struct OctreeCollision::Impl {
  std::shared_ptr<const octomap::OcTree> tree;
  Vec3 offset;
  std::unique_ptr<fcl::CollisionObjectd> object;  // null for an empty tree
  VoxelColumns columns;
  std::atomic<std::uint64_t> fcl_queries{0};

  bool fcl_hits(Vec3 a, Vec3 b, double radius);  // tree frame
};

namespace {

// The drone's capsule, one per thread, reshaped in place for every query of every tree: building FCL
// objects per query costs about a third of the check.
struct DroneCapsule {
  std::shared_ptr<fcl::Capsuled> capsule = std::make_shared<fcl::Capsuled>(1.0, 1.0);
  fcl::CollisionObjectd object{capsule};
};

}  // namespace

OctreeCollision::OctreeCollision(std::shared_ptr<const octomap::OcTree> tree, Vec3 tree_offset_m, bool with_index)
    : impl_(std::make_unique<Impl>()) {
  impl_->tree = std::move(tree);
  impl_->offset = tree_offset_m;
  if (impl_->tree && with_index) impl_->columns = VoxelColumns(*impl_->tree);
  if (impl_->tree && impl_->tree->getRoot()) {
    auto geometry = std::make_shared<fcl::OcTreed>(impl_->tree);
    impl_->object = std::make_unique<fcl::CollisionObjectd>(geometry);
    impl_->object->computeAABB();
  }
}

const VoxelColumns& OctreeCollision::voxels() const { return impl_->columns; }

OctreeCollision::~OctreeCollision() = default;

std::uint64_t OctreeCollision::fcl_queries() const { return impl_->fcl_queries.load(std::memory_order_relaxed); }

bool OctreeCollision::Impl::fcl_hits(Vec3 a, Vec3 b, double radius) {
  fcl_queries.fetch_add(1, std::memory_order_relaxed);
  thread_local DroneCapsule drone;
  fcl::Capsuled* capsule = drone.capsule.get();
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
  drone.object.setTransform(pose);
  drone.object.computeAABB();
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;  // FCL's own GJK: faster than libccd here
  fcl::CollisionResultd result;
  fcl::collide(&drone.object, object.get(), request, result);
  return result.isCollision();
}

bool OctreeCollision::fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const {
  return impl_->object && impl_->fcl_hits(a - impl_->offset, b - impl_->offset, radius);
}

bool OctreeCollision::capsule_hits(Vec3 a, Vec3 b, double radius) const {
  if (!impl_->object) return false;
  thread_local std::vector<std::pair<int, int>> undecided;  // indexed_capsule_hits' scratch
  return indexed_capsule_hits(impl_->columns, impl_->tree->getResolution(), a - impl_->offset, b - impl_->offset, radius,
                              [&](Vec3 p, Vec3 q) { return impl_->fcl_hits(p, q, radius); }, undecided);
}

}  // namespace hp
