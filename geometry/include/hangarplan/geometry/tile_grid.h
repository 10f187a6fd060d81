#pragma once
// The square tiles a mesh world is cut into, aligned to the voxel grid: tile (i, j) holds the voxels
// whose global indices lie in [i n, (i + 1) n) x [j n, (j + 1) n), n = tile_m / resolution_m, over the
// scene's whole height. Each tile is voxelized, indexed and cached on its own from the triangles that
// can touch it; its name ("x3y-2") is what `hangarplan tiles` lists and builds.

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/triangle_mesh.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/geometry/voxelizer.h"

namespace hp {

struct TileId {
  int i = 0, j = 0;
  friend auto operator<=>(const TileId&, const TileId&) = default;
};

std::string tile_name(TileId id);
std::optional<TileId> parse_tile_name(const std::string& name);  // none unless exactly "x<int>y<int>"
// Row by row from the south-west: the order tiles are listed in.
bool row_by_row(TileId a, TileId b);
// What names a tile size in the cache's entries: ".t256".
std::string tile_size_name(double tile_m);

class TileGrid {
 public:
  // scene: the bounds of the triangles to voxelize (planning frame). Throws SettingError (tile_size)
  // unless tile_m is a positive whole number of voxels (check_tile_size).
  TileGrid(const Box3& scene, double tile_m, double resolution_m);
  // The voxels a side of a tile; throws SettingError (tile_size) unless a whole number from
  // kMinTileVoxels (a tile's octree and index cost more than its voxels below) to kMaxTileVoxels.
  // The one rule: the scenario reader calls it too.
  static constexpr int kMinTileVoxels = 16, kMaxTileVoxels = 30000;
  static int check_tile_size(double tile_m, double resolution_m);

  double tile_m() const { return tile_m_; }
  double resolution_m() const { return resolution_m_; }
  int voxels_per_tile() const { return n_; }
  // The tile's closed footprint, planning frame.
  Rect footprint(TileId id) const;
  // The tile's voxels within the scene's (its bounds' voxels: a tile at the edge is cut there), over
  // the scene's height, the scene's lowest point as the open-mesh ground.
  VoxelWindow window(TileId id) const;
  // The tile of global voxel column (i, j).
  TileId tile_of_voxel(long long i, long long j) const;

  // Per tile of the scene, the triangles that can touch it: those whose voxel range, as the voxelizer
  // walks it (one voxel before the bounding box's first, for touching), meets the tile. A superset
  // of the triangles whose closed bounding box meets the closed footprint.
  std::vector<std::pair<TileId, std::vector<std::uint32_t>>> bin(const TriangleMesh& mesh) const;
  // The same, not cut to the scene's tiles: for a scene binned part by part (`hangarplan tiles list`,
  // file by file), whose whole bounds are known only at the end; within them (holds), the same bins.
  std::vector<std::pair<TileId, std::vector<std::uint32_t>>> bin_beyond_scene(const TriangleMesh& mesh) const;
  // Is the tile one of the scene's (from its first to its last, row and column)?
  bool holds(TileId id) const;

 private:
  double tile_m_, resolution_m_;
  int n_;
  VoxelWindow scene_;
};

// The triangles `keep` (ascending) of a mesh, with the vertices they use and all its class names.
TriangleMesh submesh(const TriangleMesh& mesh, const std::vector<std::uint32_t>& keep);

}  // namespace hp
