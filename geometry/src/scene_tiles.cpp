#include "hangarplan/geometry/scene_tiles.h"

#include <malloc.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/indexed_capsule.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/parallel.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/geometry/voxel_columns.h"

namespace hp {
namespace {

// CGAL's AABB tree over a tile's triangles, per triangle (primitive, node and the triangle's copy;
// measured on NYC Midtown East: about 170 bytes).
constexpr std::uint64_t kDistanceBytesPerTriangle = 200;
// What an octree takes of the heap for each byte OctoMap's memoryUsage() counts: every node is
// allocated on its own, and the allocator's headers and rounding are not in that count (measured on
// 100 tiles of the NYC mosaic read from the cache: 1.64 bytes per byte counted, 1.71 with the heap
// in huge pages).
constexpr double kOctreeHeapFactor = 1.75;

// The rectangle grown by d on every side, and a micrometre more against rounding: it holds every
// point within d of the rectangle.
Rect grown(const Rect& r, double d) {
  const double e = d + 1e-6;
  return {{r.min.x - e, r.min.y - e}, {r.max.x + e, r.max.y + e}};
}

// Does segment a-b meet the closed rectangle? (Clipped to it slab by slab, as Liang and Barsky.) A
// long diagonal leg's bounding box holds many tiles it never comes near; this leaves them unloaded.
bool segment_meets(Vec2 a, Vec2 b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  for (const auto [p, d, lo, hi] : {std::array<double, 4>{a.x, b.x - a.x, r.min.x, r.max.x}, std::array<double, 4>{a.y, b.y - a.y, r.min.y, r.max.y}}) {
    if (d == 0.0) {
      if (p < lo || p > hi) return false;
      continue;
    }
    double enter = (lo - p) / d, leave = (hi - p) / d;
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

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

struct SceneTiles::TileOctree {
  TileOctree(std::shared_ptr<octomap::OcTree> t, Vec3 offset, std::uint64_t b) : tree(std::move(t)), collision(tree, offset, false), bytes(b) {}
  std::shared_ptr<octomap::OcTree> tree;
  OctreeCollision collision;  // FCL's object (the index is kept apart, in indexes_)
  std::uint64_t bytes = 0;    // of the heap
};

SceneTiles::SceneTiles(const TriangleMesh& solid, const SceneTilesConfig& config)
    : solid_(solid), config_(config), grid_(solid.bounds(), config.tile_m, config.resolution_m), ray_z_(MeshDistance::vertical_extent(solid)) {
  for (auto& [id, triangles] : grid_.bin(solid)) {
    bin_bytes_ += triangles.capacity() * sizeof(std::uint32_t);
    bins_.emplace(id, std::move(triangles));
  }
  stats_.tiles = bins_.size();
}

SceneTiles::~SceneTiles() = default;

std::vector<TileId> SceneTiles::tiles() const {
  std::vector<TileId> out;
  for (const auto& [id, triangles] : bins_) out.push_back(id);
  std::sort(out.begin(), out.end(), row_by_row);
  return out;
}

std::string SceneTiles::tile_file(TileId id) const { return tile_cache(config_, id).octree_file(); }

Vec3 SceneTiles::tree_offset(TileId id) const {
  const Rect f = grid_.footprint(id);
  return {f.min.x, f.min.y, 0.0};
}

std::shared_ptr<const SceneTiles::TileOctree> SceneTiles::make_octree(TileId id, bool* from_cache, std::uint64_t known_bytes,
                                                                       Diagnostics& diagnostics) const {
  const VoxelCache cache = tile_cache(config_, id);
  std::shared_ptr<octomap::OcTree> tree = cache.load_octree(config_.resolution_m);
  *from_cache = tree != nullptr;
  if (!tree) {
    tree = voxelize_tile(triangles(id), grid_, id, config_.fill_interior);
    cache.store_octree(*tree, diagnostics);
  }
  // OctoMap counts its memory by walking the whole tree; the index entry has the count already.
  const std::uint64_t bytes = known_bytes ? known_bytes : octree_heap_bytes(*tree);
  return std::make_shared<const TileOctree>(std::move(tree), tree_offset(id), bytes);
}

VoxelIndexEntry SceneTiles::index_of(const TileOctree& octree) { return {VoxelColumns(*octree.tree), octree.tree->size(), octree.bytes}; }

VoxelCache tile_cache(const SceneTilesConfig& config, TileId id) {
  return VoxelCache(config.cache_dir, config.cache_key + tile_size_name(config.tile_m) + "." + tile_name(id));
}

std::shared_ptr<octomap::OcTree> voxelize_tile(const TriangleMesh& triangles, const TileGrid& grid, TileId id, bool fill_interior) {
  VoxelizeConfig voxels;
  voxels.resolution_m = grid.resolution_m();
  voxels.fill_interior = fill_interior;
  VoxelGrid cells = voxelize(triangles, grid.window(id), voxels);
  const Rect f = grid.footprint(id);
  cells.origin = cells.origin - Vec3{f.min.x, f.min.y, 0.0};
  auto tree = build_octree(cells);
  // The tree as the cache holds it, so that nothing depends on whether it came from there.
  tree->toMaxLikelihood();
  tree->prune();
  return tree;
}

std::uint64_t octree_heap_bytes(const octomap::OcTree& tree) {
  return static_cast<std::uint64_t>(kOctreeHeapFactor * static_cast<double>(tree.memoryUsage()));
}

bool build_tile_into_cache(const TriangleMesh& triangles, const TileGrid& grid, TileId id, const SceneTilesConfig& config, Diagnostics& diagnostics) {
  const VoxelCache cache = tile_cache(config, id);
  auto tree = cache.load_octree(config.resolution_m);
  const bool from_cache = tree != nullptr;
  if (!tree) {
    tree = voxelize_tile(triangles, grid, id, config.fill_interior);
    cache.store_octree(*tree, diagnostics);
  }
  const bool indexed = cache.load_index(config.resolution_m).has_value();
  if (!indexed) cache.store_index({VoxelColumns(*tree), tree->size(), octree_heap_bytes(*tree)}, diagnostics);
  // A job whose tile did not reach the cache has done nothing: an error, not the plan's warning.
  for (const std::string& file : {cache.octree_file(), cache.index_file()})
    if (!std::filesystem::exists(file)) throw OutputError(file, "the tile could not be written into the cache");
  return !(from_cache && indexed);
}

void SceneTiles::evict_beyond_budget(TileId keep) const {
  // The indexes as they will be once all are in, from the start: resident trees that the indexes
  // later need the room of would be freed, but a freed heap is not given back to the system.
  const std::uint64_t kept = bin_bytes_ + std::max(index_bytes_, index_room_.value_or(0)) + loads_ * largest_tile_bytes_;
  const std::uint64_t budget = config_.max_resident_bytes > kept ? config_.max_resident_bytes - kept : 0;
  while (resident_bytes_ > budget && resident_.size() > 1) {
    auto oldest = resident_.end();
    for (auto it = resident_.begin(); it != resident_.end(); ++it)
      if (!(it->first == keep) && (oldest == resident_.end() || it->second.last_use < oldest->second.last_use)) oldest = it;
    if (oldest == resident_.end()) return;
    resident_bytes_ -= oldest->second.bytes;
    evicted_since_trim_ += oldest->second.bytes;
    resident_.erase(oldest);
    ++stats_.evicted;
  }
  // A tile's heap, freed, stays with the process (and with the arena of the thread that loaded it,
  // where the next tile, loaded by another thread, cannot use it): given back to the system each
  // time a sixteenth of the tiles' share has been evicted.
  if (evicted_since_trim_ > config_.max_resident_bytes / 16) {
    evicted_since_trim_ = 0;
    ::malloc_trim(0);
  }
}

void SceneTiles::count_load(int change, TileId id) const {
  loads_ += change;
  // Room for the load before it grows the heap: others are evicted now, not after.
  if (change > 0) evict_beyond_budget(id);
}

template <class T>
void SceneTiles::install(TileId id, std::shared_ptr<const T> Tile::*part, std::shared_ptr<const T> made, std::uint64_t bytes) const {
  Tile& tile = resident_[id];
  tile.*part = std::move(made);
  tile.last_use = ++clock_;
  tile.bytes += bytes;
  resident_bytes_ += bytes;
  largest_tile_bytes_ = std::max(largest_tile_bytes_, tile.bytes);
  evict_beyond_budget(id);
  stats_.peak_resident_bytes = std::max(stats_.peak_resident_bytes, resident_bytes_);
  stats_.peak_held_bytes = std::max(stats_.peak_held_bytes, resident_bytes_ + index_bytes_ + bin_bytes_);
}

template <class T, class Make>
std::shared_ptr<const T> SceneTiles::resident(TileId id, std::shared_ptr<const T> Tile::*part, Part kind, Make&& make) const {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (const auto it = resident_.find(id); it != resident_.end() && it->second.*part) {
      it->second.last_use = ++clock_;
      return it->second.*part;
    }
    if (!loading_.count({id, kind})) break;
    loaded_.wait(lock);
  }
  // Loaded outside the lock (a read or a voxelization takes long); the others that need it wait.
  loading_.insert({id, kind});
  count_load(1, id);
  lock.unlock();
  std::shared_ptr<const T> made;
  std::uint64_t bytes = 0;
  try {
    std::tie(made, bytes) = make();
  } catch (...) {
    lock.lock();
    loading_.erase({id, kind});
    count_load(-1, id);
    loaded_.notify_all();
    throw;
  }
  lock.lock();
  loading_.erase({id, kind});
  count_load(-1, id);
  install(id, part, made, bytes);
  loaded_.notify_all();
  return made;
}

std::shared_ptr<const SceneTiles::TileOctree> SceneTiles::octree(TileId id) const {
  return resident(id, &Tile::octree, Part::octree, [&] {
    bool from_cache = false;
    std::uint64_t known_bytes = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto indexed = indexes_.find(id); indexed != indexes_.end()) known_bytes = indexed->second->octree_bytes;
    }
    // Written to the cache already, unless that failed when prepare() said so.
    auto made = make_octree(id, &from_cache, known_bytes, silent_diagnostics());
    const std::lock_guard<std::mutex> lock(mutex_);
    ++(from_cache ? stats_.loaded : stats_.built);
    return std::pair{made, made->bytes};
  });
}

std::shared_ptr<const MeshDistance> SceneTiles::distance(TileId id) const {
  return resident(id, &Tile::distance, Part::distance, [&] {
    auto made = std::make_shared<const MeshDistance>(submesh(solid_, bins_.at(id)), ray_z_);
    return std::pair{made, bins_.at(id).size() * kDistanceBytesPerTriangle};
  });
}

void SceneTiles::prepare(const TileVisitor& visit, Diagnostics& diagnostics) {
  const std::vector<TileId> ids = tiles();
  if (!index_room_) keep_index_room(expected_index_bytes());
  SerialDiagnostics warnings(diagnostics, mutex_);
  std::size_t done = 0;
  parallel_for(ids.size(), config_.workers, [&](std::size_t k) {
    // The cached index is enough (the octree stays on disk until FCL asks); without one, the
    // octree is loaded or built, and its index made and stored.
    const TileId id = ids[k];
    const VoxelCache cache = tile_cache(config_, id);
    bool from_cache = true;
    std::shared_ptr<const TileOctree> tile;
    std::optional<VoxelIndexEntry> entry = cache.load_index(config_.resolution_m);
    if (!entry) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        count_load(1, id);
      }
      try {
        tile = make_octree(id, &from_cache, 0, warnings);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        count_load(-1, id);
        throw;
      }
      entry = index_of(*tile);
      cache.store_index(*entry, warnings);
    }
    visit(id, entry->columns, tree_offset(id));
    const std::lock_guard<std::mutex> lock(mutex_);
    if (tile) count_load(-1, id);
    // The tile's size as it will be once resident (its CGAL tree counted as distance() counts it).
    largest_tile_bytes_ = std::max(largest_tile_bytes_, entry->octree_bytes + bins_.at(id).size() * kDistanceBytesPerTriangle);
    index_bytes_ += entry->columns.bytes();
    stats_.octree_nodes += entry->octree_nodes;
    ++(from_cache ? stats_.loaded : stats_.built);
    indexes_[id] = std::make_unique<VoxelIndexEntry>(std::move(*entry));
    if (tile) install(id, &Tile::octree, tile, tile->bytes);
    diagnostics.progress("tiles", static_cast<double>(++done) / ids.size());
  });
}

