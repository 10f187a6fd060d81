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
// answers is the whole scene's. Not for concurrent use (like OctreeCollision).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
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

// --max-memory's default. At 100 km2 of the NYC mosaic on a 24 GB machine, 2 GiB plans cold with a
// 6.5 GB peak and warm in 67 s, where 8 GiB peaks at 14.8 GB cold and plans warm in 72 s (the
// octrees a leg passes are loaded once either way; what else grows with the area stays outside it).
inline constexpr std::uint64_t kDefaultResidentTileBytes = std::uint64_t{2} << 30;

struct SceneTilesConfig {
  double tile_m = 512.0;       // a whole number of voxels a side
  double resolution_m = 1.0;   // voxels
  bool fill_interior = true;
  std::string cache_dir;       // empty: no cache (an evicted tile is voxelized again)
  std::string cache_key;       // the scene's voxel cache key (voxel_cache_key); each tile's entry is named from it
  std::uint64_t max_resident_bytes = kDefaultResidentTileBytes;  // the budget of the resident tiles (--max-memory)
  unsigned workers = 0;        // tiles built at once by prepare(); 0: one per core
};

struct SceneTilesStats {
  std::size_t tiles = 0;           // tiles holding triangles
  std::size_t built = 0;           // voxelized (cold)
  std::size_t loaded = 0;          // read from the cache
  std::size_t evicted = 0;
  std::size_t octree_nodes = 0;    // over all tiles, as prepare() found them
  std::uint64_t peak_resident_bytes = 0;
};

class SceneTiles {
 public:
  // solid: the triangles to voxelize and check against, planning frame; kept by reference.
  // Throws std::invalid_argument on a tile size that is no whole number of voxels.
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

  const SceneTilesStats& stats() const { return stats_; }
  std::uint64_t fcl_queries() const;  // FCL collision queries so far, by both checks
  // The resident tiles (octrees, CGAL trees): what --max-memory bounds; and the voxel indexes of
  // every tile, which stay.
  std::uint64_t resident_bytes() const { return resident_bytes_; }
  std::uint64_t index_bytes() const { return index_bytes_; }

 private:
  struct Tile;
  // From the cache, else voxelized and stored (a store that fails is a warning to diagnostics).
  // known_bytes: the octree's heap, if an index entry has it (else counted).
  std::unique_ptr<Tile> make_tile(TileId id, bool* from_cache, std::uint64_t known_bytes, Diagnostics& diagnostics) const;
  static VoxelIndexEntry index_of(const Tile& tile);
  // A tile's octree and its CGAL tree are held apart (a height or distance query needs no octree),
  // evicted together.
  Tile& slot(TileId id) const;        // its entry among the resident tiles (made empty), marked as used
  Tile& with_octree(TileId id) const;  // loaded if need be, the least recently used evicted to make room
  void take_bytes(TileId id, Tile& tile, std::uint64_t bytes) const;  // the tile grows by bytes of the budget, others evicted
  const VoxelColumns& index(TileId id) const;  // kept from prepare(), else made from the tile's octree
  void admit(TileId id, std::unique_ptr<Tile> loaded) const;  // its octree into the tile's entry
  void evict_beyond(std::uint64_t budget, TileId keep) const;
  const MeshDistance& distance(TileId id) const;  // built on first use
  template <class F>
  bool any_tile_meeting(Vec3 a, Vec3 b, double grow, F&& f) const;

  const TriangleMesh& solid_;
  SceneTilesConfig config_;
  TileGrid grid_;
  std::map<TileId, std::vector<std::uint32_t>> bins_;
  mutable std::map<TileId, std::unique_ptr<Tile>> resident_;
  mutable std::uint64_t resident_bytes_ = 0;
  mutable std::uint64_t clock_ = 0;
  mutable std::map<TileId, std::unique_ptr<VoxelIndexEntry>> indexes_;  // every tile's, never evicted
  mutable std::uint64_t index_bytes_ = 0;
  mutable std::vector<std::pair<int, int>> undecided_;  // capsule_hits' scratch
  mutable SceneTilesStats stats_;
  mutable std::uint64_t fcl_queries_of_evicted_ = 0;
  std::pair<double, double> ray_z_;  // MeshDistance::vertical_extent of the whole scene
  mutable std::mutex mutex_;  // prepare()'s workers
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
