#include "tiles_command.h"

#include <chrono>
#include <cstdio>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/pipeline.h"

namespace hp {
namespace {

struct SceneAndTiles {
  MeshWorldConfig config;
  MeshScene scene;
  std::unique_ptr<SceneTiles> tiles;
};

SceneAndTiles scene_tiles(const TilesOptions& options, Diagnostics& diagnostics) {
  const Scenario scenario = load_scenario(options.scenario);
  if (!scenario.mesh()) throw InputError(options.scenario, "world.kind", "tiles are the voxels of a mesh world; this scenario is a grid");
  WorldBuildOptions build;
  build.cache_dir = options.cache_dir.value_or(default_voxel_cache_dir());
  SceneAndTiles out{mesh_world_config(scenario, build), {}, nullptr};
  out.scene = load_mesh_scene(out.config, diagnostics);
  out.tiles = make_scene_tiles(out.config, out.scene.selected.solid, out.scene.cache_key);
  return out;
}

}  // namespace

int run_tiles_list(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out) {
  const SceneAndTiles s = scene_tiles(options, diagnostics);
  for (TileId id : s.tiles->tiles()) out << tile_name(id) << "\n";
  return 0;
}

int run_tiles_build(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out) {
  const std::optional<TileId> id = parse_tile_name(options.tile);
  if (!id) throw InputError("--tile", "", "\"" + options.tile + "\" is not a tile name: expected x<i>y<j>, as `hangarplan tiles list` prints them");
  if (options.cache_dir && options.cache_dir->empty()) throw InputError("--cache-dir", "", "a tile is built into a cache folder: give one");
  const auto t0 = std::chrono::steady_clock::now();
  SceneAndTiles s = scene_tiles(options, diagnostics);
  if (s.config.cache_dir.empty())
    throw InputError("--cache-dir", "", "no cache folder (HOME and XDG_CACHE_HOME are unset): give --cache-dir");
  if (!s.tiles->has(*id))
    throw InputError("--tile", "", options.tile + " holds no triangle of " + options.scenario + " (it has " + std::to_string(s.tiles->tiles().size()) +
                                       " tiles: `hangarplan tiles list` names them)");
  const bool built = s.tiles->build_into_cache(*id, diagnostics);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char line[64];
  std::snprintf(line, sizeof line, " in %.2f s", seconds);
  out << options.tile << (built ? ": built into " : ": already in ") << s.tiles->tile_file(*id) << (built ? line : "") << "\n";
  return 0;
}

}  // namespace hp
