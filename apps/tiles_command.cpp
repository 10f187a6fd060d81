#include "tiles_command.h"

#include <chrono>
#include <cstdio>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/pipeline.h"
#include "hangarplan/planning/setting_keys.h"
#include "hangarplan/planning/tile_sources.h"

namespace hp {
namespace {

MeshWorldConfig tiles_config(const TilesOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  if (!scenario.mesh()) throw InputError(options.scenario, "world.kind", "tiles are the voxels of a mesh world; this scenario is a grid");
  WorldBuildOptions build;
  build.cache_dir = options.cache_dir.value_or(default_voxel_cache_dir());
  return mesh_world_config(scenario, build);
}

struct SceneAndTiles {
  MeshScene scene;
  std::unique_ptr<SceneTiles> tiles;
};

SceneAndTiles scene_tiles(const MeshWorldConfig& config, Diagnostics& diagnostics) {
  SceneAndTiles out{load_mesh_scene(config, diagnostics), nullptr};
  out.tiles = make_scene_tiles(config, out.scene.selected.solid, out.scene.cache_key, config.max_memory_bytes);
  return out;
}

std::string no_such_tile(const TilesOptions& options, std::size_t tiles) {
  return options.tile + " holds no triangle of " + options.scenario + " (it has " + std::to_string(tiles) + " tiles: `hangarplan tiles list` names them)";
}

struct TileBuilt {
  bool built = false;
  std::string file;
  std::string from;  // what was read
};

// From the tile's own triangles, if `tiles list` stored them for the sources as they are now.
std::optional<TileBuilt> build_from_manifest(const TilesOptions& options, const MeshWorldConfig& config, TileId id, Diagnostics& diagnostics) {
  const auto manifest = load_tile_manifest(config, diagnostics);
  if (!manifest) {
    diagnostics.warning("no tile manifest for " + options.scenario + "'s sources as they are now in " + config.cache_dir +
                        " (`hangarplan tiles list` with the same --cache-dir writes one): reading the whole scene");
    return std::nullopt;
  }
  if (!manifest->has(id)) throw InputError("--tile", "", no_such_tile(options, manifest->tiles.size()));
  const SceneTilesConfig tiles = scene_tiles_config(config, manifest->scene_key, config.max_memory_bytes);
  const VoxelCache cache = tile_cache(tiles, id);
  const auto triangles = cache.load_mesh(*manifest->hash_of(id));
  if (!triangles) {
    diagnostics.warning(cache.mesh_file() + ": the tile's triangles are missing, damaged or not those its manifest lists: reading the whole scene");
    return std::nullopt;
  }
  try {
    const TileGrid grid(manifest->scene_bounds, tiles.tile_m, tiles.resolution_m);
    return TileBuilt{build_tile_into_cache(triangles->mesh, grid, id, tiles, diagnostics), cache.octree_file(),
                     "its " + std::to_string(triangles->mesh.triangles.size()) + " triangles"};
  } catch (const SettingError& e) {
    throw_input_error(config.file, e);
  }
}

}  // namespace

int run_tiles_list(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out) {
  if (options.cache_dir && options.cache_dir->empty()) throw InputError("--cache-dir", "", "the tiles' triangles are kept for the jobs in a cache folder: give one");
  // The names last: a batch system may start a job on the first line.
  for (TileId id : list_tile_sources(tiles_config(options), diagnostics).tiles) out << tile_name(id) << "\n";
  return 0;
}

int run_tiles_build(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out) {
  const std::optional<TileId> id = parse_tile_name(options.tile);
  if (!id) throw InputError("--tile", "", "\"" + options.tile + "\" is not a tile name: expected x<i>y<j>, as `hangarplan tiles list` prints them");
  if (options.cache_dir && options.cache_dir->empty()) throw InputError("--cache-dir", "", "a tile is built into a cache folder: give one");
  const auto t0 = std::chrono::steady_clock::now();
  const MeshWorldConfig config = tiles_config(options);
  if (config.cache_dir.empty())
    throw InputError("--cache-dir", "", "no cache folder (HOME and XDG_CACHE_HOME are unset): give --cache-dir");
  std::optional<TileBuilt> done = build_from_manifest(options, config, *id, diagnostics);
  if (!done) {
    SceneAndTiles s = scene_tiles(config, diagnostics);
    if (!s.tiles->has(*id)) throw InputError("--tile", "", no_such_tile(options, s.tiles->tiles().size()));
    done = TileBuilt{s.tiles->build_into_cache(*id, diagnostics), s.tiles->tile_file(*id), "the whole scene"};
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char line[64];
  std::snprintf(line, sizeof line, " in %.2f s from ", seconds);
  out << options.tile << (done->built ? ": built into " : ": already in ") << done->file << (done->built ? line + done->from : "") << "\n";
  return 0;
}

}  // namespace hp