bool SceneTiles::build_into_cache(TileId id, Diagnostics& diagnostics) {
  if (!bins_.count(id)) throw std::out_of_range("the scene has no tile " + tile_name(id));
  return build_tile_into_cache(triangles(id), grid_, id, config_, diagnostics);
}

TriangleMesh SceneTiles::triangles(TileId id) const { return submesh(solid_, bins_.at(id)); }

template <class F>
bool SceneTiles::any_tile_meeting(Vec3 a, Vec3 b, double grow, F&& f) const {
  // Of the tiles whose closed footprint meets the grown box, those whose grown footprint the segment meets (in xy).
  const double t = grid_.tile_m();
  const int i0 = static_cast<int>(std::ceil((std::min(a.x, b.x) - grow) / t)) - 1, i1 = static_cast<int>(std::floor((std::max(a.x, b.x) + grow) / t));
  const int j0 = static_cast<int>(std::ceil((std::min(a.y, b.y) - grow) / t)) - 1, j1 = static_cast<int>(std::floor((std::max(a.y, b.y) + grow) / t));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (const TileId id{i, j}; bins_.count(id) && segment_meets({a.x, a.y}, {b.x, b.y}, grown(grid_.footprint(id), grow)) && f(id)) return true;
  return false;
}

const VoxelColumns& SceneTiles::index(TileId id) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = indexes_.find(id); it != indexes_.end()) return it->second->columns;
  }
  auto entry = std::make_unique<VoxelIndexEntry>(index_of(*octree(id)));
  const std::lock_guard<std::mutex> lock(mutex_);
  auto& kept = indexes_[id];
  if (!kept) {  // else another thread made it meanwhile: the same index
    index_bytes_ += entry->columns.bytes();
    kept = std::move(entry);
  }
  return kept->columns;
}

