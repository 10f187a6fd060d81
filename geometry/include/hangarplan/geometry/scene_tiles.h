#pragma once
// A mesh world's voxels as tiles (tile_grid.h), built, cached and held on their own: a tile is its
// triangles, their octree (a .bt in the voxel cache, keyed by the scene's key, the tile size and the
// tile), the index of the voxels FCL can report (VoxelColumns; an .idx beside the .bt), FCL's object
// and, once a check asks, the CGAL tree of its triangles. The indexes (some 5 MB per km2 of
// Manhattan) stay in memory and settle most capsule checks; a warm start reads them alone. Octrees
// and CGAL trees (some 150 MB per km2) are loaded on demand and
// the least recently used evicted while they exceed the memory budget, so no stage holds the voxels
// of the whole scene; an evicted tile comes back from the cache (or is built again, to the same
// voxels).
//
// The queries span tiles: a segment is asked of every tile its capsule can reach (in xy). Each
// tile's octree holds exactly the scene's voxels within its footprint, so the union of the tiles'
// answers is the whole scene's.
//
// Threads: once constructed (and prepared), the queries (capsule_hits, fcl_capsule_hits,
// segment_distance, top_at, for_each_octree, index) and the counters may be called from several
// threads at once; their answers do not depend on which tiles are resident. A tile is loaded by one
// thread while those that need it too wait for it; a tile evicted while another thread still
// queries it stays alive until that query ends (the budget keeps room for it: one tile per thread
// that plans, counted by the world). prepare(), keep_index_room() and build_into_cache() are not for
// use beside the queries.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/geometry/triangle_mesh.h"
#include "hangarplan/geometry/vec.h"

namespace octomap {
class OcTree;
}

namespace hp {

class MeshDistance;
class VoxelCache;
class VoxelColumns;
struct VoxelIndexEntry;

// --max-memory's default: the whole process's budget (memory_budget.h). At 100 km2 of the NYC
// mosaic the parts kept whole take 2.2 GiB, so 4 GiB leaves the tiles 1.8 GiB; that plans 20
// missions warm in 18 s, and 2.5 GiB (0.3 GiB of tiles) in 20 s.
inline constexpr std::uint64_t kDefaultMemoryBytes = std::uint64_t{4} << 30;
// A voxel index's bytes per column: a run's start and one run (VoxelColumns).
inline constexpr std::uint64_t kIndexBytesPerColumn = 9;

struct SceneTilesConfig {
  double tile_m = 512.0;       // a whole number of voxels a side
  double resolution_m = 1.0;   // voxels
  bool fill_interior = true;
  std::string cache_dir;       // empty: no cache (an evicted tile is voxelized again)
  std::string cache_key;       // the scene's voxel cache key (voxel_cache_key); each tile's entry is named from it
  // What the tiles may hold in all: their triangle lists, every tile's voxel index, the resident
  // octrees and CGAL trees, and room for the tiles being loaded (each counted at the largest tile's
  // size); the least recently used tiles are evicted to stay within it (but the one in use).
  std::uint64_t max_resident_bytes = kDefaultMemoryBytes;
  unsigned workers = 0;        // tiles built at once by prepare(); 0: one per core
};

struct SceneTilesStats {
  std::size_t tiles = 0;           // tiles holding triangles
  std::size_t built = 0;           // voxelized (cold)
  std::size_t loaded = 0;          // read from the cache
  std::size_t evicted = 0;
  std::size_t octree_nodes = 0;    // over all tiles, as prepare() found them
  std::uint64_t peak_resident_bytes = 0;  // the resident tiles' most
  std::uint64_t peak_held_bytes = 0;      // the most held in all (as max_resident_bytes counts)
};

class SceneTiles {
 public:
  // solid: the triangles to voxelize and check against, planning frame; kept by reference.
  // Throws SettingError (tile_size) on a tile size that is no whole number of voxels.
  SceneTiles(const TriangleMesh& solid, const SceneTilesConfig& config);
  ~SceneTiles();
  SceneTiles(const SceneTiles&) = delete;
  SceneTiles& operator=(const SceneTiles&) = delete;

