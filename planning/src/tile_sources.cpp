#include "hangarplan/planning/tile_sources.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/planning/setting_keys.h"

namespace hp {
namespace {

// The manifest's entry: none without a cache or when a source cannot be looked at.
std::optional<VoxelCache> tile_manifest_cache(const MeshWorldConfig& config) {
  if (config.cache_dir.empty()) return std::nullopt;
  const MeshSpec& m = config.mesh;
  const auto stamp = voxel_source_stamp(mesh_import_config(m.source, config.origin), m.classes, m.resolution_m, m.fill_interior);
  if (!stamp) return std::nullopt;
  return VoxelCache(config.cache_dir, *stamp + tile_size_name(scene_tiles_config(config, "", config.max_memory_bytes).tile_m));
}

// Each tile's triangles, file by file, appended to a part of its own in the cache folder (named for
// this run, so that two lists do not mix), then gathered into the tile's entry.
class TileParts {
 public:
  explicit TileParts(const SceneTilesConfig& tiles) : tiles_(tiles) {
    char run[64];
    std::snprintf(run, sizeof run, ".part-%ld-%llx", static_cast<long>(getpid()),
                  static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count()));
    suffix_ = run;
    std::error_code ec;
    std::filesystem::create_directories(tiles.cache_dir, ec);
  }
  ~TileParts() {  // the parts of a list that failed
    std::error_code ec;
    for (TileId id : touched_) std::filesystem::remove(part_file(id), ec);
  }
  TileParts(const TileParts&) = delete;
  TileParts& operator=(const TileParts&) = delete;

  void append(TileId id, const TriangleMesh& triangles) {
    const std::string file = part_file(id);
    touched_.insert(id);
    const std::string record = serialize(ImportedMesh{triangles, {}});
    const std::uint64_t length = record.size();
    std::ofstream out(file, std::ios::binary | std::ios::app);
    out.write(reinterpret_cast<const char*>(&length), sizeof length);
    out.write(record.data(), static_cast<std::streamsize>(record.size()));
    if (!out) throw OutputError(file, "a tile's triangles could not be written");
  }
  // The tile's triangles in the order they came, its part removed.
  TriangleMesh take(TileId id) {
    const std::string file = part_file(id);
    std::string bytes;
    TriangleMesh mesh;
    if (!read_file(file, bytes)) throw OutputError(file, "a tile's triangles could not be read back");
    for (std::size_t at = 0; at < bytes.size();) {
      std::uint64_t length = 0;
      if (bytes.size() - at < sizeof length) throw OutputError(file, "a tile's triangles were cut short");
      std::memcpy(&length, bytes.data() + at, sizeof length);
      at += sizeof length;
      const auto part = length <= bytes.size() - at ? deserialize(bytes.substr(at, length)) : std::nullopt;
      if (!part) throw OutputError(file, "a tile's triangles were damaged");
      mesh.append(part->mesh);
      at += length;
    }
    discard(id);
    return mesh;
  }
  void discard(TileId id) {
    std::error_code ec;
    std::filesystem::remove(part_file(id), ec);
    touched_.erase(id);
  }
  const std::set<TileId>& touched() const { return touched_; }

 private:
  std::string part_file(TileId id) const { return tile_cache(tiles_, id).mesh_file() + suffix_; }
  SceneTilesConfig tiles_;
  std::string suffix_;
  std::set<TileId> touched_;
};

// The bounds of the vertices a mesh's triangles use.
Box3 used_bounds(const TriangleMesh& mesh) {
  Box3 b;
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) b.add(mesh.vertices[v]);
  return b;
}

}  // namespace

