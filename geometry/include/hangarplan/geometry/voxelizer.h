#pragma once
// Mesh -> voxels -> octree, the solid voxelization of a city (a staged pipeline, each stage a function
// from one plain data type to the next):
//   1. surface voxels: every voxel whose closed box overlaps a triangle (exact separating-axis test,
//      Akenine-Moeller), so thin walls are never missed;
//   2. interior: buildings are solids. Per voxel column a vertical ray through its centre collects the
//      heights where it crosses the mesh; crossings pair up inside/outside (ray parity) and the voxels
//      whose centres lie between a pair are filled. Open meshes (buildings without a floor, common in
//      city models) give an odd count: the lowest crossing then pairs with the ground (the scene's
//      lowest point), i.e. the solid reaches down to the ground;
//   3. octree: the occupied voxels into an octomap::OcTree, pruned.
// Voxel (i, j, k) is the box grid.origin + [i, i+1) x [j, j+1) x [k, k+1) times the resolution; the
// origin is a multiple of the resolution, so voxels line up with the octree's cells.
//
// A window voxelizes part of a scene (a tile): the voxels of the window only, each exactly as the
// whole scene's voxelization has it, provided the mesh holds every triangle whose bounding box meets
// the window's closed footprint. That is why voxel centres are computed from global voxel indices
// (the same bits in every window), and why the open-mesh ground is the scene's, not the window's.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/triangle_mesh.h"

namespace octomap {
class OcTree;
}

namespace hp {

struct VoxelizeConfig {
  double resolution_m = 1.0;
  bool fill_interior = true;
  // Refuse a grid whose estimated peak memory exceeds this: kBytesPerGridCell per cell of the grid
  // voxelized, a whole scene or a tile (measured: NYC Midtown East whole at 1 m, 223 M cells, 347 MB peak).
  std::uint64_t max_memory_bytes = std::uint64_t{8} << 30;
};
inline constexpr double kBytesPerGridCell = 1.5;

// Voxels [i0, i0 + nx) x [j0, j0 + ny) x [k0, k0 + nz) of the global grid (voxel i spans
// [i, i + 1) resolutions from the frame's origin), and the height an open mesh's solid reaches down to.
struct VoxelWindow {
  long long i0 = 0, j0 = 0, k0 = 0;
  int nx = 0, ny = 0, nz = 0;
  double ground_z_m = 0.0;
};

// The window of a whole scene: every voxel its bounds meet, down to its lowest point.
VoxelWindow scene_window(const Box3& bounds, double resolution_m);

struct VoxelGrid {
  Vec3 origin;  // min corner of voxel (0, 0, 0), in the octree's frame
  double resolution_m = 1.0;
  int nx = 0, ny = 0, nz = 0;
  // Per column (i + j * nx): sorted, disjoint, non-adjacent occupied z-index ranges [lo, hi).
  std::vector<std::vector<std::pair<int, int>>> columns;

  std::size_t occupied() const;
  bool occupied(int i, int j, int k) const;
};

// The whole mesh (its scene_window). Throws SettingError (voxel_memory), with the numbers, if the grid's
// estimated memory exceeds config.max_memory_bytes.
VoxelGrid voxelize(const TriangleMesh& mesh, const VoxelizeConfig& config, Diagnostics& diagnostics = silent_diagnostics());
// The voxels of a window; the grid's origin is the window's corner in the mesh's frame.
VoxelGrid voxelize(const TriangleMesh& mesh, const VoxelWindow& window, const VoxelizeConfig& config,
                   Diagnostics& diagnostics = silent_diagnostics());

std::shared_ptr<octomap::OcTree> build_octree(const VoxelGrid& grid, Diagnostics& diagnostics = silent_diagnostics());

// The exact separating-axis triangle / axis-aligned box overlap test (closed sets).
bool triangle_box_overlap(Vec3 box_centre, Vec3 box_half, Vec3 a, Vec3 b, Vec3 c);

}  // namespace hp
