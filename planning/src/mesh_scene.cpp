#include "hangarplan/planning/mesh_scene.h"

#include <algorithm>
#include <cstdio>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/text_format.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/setting_keys.h"

namespace hp {

// A scene smaller than a house or wider than a region is a unit mistake (an error); one taller than
// its narrower side is wide is probably lying on its side (a warning: a lone tower is such a scene).
void check_scene_size(const Box3& b, const MeshSource& source, const std::string& file, Diagnostics& diagnostics) {
  const double dx = b.max.x - b.min.x, dy = b.max.y - b.min.y, tall = b.max.z - b.min.z;
  const std::string size = formatted("%.4g m x %.4g m x %.4g m", dx, dy, tall);
  const std::string scale = formatted("%g", source.scale);
  const std::string units = " (0.001 for millimetres, 0.3048 for feet, 1 for metres)";
  if (std::max({dx, dy, tall}) < 10.0)
    throw InputError(file, "world.scale", std::string("with scale ") + scale + " the scene is " + size + ", smaller than a house: check world.scale" + units);
  if (std::max(dx, dy) > 100000.0)
    throw InputError(file, "world.scale", std::string("with scale ") + scale + " the scene is " + size + ", wider than 100 km: check world.scale" + units);
  if (tall > 50.0 && tall > 1.5 * std::min(dx, dy))
    diagnostics.warning(file + ": world.up: the scene is " + size + " (x, y, z), taller than its narrower side is wide; if its buildings lie on their side, check world.up (\"" +
                        (source.up == UpAxis::z ? "z" : "y") + "\" now; city models in STL, OBJ and CityJSON are usually Z-up, glTF Y-up)");
}

void report_selection(std::size_t solid_triangles, const std::vector<std::string>& unmatched, const std::vector<std::string>& class_names,
                      const std::string& file, Diagnostics& diagnostics) {
  if (solid_triangles == 0) throw InputError(file, "world.obstacles", "no triangle is of a class selected as an obstacle or the ground");
  if (unmatched.empty()) return;
  std::string present;
  for (std::size_t k = 0; k < class_names.size() && k < 12; ++k) present += (k ? ", \"" : "\"") + class_names[k] + "\"";
  if (class_names.size() > 12) present += ", ... (" + std::to_string(class_names.size()) + " in all)";
  for (const std::string& u : unmatched)
    diagnostics.warning(file + ": " + u + " matches no class of the model; its classes are " + (present.empty() ? "none" : present));
}

void warn_unused_vertices(const ImportedFile& f, Diagnostics& diagnostics) {
  if (f.unused_vertices > 10 * f.triangles)
    diagnostics.warning(f.path + ": " + std::to_string(f.unused_vertices) +
                        " vertices are used by no triangle (meshes sharing one buffer?); they were skipped, but assimp read them "
                        "all: a welded copy loads far faster");
}

MeshImportConfig mesh_import_config(const MeshSource& s, const std::optional<GeoOrigin>& origin) {
  MeshImportConfig c{s.files, s.scale, s.up, s.offset_m};
  c.lod = s.lod;
  c.crs = s.crs;
  c.origin = origin;
  return c;
}

MeshScene load_mesh_scene(const MeshWorldConfig& config, Diagnostics& diagnostics) {
  const MeshSpec& m = config.mesh;
  MeshScene scene;
  const MeshImportConfig import = mesh_import_config(m.source, config.origin);
  scene.cache_key = config.cache_dir.empty() ? "" : voxel_cache_key(import, m.classes, m.resolution_m, m.fill_interior);
  const VoxelCache cache(config.cache_dir, scene.cache_key);
  if (auto cached = cache.load_mesh()) {
    scene.imported = std::move(*cached);
  } else {
    try {
      scene.imported = import_meshes(import, diagnostics);
    } catch (const MeshImportError& e) {
      throw InputError(config.file, "world.sources", e.what());
    }
    for (const ImportedFile& f : scene.imported.report.files) warn_unused_vertices(f, diagnostics);
    cache.store_mesh(scene.imported, diagnostics);
  }
  check_scene_size(scene.imported.report.bounds, m.source, config.file, diagnostics);
  scene.selected = select_classes(scene.imported.mesh, m.classes);
  report_selection(scene.selected.solid.triangles.size(), scene.selected.unmatched, scene.imported.mesh.class_names, config.file, diagnostics);
  return scene;
}

SceneTilesConfig scene_tiles_config(const MeshWorldConfig& config, const std::string& cache_key, std::uint64_t share_bytes) {
  const MeshSpec& m = config.mesh;
  SceneTilesConfig tiles;
  tiles.tile_m = m.tile_m > 0.0 ? m.tile_m : kDefaultTileVoxels * m.resolution_m;
  tiles.resolution_m = m.resolution_m;
  tiles.fill_interior = m.fill_interior;
  tiles.cache_dir = config.cache_dir;
  tiles.cache_key = cache_key;
  tiles.max_resident_bytes = config.tile_memory_bytes ? std::min(share_bytes, config.tile_memory_bytes) : share_bytes;
  tiles.workers = config.workers;
  return tiles;
}

std::unique_ptr<SceneTiles> make_scene_tiles(const MeshWorldConfig& config, const TriangleMesh& solid, const std::string& cache_key,
                                             std::uint64_t share_bytes) {
  try {
    return std::make_unique<SceneTiles>(solid, scene_tiles_config(config, cache_key, share_bytes));
  } catch (const SettingError& e) {
    throw_input_error(config.file, e);
  }
}

}  // namespace hp
