#pragma once
// The first stage of a mesh world, on its own so that `hangarplan tiles` can build tiles without
// the rest: the scenario's meshes imported (or the triangles kept in the voxel cache), checked for a
// unit or up-axis mistake, their classes selected into obstacles and ground (mesh_classes.h); and
// the settings of the scene's tiles (scene_tiles.h).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/georef.h"
#include "hangarplan/geometry/mesh_classes.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/scene_tiles.h"
#include "hangarplan/planning/scenario.h"

namespace hp {

struct MeshWorldConfig {
  std::string file;                 // the scenario, for error messages
  MeshSpec mesh;
  std::vector<int> layers_m;        // ascending
  double clearance_m = 1.5;         // the drone's radius + safety margin
  double hangar_spacing_m = 12000.0;  // a generated layout's spacing: its candidate sites are a sixth of it apart
  std::string cache_dir;            // empty: no voxel cache
  std::uint64_t max_memory_bytes = kDefaultMemoryBytes;  // the whole process's budget (--max-memory, memory_budget.h)
  std::uint64_t tile_memory_bytes = 0;  // the tiles' own cap within it (--tile-memory); 0: what the budget leaves them
  unsigned workers = 0;             // tiles built at once; 0: one per core
  bool lattice_planner = false;     // legs are planned by the lattice planner: its move tables and searches count
  std::optional<GeoOrigin> origin;  // world.origin; with a CRS and none, the middle of the model
};

// world.tile_m when the scenario gives none: tiles of this many voxels a side (256 m at 1 m). A leg
// loads the octree of every tile it passes for FCL's check: at 100 km2 of the NYC mosaic, 256 m
// tiles plan 20 warm missions in 54 s where 512 m tiles take 66 s, with the same cold build.
inline constexpr double kDefaultTileVoxels = 256.0;

// The import settings of a scenario's mesh source; origin: the planning frame's, if the scenario (or
// the plan) gives one.
MeshImportConfig mesh_import_config(const MeshSource& source, const std::optional<GeoOrigin>& origin);

struct MeshScene {
  ImportedMesh imported;
  SelectedMesh selected;   // what is voxelized and checked against
  std::string cache_key;   // voxel_cache_key of the scene; empty without a cache
};

// Throws InputError (file, key path) on meshes that cannot be read, probably wrong units or no
// triangle selected.
MeshScene load_mesh_scene(const MeshWorldConfig& config, Diagnostics& diagnostics);

// The checks of an imported scene, whole or file by file (tile_sources.h): a size that is probably a
// unit mistake (an error: smaller than a house, wider than a region) or an up-axis one (a warning:
// taller than its narrower side is wide), from the bounds of every triangle imported; no triangle
// selected (an error), or a name in world.obstacles or world.ground that no class matches (probably
// a typo: it says which classes there are); a file most of whose vertices no triangle uses.
void check_scene_size(const Box3& bounds, const MeshSource& source, const std::string& file, Diagnostics& diagnostics);
void report_selection(std::size_t solid_triangles, const std::vector<std::string>& unmatched, const std::vector<std::string>& class_names,
                      const std::string& file, Diagnostics& diagnostics);
void warn_unused_vertices(const ImportedFile& file, Diagnostics& diagnostics);

// The tiles hold at most share_bytes (the budget's share left them), or tile_memory_bytes if less.
SceneTilesConfig scene_tiles_config(const MeshWorldConfig& config, const std::string& cache_key, std::uint64_t share_bytes);
// The tiles of a scene's selected triangles (kept by reference); throws InputError at world.tile_m
// on a size that is no whole number of voxels.
std::unique_ptr<SceneTiles> make_scene_tiles(const MeshWorldConfig& config, const TriangleMesh& solid, const std::string& cache_key,
                                             std::uint64_t share_bytes);

}  // namespace hp
