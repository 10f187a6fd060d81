#pragma once
// A real city for the pipeline (mesh mode): the meshes imported (assimp), voxelized into an octree
// (cached as .bt, keyed by a hash of the inputs and parameters), a raster LayerSpace per layer for the
// planners, FCL against the octree and CGAL against the original triangles for every flown leg.

#include <memory>
#include <optional>
#include <string>

#include <octomap/OcTree.h>

#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/progress.h"
#include "hangarplan/planning/mesh_layer_space.h"
#include "plan_world.h"
#include "scenario.h"

namespace hp {

struct MeshWorldOptions {
  std::string cache_dir;   // empty: no cache
  Progress* progress = nullptr;
  std::uint64_t max_memory_bytes = std::uint64_t{8} << 30;  // the voxelizer's limit (--max-memory)
};

// Where the run's time went, for the CLI and the benchmark.
struct MeshWorldTimings {
  double import_s = 0.0;
  double voxelize_s = 0.0;  // or the cache load
  double layers_s = 0.0;
  bool from_cache = false;
  std::string cache_file;
  std::size_t occupied_voxels = 0;
  std::size_t octree_nodes = 0;
};

// The default cache folder: $HANGARPLAN_CACHE_DIR, else $XDG_CACHE_HOME/hangarplan, else ~/.cache/hangarplan.
std::string default_cache_dir();

class MeshPlanWorld final : public PlanWorld {
 public:
  // Throws InputError (file, key path) on bad meshes, hangars or endpoints.
  MeshPlanWorld(const Scenario& scenario, const MeshWorldOptions& options);

  const std::vector<Hangar>& hangars() const override { return hangars_; }
  const std::vector<MissionEnds>& mission_ends() const override { return ends_; }
  std::map<int, const LayerSpace*> layers() const override;
  const LayerSpace& buildings() const override { return *footprint_; }
  LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const override;
  nlohmann::ordered_json world_json() const override;
  std::string summary() const override;

  const ImportedMesh& imported() const { return imported_; }
  const octomap::OcTree& octree() const { return *tree_; }
  Vec3 tree_offset() const { return tree_offset_; }
  const OctreeCollision& collision() const { return *collision_; }
  const MeshDistance& distance() const { return *distance_; }
  const MeshWorldTimings& timings() const { return timings_; }
  double clearance_m() const { return clearance_m_; }
  // The pad height for a hangar at (x, y): the top surface there (a roof) or the ground (z = 0).
  double pad_height(Vec2 xy) const;
  // Whether a drone can climb from a pad at p to the top layer without touching anything.
  bool climb_free(Vec3 pad) const;
  // The pads stand on a roof or the ground, whose surface voxels reach up to a voxel above it: the
  // checks of a climb start the clearance and two voxels above the pad (the take-off and landing zone
  // is the hangar's own).
  double pad_lift_m() const;

 private:
  void place_hangars(const Scenario& s);
  std::vector<Vec3> checked_path(const std::vector<Vec3>& waypoints) const;

  const Scenario& scenario_;
  ImportedMesh imported_;
  Vec3 tree_offset_;
  std::shared_ptr<octomap::OcTree> tree_;
  std::unique_ptr<OctreeCollision> collision_;
  std::unique_ptr<MeshDistance> distance_;
  std::vector<std::unique_ptr<MeshLayerSpace>> spaces_;
  std::unique_ptr<MeshLayerSpace> footprint_;
  std::vector<Hangar> hangars_;
  std::vector<MissionEnds> ends_;
  double clearance_m_ = 0.0;
  double top_layer_m_ = 0.0;
  MeshWorldTimings timings_;
};

}  // namespace hp