bool SceneTiles::fcl_hits(TileId id, Vec3 a, Vec3 b, double radius) const {
  fcl_queries_.fetch_add(1, std::memory_order_relaxed);
  return octree(id)->collision.fcl_capsule_hits(a, b, radius);
}

// The index of every tile stays in memory; a tile's octree is loaded only when FCL must decide.
bool SceneTiles::capsule_hits(Vec3 a, Vec3 b, double radius) const {
  thread_local std::vector<std::pair<int, int>> undecided;  // indexed_capsule_hits' scratch
  return any_tile_meeting(a, b, radius + config_.resolution_m, [&](TileId id) {
    const Vec3 offset = tree_offset(id);
    return indexed_capsule_hits(index(id), config_.resolution_m, a - offset, b - offset, radius,
                                [&](Vec3 p, Vec3 q) { return fcl_hits(id, p + offset, q + offset, radius); },
                                undecided);
  });
}

bool SceneTiles::fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const {
  return any_tile_meeting(a, b, radius + config_.resolution_m, [&](TileId id) { return fcl_hits(id, a, b, radius); });
}

double SceneTiles::segment_distance(Vec3 a, Vec3 b, double cutoff) const {
  double nearest = cutoff;
  any_tile_meeting(a, b, cutoff, [&](TileId id) {
    nearest = std::min(nearest, distance(id)->segment_distance(a, b, nearest));  // a tile need look no further than the nearest so far
    return false;
  });
  return nearest;
}