TileManifest list_tile_sources(const MeshWorldConfig& config, Diagnostics& diagnostics) {
  if (config.cache_dir.empty()) throw InputError("--cache-dir", "", "the tiles' triangles are stored for the jobs in a cache folder: give one");
  const MeshSpec& m = config.mesh;
  const MeshImportConfig import = mesh_import_config(m.source, config.origin);
  const std::string key = voxel_cache_key(import, m.classes, m.resolution_m, m.fill_interior);
  const SceneTilesConfig tiles = scene_tiles_config(config, key, config.max_memory_bytes);
  const auto manifest_cache = tile_manifest_cache(config);
  if (manifest_cache)
    if (auto there = manifest_cache->load_manifest(); there && there->scene_key == key) return *there;
  try {
    TileGrid::check_tile_size(tiles.tile_m, tiles.resolution_m);
  } catch (const SettingError& e) {
    throw_input_error(config.file, e);
  }

  // What load_mesh_scene finds of the whole scene, gathered file by file: the solid's bounds are
  // those of its every vertex if every class is kept (select_classes keeps the mesh as it is), else
  // of the vertices its triangles use.
  TileParts parts(tiles);
  Box3 solid_whole, solid_used;
  bool whole = true;
  std::size_t solid_triangles = 0;
  std::vector<std::string> class_names;
  std::optional<std::vector<std::string>> unmatched;  // by every file
  ImportReport report;
  try {
    report = import_meshes_by_file(import, diagnostics, [&](TriangleMesh& mesh, const ImportedFile& file) {
      warn_unused_vertices(file, diagnostics);
      for (const std::string& name : mesh.class_names)
        if (std::find(class_names.begin(), class_names.end(), name) == class_names.end()) class_names.push_back(name);
      const SelectedMesh selected = select_classes(mesh, m.classes);
      if (!unmatched) unmatched = selected.unmatched;
      std::erase_if(*unmatched, [&](const std::string& u) {
        return std::find(selected.unmatched.begin(), selected.unmatched.end(), u) == selected.unmatched.end();
      });
      whole = whole && selected.whole;
      solid_whole.merge(selected.solid.bounds());
      solid_used.merge(used_bounds(selected.solid));
      solid_triangles += selected.solid.triangles.size();
      if (selected.solid.triangles.empty()) return;
      // A grid of this file alone: binned beyond its edges, the scene's tiles are known at the end.
      const TileGrid grid(selected.solid.bounds(), tiles.tile_m, tiles.resolution_m);
      for (const auto& [id, triangles] : grid.bin_beyond_scene(selected.solid)) parts.append(id, submesh(selected.solid, triangles));
    });
  } catch (const MeshImportError& e) {
    throw InputError(config.file, "world.sources", e.what());
  }
  check_scene_size(report.bounds, m.source, config.file, diagnostics);
  report_selection(solid_triangles, unmatched.value_or(std::vector<std::string>{}), class_names, config.file, diagnostics);

  TileManifest manifest{key, tiles.resolution_m, tiles.tile_m, whole ? solid_whole : solid_used, {}, {}};
  const TileGrid grid(manifest.scene_bounds, tiles.tile_m, tiles.resolution_m);
  std::vector<TileId> ids(parts.touched().begin(), parts.touched().end());
  std::sort(ids.begin(), ids.end(), row_by_row);
  for (TileId id : ids) {
    if (!grid.holds(id)) {
      parts.discard(id);
      continue;
    }
    manifest.tile_hashes.push_back(tile_cache(tiles, id).store_mesh({parts.take(id), {}}, diagnostics));
    manifest.tiles.push_back(id);
  }
  // Last: a manifest in the cache says its tiles' triangles are there.
  if (manifest_cache) manifest_cache->store_manifest(manifest, diagnostics);
  return manifest;
}

std::optional<TileManifest> load_tile_manifest(const MeshWorldConfig& config, Diagnostics& diagnostics) {
  const auto cache = tile_manifest_cache(config);
  if (!cache) return std::nullopt;
  auto manifest = cache->load_manifest();
  std::error_code ec;
  if (!manifest && std::filesystem::exists(cache->manifest_file(), ec))
    diagnostics.warning(cache->manifest_file() + ": the tile manifest is damaged or was edited (its form or its content hash is not what `tiles list` wrote): not used");
  const SceneTilesConfig c = scene_tiles_config(config, "", config.max_memory_bytes);
  if (!manifest || manifest->tile_m != c.tile_m || manifest->resolution_m != c.resolution_m) return std::nullopt;
  return manifest;
}

}  // namespace hp
