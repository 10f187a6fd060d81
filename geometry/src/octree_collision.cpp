#include "hangarplan/geometry/octree_collision.h"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

namespace hp {

struct OctreeCollision::Impl {
  std::shared_ptr<const octomap::OcTree> tree;
  Vec3 offset;
  std::unique_ptr<fcl::CollisionObjectd> object;  // null for an empty tree
  // One capsule reused for every query (reshaped in place): building FCL objects per query costs
  // about a third of the check.
  std::shared_ptr<fcl::Capsuled> capsule = std::make_shared<fcl::Capsuled>(1.0, 1.0);
  std::unique_ptr<fcl::CollisionObjectd> drone = std::make_unique<fcl::CollisionObjectd>(capsule);
};

OctreeCollision::OctreeCollision(std::shared_ptr<const octomap::OcTree> tree, Vec3 tree_offset_m)
    : impl_(std::make_unique<Impl>()) {
  impl_->tree = std::move(tree);
  impl_->offset = tree_offset_m;
  if (impl_->tree && impl_->tree->getRoot()) {
    auto geometry = std::make_shared<fcl::OcTreed>(impl_->tree);
    impl_->object = std::make_unique<fcl::CollisionObjectd>(geometry);
    impl_->object->computeAABB();
  }
}

OctreeCollision::~OctreeCollision() = default;

bool OctreeCollision::capsule_hits(Vec3 a, Vec3 b, double radius) const {
  if (!impl_->object) return false;
  const Eigen::Vector3d pa(a.x - impl_->offset.x, a.y - impl_->offset.y, a.z - impl_->offset.z);
  const Eigen::Vector3d pb(b.x - impl_->offset.x, b.y - impl_->offset.y, b.z - impl_->offset.z);
  const Eigen::Vector3d axis = pb - pa;
  const double length = axis.norm();
  // FCL's capsule lies along its local z axis, centred on the origin; a zero-length one is a sphere.
  impl_->capsule->radius = radius;
  impl_->capsule->lz = length;
  impl_->capsule->computeLocalAABB();
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = 0.5 * (pa + pb);
  if (length > 0.0) pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  fcl::CollisionObjectd& drone = *impl_->drone;
  drone.setTransform(pose);
  drone.computeAABB();
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;  // FCL's own GJK: faster than libccd here
  fcl::CollisionResultd result;
  fcl::collide(&drone, impl_->object.get(), request, result);
  return result.isCollision();
}

}  // namespace hp
