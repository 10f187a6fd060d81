#include "hangarplan/geometry/scene_tiles.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <thread>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/indexed_capsule.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace hp {
namespace {

// CGAL's AABB tree over a tile's triangles, per triangle (primitive, node and the triangle's copy;
// measured on NYC Midtown East: about 170 bytes).
constexpr std::uint64_t kDistanceBytesPerTriangle = 200;
// What an octree takes of the heap for each byte OctoMap's memoryUsage() counts: every node is
// allocated on its own, and the allocator's headers and rounding are not in that count (measured on
// the NYC mosaic: the process grew by about 1.5 bytes per byte counted).
constexpr double kOctreeHeapFactor = 1.5;

// Warnings from the workers, one at a time, to the caller's sink.
class SerialDiagnostics final : public Diagnostics {
 public:
  SerialDiagnostics(Diagnostics& out, std::mutex& m) : out_(out), mutex_(m) {}
  void warning(std::string_view message) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    out_.warning(message);
  }

 private:
  Diagnostics& out_;
  std::mutex& mutex_;
};

}  // namespace

struct SceneTiles::Tile {
  std::shared_ptr<octomap::OcTree> tree;
  std::unique_ptr<OctreeCollision> collision;  // FCL's object (the index is kept apart, in indexes_)
  std::unique_ptr<MeshDistance> distance;      // once a CGAL query asks
  std::uint64_t bytes = 0;
  std::uint64_t last_use = 0;
};

SceneTiles::SceneTiles(const TriangleMesh& solid, const SceneTilesConfig& config)
    : solid_(solid), config_(config), grid_(solid.bounds(), config.tile_m, config.resolution_m), ray_z_(MeshDistance::vertical_extent(solid)) {
  for (auto& [id, triangles] : grid_.bin(solid)) bins_.emplace(id, std::move(triangles));
  stats_.tiles = bins_.size();
}

SceneTiles::~SceneTiles() = default;

std::vector<TileId> SceneTiles::tiles() const {
  std::vector<TileId> out;
  for (const auto& [id, triangles] : bins_) out.push_back(id);
  std::sort(out.begin(), out.end(), [](TileId a, TileId b) { return a.j != b.j ? a.j < b.j : a.i < b.i; });
  return out;
}

VoxelCache SceneTiles::tile_cache(TileId id) const {
  char size[32];
  std::snprintf(size, sizeof size, "%g", config_.tile_m);
  return VoxelCache(config_.cache_dir, config_.cache_key + ".t" + size + "." + tile_name(id));
}

std::string SceneTiles::tile_file(TileId id) const { return tile_cache(id).octree_file(); }

Vec3 SceneTiles::tree_offset(TileId id) const {
  const Rect f = grid_.footprint(id);
  return {f.min.x, f.min.y, 0.0};
}

std::unique_ptr<SceneTiles::Tile> SceneTiles::make_tile(TileId id, bool* from_cache, Diagnostics& diagnostics) const {
  const VoxelCache cache = tile_cache(id);
  auto tile = std::make_unique<Tile>();
  tile->tree = cache.load_octree(config_.resolution_m);
  *from_cache = tile->tree != nullptr;
  const Vec3 offset = tree_offset(id);
  if (!tile->tree) {
    VoxelizeConfig voxels;
    voxels.resolution_m = config_.resolution_m;
    voxels.fill_interior = config_.fill_interior;
    VoxelGrid grid = voxelize(submesh(solid_, bins_.at(id)), grid_.window(id), voxels);
    grid.origin = grid.origin - offset;
    tile->tree = build_octree(grid);
    // The tree as the cache holds it, so that nothing depends on whether it came from there.
    tile->tree->toMaxLikelihood();
    tile->tree->prune();
    cache.store_octree(*tile->tree, diagnostics);
  }
  tile->collision = std::make_unique<OctreeCollision>(tile->tree, offset, false);
  tile->bytes = static_cast<std::uint64_t>(kOctreeHeapFactor * static_cast<double>(tile->tree->memoryUsage()));
  return tile;
}

void SceneTiles::evict_beyond(std::uint64_t budget, TileId keep) const {
  while (resident_bytes_ > budget && resident_.size() > 1) {
    auto oldest = resident_.end();
    for (auto it = resident_.begin(); it != resident_.end(); ++it)
      if (!(it->first == keep) && (oldest == resident_.end() || it->second->last_use < oldest->second->last_use)) oldest = it;
    if (oldest == resident_.end()) return;
    resident_bytes_ -= oldest->second->bytes;
    fcl_queries_of_evicted_ += oldest->second->collision->fcl_queries();
    resident_.erase(oldest);
    ++stats_.evicted;
  }
}

void SceneTiles::admit(TileId id, std::unique_ptr<Tile> tile) const {
  tile->last_use = ++clock_;
  resident_bytes_ += tile->bytes;
  resident_[id] = std::move(tile);
  evict_beyond(config_.max_resident_bytes, id);
  stats_.peak_resident_bytes = std::max(stats_.peak_resident_bytes, resident_bytes_);
}

SceneTiles::Tile& SceneTiles::resident(TileId id) const {
  if (auto it = resident_.find(id); it != resident_.end()) {
    it->second->last_use = ++clock_;
    return *it->second;
  }
  bool from_cache = false;
  // Written to the cache already, unless that failed when prepare() said so.
  auto tile = make_tile(id, &from_cache, silent_diagnostics());
  ++(from_cache ? stats_.loaded : stats_.built);
  admit(id, std::move(tile));
  return *resident_.at(id);
}