std::optional<double> SceneTiles::top_at(Vec2 xy) const {
  const TileId id = grid_.tile_of_voxel(static_cast<long long>(std::floor(xy.x / config_.resolution_m)),
                                        static_cast<long long>(std::floor(xy.y / config_.resolution_m)));
  if (!bins_.count(id)) return std::nullopt;
  return distance(id)->top_at(xy.x, xy.y);
}

void SceneTiles::for_each_octree(const std::function<void(const octomap::OcTree&, Vec3)>& f) const {
  for (TileId id : tiles()) f(*octree(id)->tree, tree_offset(id));
}

SceneTilesStats SceneTiles::stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::uint64_t SceneTiles::resident_bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return resident_bytes_;
}

std::uint64_t SceneTiles::index_bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return index_bytes_;
}

std::uint64_t SceneTiles::largest_tile_bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return largest_tile_bytes_;
}

void SceneTiles::keep_index_room(std::uint64_t bytes) {
  const std::lock_guard<std::mutex> lock(mutex_);
  index_room_ = bytes;
}

std::uint64_t SceneTiles::expected_index_bytes() const {
  std::uint64_t sum = 0;
  for (const auto& [id, triangles] : bins_) {
    std::error_code error;
    if (!config_.cache_dir.empty())
      if (const std::uintmax_t size = std::filesystem::file_size(tile_cache(config_, id).index_file(), error); !error) {
        sum += size;
        continue;
      }
    // The columns of the footprint that the tile's triangles span.
    const Rect f = grid_.footprint(id);
    Rect span{f.max, f.min};
    for (std::uint32_t t : triangles)
      for (std::uint32_t v : solid_.triangles[t]) {
        const Vec3& p = solid_.vertices[v];
        span = {{std::min(span.min.x, p.x), std::min(span.min.y, p.y)}, {std::max(span.max.x, p.x), std::max(span.max.y, p.y)}};
      }
    const double w = std::min(span.max.x, f.max.x) - std::max(span.min.x, f.min.x), h = std::min(span.max.y, f.max.y) - std::max(span.min.y, f.min.y);
    if (w > 0.0 && h > 0.0)
      sum += kIndexBytesPerColumn * static_cast<std::uint64_t>(std::ceil(w / config_.resolution_m) * std::ceil(h / config_.resolution_m));
  }
  return sum;
}

}  // namespace hp
