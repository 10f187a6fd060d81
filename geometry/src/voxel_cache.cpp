#include "hangarplan/geometry/voxel_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <octomap/OcTree.h>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/rng.h"
#include "byte_codec.h"

namespace hp {
namespace {

constexpr const char* kCacheVersion = "hangarplan-voxels/1";
constexpr const char* kBtHeader = "# Octomap OcTree binary file";
constexpr std::string_view kIndexMagic = "hangarplan-tile-index/1";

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

std::string default_voxel_cache_dir() {
  if (const char* d = std::getenv("HANGARPLAN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/hangarplan";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/hangarplan";
  return "";
}

std::string voxel_cache_key(const MeshImportConfig& m, const ClassSelection& classes, double resolution_m, bool fill_interior) {
  std::uint64_t h = hash_name(kCacheVersion);
  for (const std::string& path : m.sources) {
    std::string bytes;
    read_file(path, bytes);
    h = hash_name(bytes, hash_name(std::to_string(bytes.size()), h));
  }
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
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

VoxelCache::VoxelCache(std::string folder, std::string key) : folder_(std::move(folder)), key_(std::move(key)) {}

std::string VoxelCache::octree_file() const { return enabled() ? folder_ + "/" + key_ + ".bt" : ""; }
std::string VoxelCache::index_file() const { return enabled() ? folder_ + "/" + key_ + ".idx" : ""; }

std::optional<ImportedMesh> VoxelCache::load_mesh() const {
  std::string bytes;
  if (!enabled() || !read_file(folder_ + "/" + key_ + ".mesh", bytes)) return std::nullopt;
  return deserialize(bytes);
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

void VoxelCache::store_mesh(const ImportedMesh& mesh, Diagnostics& diagnostics) const {
  if (enabled()) store(folder_ + "/" + key_ + ".mesh", serialize(mesh), "mesh", diagnostics);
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