void SceneTiles::prepare(const TileVisitor& visit, Diagnostics& diagnostics) {
  const std::vector<TileId> ids = tiles();
  const unsigned workers = std::max(1u, std::min<unsigned>(config_.workers ? config_.workers : std::thread::hardware_concurrency(),
                                                           static_cast<unsigned>(ids.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  SerialDiagnostics warnings(diagnostics, mutex_);
  std::size_t done = 0;
  auto work = [&] {
    for (std::size_t k; (k = next++) < ids.size();) {
      try {
        bool from_cache = false;
        auto tile = make_tile(ids[k], &from_cache, warnings);
        VoxelColumns index(*tile->tree);
        const std::lock_guard<std::mutex> lock(mutex_);
        if (error) return;
        visit(ids[k], index, tree_offset(ids[k]));
        index_bytes_ += index.bytes();
        indexes_[ids[k]] = std::make_unique<VoxelColumns>(std::move(index));
        ++(from_cache ? stats_.loaded : stats_.built);
        stats_.octree_nodes += tile->tree->size();
        admit(ids[k], std::move(tile));
        diagnostics.progress("tiles", static_cast<double>(++done) / ids.size());
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

bool SceneTiles::build_into_cache(TileId id, Diagnostics& diagnostics) {
  if (!bins_.count(id)) throw std::invalid_argument("the scene has no tile " + tile_name(id));
  bool from_cache = false;
  make_tile(id, &from_cache, diagnostics);
  // A job whose tile did not reach the cache has done nothing: an error, not the plan's warning.
  if (!std::filesystem::exists(tile_file(id))) throw OutputError(tile_file(id), "the tile could not be written into the cache");
  return !from_cache;
}

template <class F>
bool SceneTiles::any_tile_meeting(Vec3 a, Vec3 b, double grow, F&& f) const {
  // The tiles whose closed footprint meets the closed box.
  const double t = grid_.tile_m();
  const int i0 = static_cast<int>(std::ceil((std::min(a.x, b.x) - grow) / t)) - 1, i1 = static_cast<int>(std::floor((std::max(a.x, b.x) + grow) / t));
  const int j0 = static_cast<int>(std::ceil((std::min(a.y, b.y) - grow) / t)) - 1, j1 = static_cast<int>(std::floor((std::max(a.y, b.y) + grow) / t));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (const TileId id{i, j}; bins_.count(id) && f(id)) return true;
  return false;
}

const VoxelColumns& SceneTiles::index(TileId id) const {
  auto& slot = indexes_[id];
  if (!slot) {
    slot = std::make_unique<VoxelColumns>(*resident(id).tree);
    index_bytes_ += slot->bytes();
  }
  return *slot;
}

const MeshDistance& SceneTiles::distance(TileId id, Tile& tile) const {
  if (!tile.distance) {
    tile.distance = std::make_unique<MeshDistance>(submesh(solid_, bins_.at(id)), ray_z_);
    const std::uint64_t more = bins_.at(id).size() * kDistanceBytesPerTriangle;
    tile.bytes += more;
    resident_bytes_ += more;
    evict_beyond(config_.max_resident_bytes, id);
    stats_.peak_resident_bytes = std::max(stats_.peak_resident_bytes, resident_bytes_);
  }
  return *tile.distance;
}

// The index of every tile stays in memory; a tile's octree is loaded only when FCL must decide.
bool SceneTiles::capsule_hits(Vec3 a, Vec3 b, double radius) const {
  return any_tile_meeting(a, b, radius + config_.resolution_m, [&](TileId id) {
    const Vec3 offset = tree_offset(id);
    return indexed_capsule_hits(index(id), config_.resolution_m, a - offset, b - offset, radius,
                                [&](Vec3 p, Vec3 q) { return resident(id).collision->fcl_capsule_hits(p + offset, q + offset, radius); },
                                undecided_);
  });
}

bool SceneTiles::fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const {
  return any_tile_meeting(a, b, radius + config_.resolution_m, [&](TileId id) { return resident(id).collision->fcl_capsule_hits(a, b, radius); });
}

double SceneTiles::segment_distance(Vec3 a, Vec3 b, double cutoff) const {
  double nearest = cutoff;
  any_tile_meeting(a, b, cutoff, [&](TileId id) {
    nearest = std::min(nearest, distance(id, resident(id)).segment_distance(a, b, cutoff));
    return false;
  });
  return nearest;
}

std::optional<double> SceneTiles::top_at(Vec2 xy) const {
  const TileId id = grid_.tile_of_voxel(static_cast<long long>(std::floor(xy.x / config_.resolution_m)),
                                        static_cast<long long>(std::floor(xy.y / config_.resolution_m)));
  if (!bins_.count(id)) return std::nullopt;
  return distance(id, resident(id)).top_at(xy.x, xy.y);
}

void SceneTiles::for_each_octree(const std::function<void(const octomap::OcTree&, Vec3)>& f) const {
  for (TileId id : tiles()) f(*resident(id).tree, tree_offset(id));
}

std::uint64_t SceneTiles::fcl_queries() const {
  std::uint64_t n = fcl_queries_of_evicted_;
  for (const auto& [id, tile] : resident_) n += tile->collision->fcl_queries();
  return n;
}

}  // namespace hp
