#pragma once
// A real city as a World (mesh mode), built in Recast's stages, each a plain step: import the meshes
// (assimp, our CityJSON reader), select the obstacle and ground classes (mesh_classes.h), voxelize
// both into an octree (or load mesh and octree from the voxel cache), index the voxels FCL can
// report, the ground model (ground_model.h), a raster LayerSpace per layer for the planners, over the
// ground (flight_surface.h) or the datum, hangars placed (hangar_placement.h) where a pad has a free
// climb to the top layer. Every flown leg is checked by FCL against the octree and by CGAL against
// the selected triangles.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/ground_model.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/geometry/mesh_classes.h"
#include "hangarplan/geometry/scene_tiles.h"
#include "hangarplan/planning/hangar_placement.h"
#include "hangarplan/planning/mesh_layer_space.h"
#include "hangarplan/planning/mesh_scene.h"
#include "hangarplan/planning/scenario.h"
#include "hangarplan/planning/world.h"

namespace hp {

// What was built, for the terminal and the benchmark (the times of the stages go to Diagnostics).
struct MeshWorldStats {
  bool from_cache = false;      // every tile loaded from the cache
  std::size_t tiles = 0;
  std::size_t octree_nodes = 0;  // over all tiles
  std::uint64_t memory_budget_bytes = 0;  // --max-memory
  std::vector<MemoryPart> memory;         // what the world keeps whole, counted against it (the tiles have the rest)
};

// Given where pads can stand, the hangars (the pipeline passes place_hangars over the scenario).
using HangarPlacer = std::function<std::vector<Hangar>(const PadSites&)>;

class MeshPlanWorld final : public World, private PadSites {
 public:
  // Throws InputError (file, key path) on bad meshes, hangars or endpoints.
  MeshPlanWorld(const MeshWorldConfig& config, const HangarPlacer& place, Diagnostics& diagnostics);
  ~MeshPlanWorld() override;

  const std::vector<Hangar>& hangars() const override { return hangars_; }
  std::map<int, const LayerSpace*> layers() const override;
  const LayerSpace& footprint() const override { return *footprint_; }
  LegCheck check_leg(const std::vector<Vec3>& waypoints_m) const override;
  // With a voxel cache: the scene's cache key and what the layer spaces are made with.
  std::optional<std::uint64_t> content_key() const override { return content_key_; }
  // Once built, every const member may be called from several threads at once: the layer spaces and
  // the ground are immutable, the tiles behind check_leg and the pad queries lock what they share
  // (scene_tiles.h).
  bool concurrent_queries() const override { return true; }

  const MeshWorldConfig& config() const { return config_; }
  const ImportedMesh& imported() const { return imported_; }
  // The selected triangles (obstacles and ground), what the legs are checked against.
  const SelectedMesh& selected() const { return selected_; }
  const GroundModel& ground() const { return ground_; }
  // The height the layer of altitude h (one of layers_m) is flown at over xy.
  double layer_height(int h, Vec2 xy) const;
  // The voxels, FCL and CGAL, tile by tile.
  const SceneTiles& tiles() const { return *tiles_; }
  const MeshWorldStats& stats() const { return stats_; }
  double clearance_m() const { return config_.clearance_m; }
  // The pad height for a hangar at (x, y): the top surface there (a roof or the ground).
  double pad_height(Vec2 xy) const;
  // Whether a drone can climb from a pad at p to the top layer without touching anything.
  bool climb_free(Vec3 pad) const;
  // The pads stand on a roof or the ground, whose surface voxels reach up to a voxel above it: the
  // checks of a climb start the clearance and two voxels above the pad (the take-off and landing zone
  // is the hangar's own).
  double pad_lift_m() const;

 private:
  std::optional<std::uint64_t> content_key_;
  // PadSites: free ground and flat low roofs with a free climb.
  std::vector<Vec2> candidates() const override;
  std::optional<Vec2> site_of(const Endpoint& where) const override;
  std::string extent() const override;
  std::optional<GeoOrigin> geo_origin() const override { return imported_.report.origin ? imported_.report.origin : config_.origin; }
  Vec3 pad_at(Vec2 xy, std::optional<double> z_m) const override { return {xy.x, xy.y, z_m.value_or(pad_height(xy))}; }
  std::string unusable(const Vec3& pad) const override;
  std::string note(const Vec3& pad) const override;
  // Is the surface at xy level (within 0.25 m at the clearance around it) at height z?
  bool flat_at(Vec2 xy, double z) const;
  // "the roof of Building/RoofSurface at 14.2 m, 11.8 m above the ground" if the pad stands on one.
  std::string roof_of(const Vec3& pad) const;

  std::vector<Vec3> checked_path(const std::vector<Vec3>& waypoints) const;
  // The stages, each part counted against the budget before it is made (throws SettingError).
  void build(MemoryBudget& budget, const HangarPlacer& place, Diagnostics& diagnostics);

  MeshWorldConfig config_;
  ImportedMesh imported_;
  SelectedMesh selected_;
  GroundModel ground_;
  std::unique_ptr<SceneTiles> tiles_;
  std::vector<std::unique_ptr<MeshLayerSpace>> spaces_;
  std::unique_ptr<MeshLayerSpace> footprint_;
  std::vector<Hangar> hangars_;
  MeshWorldStats stats_;
};

}  // namespace hp
