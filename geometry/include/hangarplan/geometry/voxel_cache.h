#pragma once
// The voxel cache: a city is imported and voxelized once, then loaded from a folder of entries keyed
// by a hash of the mesh files' bytes and every parameter that changes the result. An entry is the
// octree as an OctoMap .bt file (readable by OctoMap's own tools), its voxel index beside it
// (".idx", so that a warm plan reads the small indexes and loads an octree only when FCL must
// decide) and the imported triangles (".mesh"), so a cached scene is not parsed again. For jobs
// that build one tile each (`hangarplan tiles`), a tile's own triangles (a ".mesh" per tile) and a
// manifest of the tiles (".tiles"), found by the sources' stamp so that a job reads neither the
// sources nor the whole scene. Files are
// written atomically; an entry that cannot be read is treated as absent (and rebuilt), one that
// cannot be written is a warning.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/mesh_classes.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace octomap {
class OcTree;
}

namespace hp {

// An octree's voxel index with the octree's size, as the ".idx" entry holds them.
struct VoxelIndexEntry {
  VoxelColumns columns;
  std::uint64_t octree_nodes = 0;
  std::uint64_t octree_bytes = 0;  // what the octree takes of the heap once loaded
};
std::string serialize(const VoxelIndexEntry& entry);
std::optional<VoxelIndexEntry> deserialize_index(std::string_view bytes);  // none unless whole and consistent

// What a tile job needs of the whole scene, written by `hangarplan tiles list`: the scene's key, the
// bounds its tile grid is cut by (TileGrid) and its tiles.
// Each tile with the hash of its stored triangles' bytes, and the text's own hash on its last line
// (FNV-1a: against a hand edit or damage, not an attacker), so that an edited manifest or a tile's
// triangles changed behind it are never read as another scene's.
struct TileManifest {
  std::string scene_key;
  double resolution_m = 1.0;
  double tile_m = 256.0;
  Box3 scene_bounds;
  std::vector<TileId> tiles;
  std::vector<std::uint64_t> tile_hashes;  // per tile: mesh_bytes_hash of its stored triangles
  bool has(TileId id) const;
  std::optional<std::uint64_t> hash_of(TileId id) const;
};
std::string serialize(const TileManifest& manifest);  // text, one tile name and its hash per line, then the text's hash
std::optional<TileManifest> deserialize_manifest(std::string_view text);  // none unless whole, its hash right, and as serialize writes it
// The hash a manifest keeps of a stored .mesh entry: of its bytes.
std::uint64_t mesh_bytes_hash(std::string_view bytes);

// $HANGARPLAN_CACHE_DIR, else $XDG_CACHE_HOME/hangarplan, else ~/.cache/hangarplan (empty: none).
std::string default_voxel_cache_dir();

// The key of an entry: the mesh files' contents, the import transform, the voxel size and the fill.
std::string voxel_cache_key(const MeshImportConfig& import, const ClassSelection& classes, double resolution_m, bool fill_interior);
// The same parameters with each file's path, size and modification time instead of its bytes (as
// make and rsync tell a changed file): found without reading the sources, it names the tile
// manifest. None if a source cannot be looked at.
std::optional<std::string> voxel_source_stamp(const MeshImportConfig& import, const ClassSelection& classes, double resolution_m, bool fill_interior);

class VoxelCache {
 public:
  // folder empty: a cache that holds nothing and stores nothing.
  VoxelCache(std::string folder, std::string key);

  bool enabled() const { return !folder_.empty(); }
  std::string octree_file() const;  // empty when disabled
  std::string index_file() const;   // empty when disabled
  std::string mesh_file() const;    // empty when disabled
  std::string manifest_file() const;  // empty when disabled

  std::optional<ImportedMesh> load_mesh() const;
  // None also if its bytes' hash is not this one (a manifest's record of them).
  std::optional<ImportedMesh> load_mesh(std::uint64_t bytes_hash) const;
  std::shared_ptr<octomap::OcTree> load_octree(double resolution_m) const;  // null: absent or unreadable
  std::optional<VoxelIndexEntry> load_index(double resolution_m) const;       // none: absent or unreadable
  std::optional<TileManifest> load_manifest() const;                          // none: absent or unreadable
  // The hash of the bytes stored (mesh_bytes_hash), for a manifest.
  std::uint64_t store_mesh(const ImportedMesh& mesh, Diagnostics& diagnostics) const;
  void store_octree(const octomap::OcTree& tree, Diagnostics& diagnostics) const;
  void store_index(const VoxelIndexEntry& index, Diagnostics& diagnostics) const;
  void store_manifest(const TileManifest& manifest, Diagnostics& diagnostics) const;

 private:
  void store(const std::string& file, const std::string& bytes, const char* what, Diagnostics& diagnostics) const;
  std::string folder_;
  std::string key_;
};

// OctoMap's .bt format, written and read without OctoMap's console output (its own writeBinary and
// readBinary print progress on the terminal). The tree must be in its maximum-likelihood state.
void write_octree_bt(const octomap::OcTree& tree, std::ostream& out);
std::shared_ptr<octomap::OcTree> read_octree_bt(std::istream& in);  // null if it is not a .bt OcTree

}  // namespace hp