  const TileGrid& grid() const { return grid_; }
  // The tiles holding triangles, row by row from the south-west.
  std::vector<TileId> tiles() const;
  bool has(TileId id) const { return bins_.count(id) != 0; }
  // Where a tile's octree is cached (empty without a cache).
  std::string tile_file(TileId id) const;
  // The octree frame of a tile is the planning frame minus this (its south-west corner).
  Vec3 tree_offset(TileId id) const;

  // Every tile's index, `workers` at once: read from the cache (the octree left there until a check
  // needs it), else made from the octree, loaded or built; visit(id, voxel index, tree offset) once
  // per tile, in no fixed order, from the workers at once (for different tiles).
  using TileVisitor = std::function<void(TileId, const VoxelColumns&, Vec3)>;
  void prepare(const TileVisitor& visit, Diagnostics& diagnostics);
  // One tile, octree and index, into the cache (build_tile_into_cache).
  bool build_into_cache(TileId id, Diagnostics& diagnostics);
  // A tile's triangles: those TileGrid::bin gives it, in the scene's order.
  TriangleMesh triangles(TileId id) const;

  // Segment a-b in the planning frame: the voxel index settles what it can, FCL the rest
  // (OctreeCollision::capsule_hits); fcl_capsule_hits asks FCL alone.
  bool capsule_hits(Vec3 a, Vec3 b, double radius) const;
  bool fcl_capsule_hits(Vec3 a, Vec3 b, double radius) const;
  // CGAL: the distance from a-b to the nearest triangle, or cutoff if none is nearer.
  double segment_distance(Vec3 a, Vec3 b, double cutoff) const;
  // CGAL: the highest triangle above xy.
  std::optional<double> top_at(Vec2 xy) const;
  // f(tree, tree offset) for every tile, loading each in turn.
  void for_each_octree(const std::function<void(const octomap::OcTree&, Vec3)>& f) const;

  SceneTilesStats stats() const;
  std::uint64_t fcl_queries() const { return fcl_queries_.load(std::memory_order_relaxed); }  // FCL collision queries so far, by both checks
  // The resident tiles (octrees, CGAL trees); the voxel indexes of every tile and the tiles'
  // triangle lists, which stay; the largest tile (octree and CGAL tree) seen so far.
  std::uint64_t resident_bytes() const;
  std::uint64_t index_bytes() const;
  std::uint64_t bin_bytes() const { return bin_bytes_; }
  std::uint64_t max_bytes() const { return config_.max_resident_bytes; }  // what the tiles may hold in all
  std::uint64_t largest_tile_bytes() const;
  // What the voxel indexes will hold before they are made: a cached one's file size, else
  // kIndexBytesPerColumn for each column under the tile's triangles (the NYC mosaic's indexes hold
  // 8.8 bytes a column).
  std::uint64_t expected_index_bytes() const;
  // The room prepare() keeps for the indexes while they come in, if the caller has it already
  // (expected_index_bytes() walks every triangle); else prepare() asks expected_index_bytes().
  void keep_index_room(std::uint64_t bytes);

