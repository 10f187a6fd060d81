#include "hangarplan/geometry/voxel_cache.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <octomap/OcTree.h>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/byte_codec.h"

namespace hp {
namespace {

constexpr const char* kCacheVersion = "hangarplan-voxels/1";
constexpr const char* kStampVersion = "hangarplan-sources/1";
constexpr const char* kBtHeader = "# Octomap OcTree binary file";
// /2: the heap bytes at 1.75 times OctoMap's count (/1 had 1.5, too few: a /1 entry is rebuilt).
constexpr std::string_view kIndexMagic = "hangarplan-tile-index/2";
constexpr const char* kManifestMagic = "hangarplan-tile-manifest/2";

std::string hex16(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace

std::string serialize(const VoxelIndexEntry& entry) {
  std::string out(kIndexMagic);
  bytes::put(out, entry.octree_nodes);
  bytes::put(out, entry.octree_bytes);
  return out + entry.columns.serialize();
}

std::optional<VoxelIndexEntry> deserialize_index(std::string_view in) {
  if (in.substr(0, kIndexMagic.size()) != kIndexMagic) return std::nullopt;
  std::size_t at = kIndexMagic.size();
  VoxelIndexEntry entry;
  if (!bytes::get(in, at, entry.octree_nodes) || !bytes::get(in, at, entry.octree_bytes)) return std::nullopt;
  auto columns = VoxelColumns::deserialize(in.substr(at));
  if (!columns) return std::nullopt;
  entry.columns = std::move(*columns);
  return entry;
}

bool TileManifest::has(TileId id) const { return std::find(tiles.begin(), tiles.end(), id) != tiles.end(); }

std::optional<std::uint64_t> TileManifest::hash_of(TileId id) const {
  const auto at = std::find(tiles.begin(), tiles.end(), id);
  if (at == tiles.end() || tile_hashes.size() != tiles.size()) return std::nullopt;
  return tile_hashes[static_cast<std::size_t>(at - tiles.begin())];
}

std::uint64_t mesh_bytes_hash(std::string_view bytes) { return hash_name(bytes); }

std::string serialize(const TileManifest& m) {
  char head[512];
  const Box3& b = m.scene_bounds;
  std::snprintf(head, sizeof head, "%s\nscene_key %s\nresolution_m %.17g\ntile_m %.17g\nbounds %.17g %.17g %.17g %.17g %.17g %.17g\ntiles %zu\n",
                kManifestMagic, m.scene_key.substr(0, 64).c_str(), m.resolution_m, m.tile_m, b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z,
                m.tiles.size());
  std::string out = head;
  for (std::size_t k = 0; k < m.tiles.size(); ++k) out += tile_name(m.tiles[k]) + " " + hex16(k < m.tile_hashes.size() ? m.tile_hashes[k] : 0) + "\n";
  return out + "content " + hex16(hash_name(out)) + "\n";
}

std::optional<TileManifest> deserialize_manifest(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string line, word;
  if (!std::getline(in, line) || line != kManifestMagic) return std::nullopt;
  TileManifest m;
  std::size_t tiles = 0;
  Box3 b;
  if (!(in >> word >> m.scene_key) || word != "scene_key" || !(in >> word >> m.resolution_m) || word != "resolution_m" ||
      !(in >> word >> m.tile_m) || word != "tile_m" || !(in >> word >> b.min.x >> b.min.y >> b.min.z >> b.max.x >> b.max.y >> b.max.z) ||
      word != "bounds" || !(in >> word >> tiles) || word != "tiles" || tiles > text.size())
    return std::nullopt;
  if (!(m.resolution_m > 0.0) || !(m.tile_m > 0.0) || !std::isfinite(m.resolution_m + m.tile_m) ||
      !std::isfinite(b.min.x + b.min.y + b.min.z + b.max.x + b.max.y + b.max.z) || !(b.min.x <= b.max.x && b.min.y <= b.max.y && b.min.z <= b.max.z))
    return std::nullopt;
  m.scene_bounds = b;
  for (std::size_t k = 0; k < tiles; ++k) {
    std::string hash;
    if (!(in >> word >> hash) || hash.size() != 16) return std::nullopt;
    const auto id = parse_tile_name(word);
    if (!id) return std::nullopt;
    m.tiles.push_back(*id);
    char* end = nullptr;
    m.tile_hashes.push_back(std::strtoull(hash.c_str(), &end, 16));
    if (end != hash.c_str() + 16) return std::nullopt;
  }
  // Only the form serialize writes (no other spacing, nothing after): what is accepted reads back to itself.
  if (serialize(m) != text) return std::nullopt;
  return m;
}

std::string default_voxel_cache_dir() {
  if (const char* d = std::getenv("HANGARPLAN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/hangarplan";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/hangarplan";
  return "";
}

namespace {

// Every parameter of the key but the files: the import transform, the voxels and the classes.
std::uint64_t hash_parameters(const MeshImportConfig& m, const ClassSelection& classes, double resolution_m, bool fill_interior, std::uint64_t h) {
  char params[512];
  std::snprintf(params, sizeof params, "%.17g|%s|%.17g|%.17g|%.17g|%.17g|%d", m.scale, m.up == UpAxis::y ? "y" : "z", m.offset_m.x,
                m.offset_m.y, m.offset_m.z, resolution_m, fill_interior ? 1 : 0);
  if (m.lod) std::snprintf(params + std::strlen(params), sizeof params - std::strlen(params), "|lod %s", m.lod->substr(0, 16).c_str());
  if (m.crs) std::snprintf(params + std::strlen(params), sizeof params - std::strlen(params), "|crs %s", m.crs->substr(0, 64).c_str());
  if (m.origin)
    std::snprintf(params + std::strlen(params), sizeof params - std::strlen(params), "|origin %.12g %.12g %.6g", m.origin->lat, m.origin->lon,
                  m.origin->alt_m);
  h = hash_name(params, h);
  // The octree holds the selected classes only.
  const std::vector<std::string> none;
  for (const auto* list : {&classes.obstacles, classes.ground ? &*classes.ground : &none}) {
    h = hash_name(list == &none && !classes.ground ? "|default classes" : "|classes", h);
    for (const std::string& name : *list) h = hash_name(name, hash_name(std::to_string(name.size()), h));
  }
  return h;
}

std::string hex_key(std::uint64_t h) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

std::string voxel_cache_key(const MeshImportConfig& m, const ClassSelection& classes, double resolution_m, bool fill_interior) {
  std::uint64_t h = hash_name(kCacheVersion);
  for (const std::string& path : m.sources) {
    std::string bytes;
    read_file(path, bytes);
    h = hash_name(bytes, hash_name(std::to_string(bytes.size()), h));
  }
  return hex_key(hash_parameters(m, classes, resolution_m, fill_interior, h));
}

std::optional<std::string> voxel_source_stamp(const MeshImportConfig& m, const ClassSelection& classes, double resolution_m, bool fill_interior) {
  std::uint64_t h = hash_name(kStampVersion);
  for (const std::string& path : m.sources) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return std::nullopt;
    const auto mtime = std::filesystem::last_write_time(path, ec);
    if (ec) return std::nullopt;
    h = hash_name(path + "|" + std::to_string(size) + "|" + std::to_string(mtime.time_since_epoch().count()), h);
  }
  return hex_key(hash_parameters(m, classes, resolution_m, fill_interior, h));
}

VoxelCache::VoxelCache(std::string folder, std::string key) : folder_(std::move(folder)), key_(std::move(key)) {}

std::string VoxelCache::octree_file() const { return enabled() ? folder_ + "/" + key_ + ".bt" : ""; }
std::string VoxelCache::index_file() const { return enabled() ? folder_ + "/" + key_ + ".idx" : ""; }
std::string VoxelCache::mesh_file() const { return enabled() ? folder_ + "/" + key_ + ".mesh" : ""; }
std::string VoxelCache::manifest_file() const { return enabled() ? folder_ + "/" + key_ + ".tiles" : ""; }

std::optional<ImportedMesh> VoxelCache::load_mesh() const {
  std::string bytes;
  if (!enabled() || !read_file(mesh_file(), bytes)) return std::nullopt;
  return deserialize(bytes);
}

std::optional<ImportedMesh> VoxelCache::load_mesh(std::uint64_t bytes_hash) const {
  std::string bytes;
  if (!enabled() || !read_file(mesh_file(), bytes) || mesh_bytes_hash(bytes) != bytes_hash) return std::nullopt;
  return deserialize(bytes);
}

std::optional<TileManifest> VoxelCache::load_manifest() const {
  std::string bytes;
  if (!enabled() || !read_file(manifest_file(), bytes)) return std::nullopt;
  return deserialize_manifest(bytes);
}

std::shared_ptr<octomap::OcTree> VoxelCache::load_octree(double resolution_m) const {
  std::string bytes;
  if (!enabled() || !read_file(octree_file(), bytes)) return nullptr;
  std::istringstream in(bytes);
  auto tree = read_octree_bt(in);
  return tree && tree->getResolution() == resolution_m ? tree : nullptr;
}

std::optional<VoxelIndexEntry> VoxelCache::load_index(double resolution_m) const {
  std::string bytes;
  if (!enabled() || !read_file(index_file(), bytes)) return std::nullopt;
  auto entry = deserialize_index(bytes);
  if (!entry || entry->columns.resolution_m() != resolution_m) return std::nullopt;
  return entry;
}

void VoxelCache::store(const std::string& file, const std::string& bytes, const char* what, Diagnostics& diagnostics) const {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  try {
    write_file_atomically(file, bytes);
  } catch (const OutputError& e) {
    diagnostics.warning(std::string(what) + " cache not written: " + e.what());
  }
}

std::uint64_t VoxelCache::store_mesh(const ImportedMesh& mesh, Diagnostics& diagnostics) const {
  const std::string bytes = serialize(mesh);
  if (enabled()) store(mesh_file(), bytes, "mesh", diagnostics);
  return mesh_bytes_hash(bytes);
}

void VoxelCache::store_manifest(const TileManifest& manifest, Diagnostics& diagnostics) const {
  if (enabled()) store(manifest_file(), serialize(manifest), "tile manifest", diagnostics);
}

void VoxelCache::store_octree(const octomap::OcTree& tree, Diagnostics& diagnostics) const {
  if (!enabled()) return;
  std::ostringstream bytes;
  write_octree_bt(tree, bytes);
  store(octree_file(), bytes.str(), "voxel", diagnostics);
}

void VoxelCache::store_index(const VoxelIndexEntry& index, Diagnostics& diagnostics) const {
  if (enabled()) store(index_file(), serialize(index), "voxel index", diagnostics);
}

void write_octree_bt(const octomap::OcTree& tree, std::ostream& out) {
  out << kBtHeader << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution() << "\ndata\n";
  if (tree.getRoot()) tree.writeBinaryNode(out, tree.getRoot());
}

std::shared_ptr<octomap::OcTree> read_octree_bt(std::istream& in) {
  std::string line;
  if (!std::getline(in, line) || line.rfind(kBtHeader, 0) != 0) return nullptr;
  std::string id;
  std::size_t size = 0;
  double resolution = 0.0;
  while (std::getline(in, line) && line != "data") {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string token;
    fields >> token;
    if (token == "id") fields >> id;
    else if (token == "size") fields >> size;
    else if (token == "res") fields >> resolution;
    else return nullptr;
  }
  if (line != "data" || id != "OcTree" || !(resolution > 0.0)) return nullptr;
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  if (size > 0 && (!tree->readBinaryData(in) || tree->size() != size)) return nullptr;
  return tree;
}

}  // namespace hp
