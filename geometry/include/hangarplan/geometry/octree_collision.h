#pragma once
// The collision authority of mesh mode: FCL's capsule against the voxel octree. The drone is a
// capsule of the given radius around each flown segment; a segment is free iff FCL finds no contact
// with an occupied voxel (unknown space counts as free, as in FCL). An empty tree is never handed
// to FCL (its distance query crashes on one).
//
// capsule_hits gives FCL's answer faster, through an index of the voxels FCL can report
// (indexed_capsule.h).
// fcl_capsule_hits asks FCL alone (what capsule_hits is tested against).
//
// Threads: once constructed, every query may be called from several threads at once (each thread
// has its own capsule; FCL and OctoMap only read the tree).

#include <cstdint>
#include <memory>

#include "hangarplan/geometry/vec.h"

namespace octomap {
class OcTree;
}

namespace hp {

class VoxelColumns;

class OctreeCollision {
 public:
  // tree_offset_m: the octree's frame is the planning frame minus this offset. Without the index,
  // only fcl_capsule_hits may be asked (the scene's tiles keep their indexes apart).
  OctreeCollision(std::shared_ptr<const octomap::OcTree> tree, Vec3 tree_offset_m, bool with_index = true);
  ~OctreeCollision();
  OctreeCollision(const OctreeCollision&) = delete;
  OctreeCollision& operator=(const OctreeCollision&) = delete;

  // Segment a-b in the planning frame; radius > 0.
  bool capsule_hits(Vec3 a, Vec3 b, double radius) const;
  bool fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const;

  std::uint64_t fcl_queries() const;  // FCL collision queries so far, by both checks
  const VoxelColumns& voxels() const;  // the index of the voxels FCL can touch (also what the layer rasters are made of)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hp