 private:
  struct TileOctree;
  // A tile's octree (with FCL's object) and its CGAL tree are held apart (a height or distance query
  // needs no octree), evicted together.
  struct Tile {
    std::shared_ptr<const TileOctree> octree;
    std::shared_ptr<const MeshDistance> distance;
    std::uint64_t bytes = 0;  // of both
    std::uint64_t last_use = 0;
  };
  enum class Part { octree, distance };
  // From the cache, else voxelized and stored (a store that fails is a warning to diagnostics).
  // known_bytes: the octree's heap, if an index entry has it (else counted).
  std::shared_ptr<const TileOctree> make_octree(TileId id, bool* from_cache, std::uint64_t known_bytes, Diagnostics& diagnostics) const;
  static VoxelIndexEntry index_of(const TileOctree& octree);
  // The tile's part, resident or loaded (by this thread, or waited for while another loads it); the
  // least recently used tiles are evicted to make room. Locks mutex_ itself.
  template <class T, class Make>
  std::shared_ptr<const T> resident(TileId id, std::shared_ptr<const T> Tile::*part, Part kind, Make&& make) const;
  std::shared_ptr<const TileOctree> octree(TileId id) const;
  std::shared_ptr<const MeshDistance> distance(TileId id) const;
  // With mutex_ held: the part into the tile's entry, its bytes taken from the budget.
  template <class T>
  void install(TileId id, std::shared_ptr<const T> Tile::*part, std::shared_ptr<const T> made, std::uint64_t bytes) const;
  // With mutex_ held: evicts the least recently used tiles but keep until what is held fits the budget.
  void evict_beyond_budget(TileId keep) const;
  // With mutex_ held: a load of tile id starts or ends (given room at the largest tile's size).
  void count_load(int change, TileId id) const;
  const VoxelColumns& index(TileId id) const;  // kept from prepare(), else made from the tile's octree
  template <class F>
  bool any_tile_meeting(Vec3 a, Vec3 b, double grow, F&& f) const;
  bool fcl_hits(TileId id, Vec3 a, Vec3 b, double radius) const;  // FCL against the tile's octree, counted

  const TriangleMesh& solid_;
  SceneTilesConfig config_;
  TileGrid grid_;
  std::map<TileId, std::vector<std::uint32_t>> bins_;
  std::uint64_t bin_bytes_ = 0;
  std::pair<double, double> ray_z_;  // MeshDistance::vertical_extent of the whole scene
  // Guarded by mutex_: the resident tiles, what is being loaded, the indexes (every tile's, never
  // evicted: a reference to one stays valid), the counters.
  mutable std::mutex mutex_;
  mutable std::condition_variable loaded_;  // a part that was being loaded is in (or failed)
  mutable std::map<TileId, Tile> resident_;
  mutable std::set<std::pair<TileId, Part>> loading_;
  mutable std::uint64_t resident_bytes_ = 0;
  mutable std::uint64_t clock_ = 0;
  mutable std::map<TileId, std::unique_ptr<VoxelIndexEntry>> indexes_;
  mutable std::uint64_t index_bytes_ = 0;
  std::optional<std::uint64_t> index_room_;  // room kept for the indexes while they come in (keep_index_room, or prepare)
  mutable std::size_t loads_ = 0;  // tiles being loaded or built
  mutable std::uint64_t largest_tile_bytes_ = 0;
  mutable std::uint64_t evicted_since_trim_ = 0;
  mutable SceneTilesStats stats_;
  mutable std::atomic<std::uint64_t> fcl_queries_{0};
};

// A tile's entry in the voxel cache: its octree (.bt), index (.idx) and triangles (.mesh).
VoxelCache tile_cache(const SceneTilesConfig& config, TileId id);
// A tile's octree from its triangles (SceneTiles::triangles), in the tile's frame and as the cache
// holds it: every tile is voxelized by this, whoever builds it.
std::shared_ptr<octomap::OcTree> voxelize_tile(const TriangleMesh& triangles, const TileGrid& grid, TileId id, bool fill_interior);
// What an octree takes of the heap (VoxelIndexEntry::octree_bytes).
std::uint64_t octree_heap_bytes(const octomap::OcTree& tree);
// One tile's octree and index into the cache from its triangles, unless there already (`hangarplan
// tiles build`): false if both were. Throws OutputError if they cannot be written there.
bool build_tile_into_cache(const TriangleMesh& triangles, const TileGrid& grid, TileId id, const SceneTilesConfig& config, Diagnostics& diagnostics);

}  // namespace hp
