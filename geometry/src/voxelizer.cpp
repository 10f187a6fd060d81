#include "hangarplan/geometry/voxelizer.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/text_format.h"

namespace hp {
namespace {

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross3(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A triangle's projection on an axis against the box's projection radius.
bool separated(Vec3 axis, Vec3 v0, Vec3 v1, Vec3 v2, Vec3 half) {
  const double p0 = dot3(axis, v0), p1 = dot3(axis, v1), p2 = dot3(axis, v2);
  const double r = half.x * std::fabs(axis.x) + half.y * std::fabs(axis.y) + half.z * std::fabs(axis.z);
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

// The column ray's x, y: the column centre nudged by an irrational fraction of a voxel, so that it
// does not pass exactly through the edges and vertices of axis-aligned, grid-aligned geometry.
constexpr double kJitterX = 0.000123456789 * 1.41421356237;
constexpr double kJitterY = 0.000098765432 * 1.73205080757;

}  // namespace

bool triangle_box_overlap(Vec3 centre, Vec3 half, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 v0 = sub(a, centre), v1 = sub(b, centre), v2 = sub(c, centre);
  const Vec3 e[3] = {sub(v1, v0), sub(v2, v1), sub(v0, v2)};
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // The triangle's plane first: it rejects most boxes of a large triangle's bounding box.
  const Vec3 n = cross3(e[0], e[1]);
  if (std::fabs(dot3(n, v0)) > half.x * std::fabs(n.x) + half.y * std::fabs(n.y) + half.z * std::fabs(n.z)) return false;
  // The box's face normals (the triangle's bounding box against the box).
  for (const Vec3& axis : axes)
    if (separated(axis, v0, v1, v2, half)) return false;
  // The nine edge cross products.
  for (const Vec3& edge : e)
    for (const Vec3& axis : axes) {
      const Vec3 sep = cross3(edge, axis);
      if (sep.x == 0 && sep.y == 0 && sep.z == 0) continue;
      if (separated(sep, v0, v1, v2, half)) return false;
    }
  return true;
}

std::size_t VoxelGrid::occupied() const {
  std::size_t n = 0;
  for (const auto& c : columns)
    for (auto [lo, hi] : c) n += static_cast<std::size_t>(hi - lo);
  return n;
}

bool VoxelGrid::occupied(int i, int j, int k) const {
  if (i < 0 || j < 0 || i >= nx || j >= ny) return false;
  for (auto [lo, hi] : columns[static_cast<std::size_t>(j) * nx + i])
    if (k >= lo && k < hi) return true;
  return false;
}

VoxelWindow scene_window(const Box3& b, double r) {
  VoxelWindow w;
  w.i0 = static_cast<long long>(std::floor(b.min.x / r));
  w.j0 = static_cast<long long>(std::floor(b.min.y / r));
  w.k0 = static_cast<long long>(std::floor(b.min.z / r));
  w.nx = static_cast<int>(static_cast<long long>(std::floor(b.max.x / r)) - w.i0 + 1);
  w.ny = static_cast<int>(static_cast<long long>(std::floor(b.max.y / r)) - w.j0 + 1);
  w.nz = static_cast<int>(static_cast<long long>(std::floor(b.max.z / r)) - w.k0 + 1);
  w.ground_z_m = b.min.z;
  return w;
}

VoxelGrid voxelize(const TriangleMesh& mesh, const VoxelizeConfig& config, Diagnostics& diagnostics) {
  const double r = config.resolution_m;
  if (!(r > 0.0) || !std::isfinite(r)) throw SettingError(Setting::voxel_resolution, "the voxel resolution must be positive");
  const Box3 bounds = mesh.bounds();
  if (bounds.empty()) throw SettingError(Setting::scene_content, "the mesh has no triangles");
  return voxelize(mesh, scene_window(bounds, r), config, diagnostics);
}

VoxelGrid voxelize(const TriangleMesh& mesh, const VoxelWindow& window, const VoxelizeConfig& config, Diagnostics& diagnostics) {
  const double r = config.resolution_m;
  if (!(r > 0.0) || !std::isfinite(r)) throw SettingError(Setting::voxel_resolution, "the voxel resolution must be positive");
  const std::uint64_t cells = static_cast<std::uint64_t>(window.nx) * window.ny * window.nz;
  const double bytes = kBytesPerGridCell * static_cast<double>(cells);
  if (bytes > static_cast<double>(config.max_memory_bytes)) {
    throw SettingError(Setting::voxel_memory, formatted(
                  "a %g m voxel grid over this mesh has %llu cells, about %.2f GiB, more than the memory limit of %.2f GiB "
                  "(choose a coarser resolution_m or raise --max-memory)",
                  r, static_cast<unsigned long long>(cells), bytes / (1 << 30), static_cast<double>(config.max_memory_bytes) / (1 << 30)));
  }

  VoxelGrid grid;
  grid.resolution_m = r;
  grid.origin = {static_cast<double>(window.i0) * r, static_cast<double>(window.j0) * r, static_cast<double>(window.k0) * r};
  grid.nx = window.nx;
  grid.ny = window.ny;
  grid.nz = window.nz;
  const std::size_t column_count = static_cast<std::size_t>(grid.nx) * grid.ny;
  std::vector<std::vector<int>> surface(column_count);
  std::vector<std::vector<double>> crossings(column_count);
  // Global voxel indices: voxel g spans [g, g + 1) resolutions, its centre (g + 0.5) resolutions.
  auto first = [&](double v) { return static_cast<long long>(std::floor(v / r)); };
  auto centre = [&](long long g) { return (static_cast<double>(g) + 0.5) * r; };
  const long long i_end = window.i0 + window.nx, j_end = window.j0 + window.ny, k_end = window.k0 + window.nz;
  const Vec3 half{0.5 * r, 0.5 * r, 0.5 * r};

  const std::size_t total = mesh.triangles.size();
  for (std::size_t t = 0; t < total; ++t) {
    if ((t & 4095) == 0) diagnostics.progress("voxelizing", static_cast<double>(t) / total);
    const auto [a, b, c] = mesh.triangle(t);
    Box3 tb;
    tb.add(a);
    tb.add(b);
    tb.add(c);
    const long long i0 = first(tb.min.x), i1 = first(tb.max.x), j0 = first(tb.min.y), j1 = first(tb.max.y);
    const long long k0 = first(tb.min.z), k1 = first(tb.max.z);
    // A triangle exactly on a voxel boundary touches the voxels on both sides (closed boxes).
    const long long i_lo = std::max(window.i0, i0 - 1), i_hi = std::min(i_end - 1, i1);
    const long long j_lo = std::max(window.j0, j0 - 1), j_hi = std::min(j_end - 1, j1);
    const long long k_lo = std::max(window.k0, k0 - 1), k_hi = std::min(k_end - 1, k1);
    for (long long j = j_lo; j <= j_hi; ++j)
      for (long long i = i_lo; i <= i_hi; ++i) {
        auto& column = surface[static_cast<std::size_t>(j - window.j0) * grid.nx + static_cast<std::size_t>(i - window.i0)];
        for (long long k = k_lo; k <= k_hi; ++k)
          if (triangle_box_overlap({centre(i), centre(j), centre(k)}, half, a, b, c)) column.push_back(static_cast<int>(k - window.k0));
      }
    if (!config.fill_interior) continue;
    // The vertical rays through this triangle's xy footprint (walls project to nothing and are skipped).
    const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::fabs(area2) < 1e-12) continue;
    for (long long j = std::max(window.j0, j0); j <= std::min(j_end - 1, j1); ++j)
      for (long long i = std::max(window.i0, i0); i <= std::min(i_end - 1, i1); ++i) {
        const double px = centre(i) + kJitterX * r, py = centre(j) + kJitterY * r;
        const double w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area2;
        const double w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area2;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
        crossings[static_cast<std::size_t>(j - window.j0) * grid.nx + static_cast<std::size_t>(i - window.i0)].push_back(w0 * a.z + w1 * b.z +
                                                                                                                     w2 * c.z);
      }
  }

  grid.columns.resize(column_count);
  for (std::size_t col = 0; col < column_count; ++col) {
    if ((col & 65535) == 0) diagnostics.progress("filling", static_cast<double>(col) / column_count);
    std::vector<int>& ks = surface[col];
    auto& z = crossings[col];
    if (!z.empty()) {
      std::sort(z.begin(), z.end());
      if (z.size() % 2 == 1) z.insert(z.begin(), window.ground_z_m);  // open mesh: solid down to the ground
      for (std::size_t m = 0; m + 1 < z.size(); m += 2) {
        const int lo = static_cast<int>(std::ceil(z[m] / r - 0.5) - window.k0);
        const int hi = static_cast<int>(std::floor(z[m + 1] / r - 0.5) - window.k0);
        for (int k = std::max(lo, 0); k <= std::min(hi, grid.nz - 1); ++k) ks.push_back(k);
      }
      std::vector<double>().swap(z);
    }
    if (ks.empty()) continue;
    std::sort(ks.begin(), ks.end());
    auto& ranges = grid.columns[col];
    for (int k : ks) {
      if (!ranges.empty() && k <= ranges.back().second) ranges.back().second = std::max(ranges.back().second, k + 1);
      else ranges.push_back({k, k + 1});
    }
    std::vector<int>().swap(ks);
  }
  diagnostics.progress("voxelizing", 1.0);
  return grid;
}

namespace {

// An OcTree that can take a whole occupied cube as one node: building from the largest aligned cubes
// touches each leaf of the result once, instead of descending the tree once per voxel.
class CubeOcTree : public octomap::OcTree {
 public:
  using octomap::OcTree::OcTree;
  void set_occupied_cube(const octomap::OcTreeKey& key, unsigned depth) {
    if (!root) {
      root = new octomap::OcTreeNode();
      ++tree_size;
    }
    octomap::OcTreeNode* node = root;
    for (unsigned d = 0; d < depth; ++d) {
      const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(tree_depth) - 1 - static_cast<int>(d));
      if (!nodeChildExists(node, pos)) createNodeChild(node, pos);
      node = getNodeChild(node, pos);
    }
    node->setLogOdds(clamping_thres_max);
    size_changed = true;
  }
};

// Occupancy per column as bits along z, one level of the cube pyramid.
struct BitLevel {
  int nx = 0, ny = 0, nz = 0, words = 0;
  std::vector<std::uint64_t> bits;
  std::uint64_t* column(int i, int j) { return &bits[(static_cast<std::size_t>(j) * nx + i) * words]; }
  const std::uint64_t* column(int i, int j) const { return &bits[(static_cast<std::size_t>(j) * nx + i) * words]; }
  bool get(int i, int j, int k) const {
    if (i >= nx || j >= ny || k >= nz) return false;
    return (column(i, j)[k >> 6] >> (k & 63)) & 1u;
  }
};

BitLevel make_level(int nx, int ny, int nz) {
  BitLevel l;
  l.nx = nx;
  l.ny = ny;
  l.nz = nz;
  l.words = (nz + 63) / 64;
  l.bits.assign(static_cast<std::size_t>(nx) * ny * l.words, 0);
  return l;
}

// Bit m of the result = bits 2m and 2m+1 of w both set (32 result bits per input word).
std::uint64_t pair_and(std::uint64_t w) {
  std::uint64_t x = w & (w >> 1) & 0x5555555555555555ULL;
  x = (x | (x >> 1)) & 0x3333333333333333ULL;
  x = (x | (x >> 2)) & 0x0F0F0F0F0F0F0F0FULL;
  x = (x | (x >> 4)) & 0x00FF00FF00FF00FFULL;
  x = (x | (x >> 8)) & 0x0000FFFF0000FFFFULL;
  x = (x | (x >> 16)) & 0x00000000FFFFFFFFULL;
  return x;
}

BitLevel coarsen(const BitLevel& fine) {
  BitLevel c = make_level((fine.nx + 1) / 2, (fine.ny + 1) / 2, (fine.nz + 1) / 2);
  std::vector<std::uint64_t> all(static_cast<std::size_t>(fine.words));
  for (int j = 0; j < c.ny; ++j)
    for (int i = 0; i < c.nx; ++i) {
      // A coarse cell is full iff its 8 children are: AND the 4 child columns, then pairs along z.
      bool inside = 2 * i + 1 < fine.nx && 2 * j + 1 < fine.ny;
      if (!inside) continue;  // a cube reaching past the grid is never full
      for (int w = 0; w < fine.words; ++w)
        all[w] = fine.column(2 * i, 2 * j)[w] & fine.column(2 * i + 1, 2 * j)[w] & fine.column(2 * i, 2 * j + 1)[w] &
                 fine.column(2 * i + 1, 2 * j + 1)[w];
      std::uint64_t* out = c.column(i, j);
      for (int w = 0; w < fine.words; ++w) out[w >> 1] |= pair_and(all[w]) << (32 * (w & 1));
      if (fine.nz % 2 == 1) {  // the last coarse cell along z reaches past the grid
        const int k = c.nz - 1;
        out[k >> 6] &= ~(std::uint64_t{1} << (k & 63));
      }
    }
  return c;
}

}  // namespace

std::shared_ptr<octomap::OcTree> build_octree(const VoxelGrid& grid, Diagnostics& diagnostics) {
  auto tree = std::make_shared<CubeOcTree>(grid.resolution_m);
  const double r = grid.resolution_m;
  octomap::OcTreeKey first;
  if (!tree->coordToKeyChecked(octomap::point3d(static_cast<float>(grid.origin.x + 0.5 * r), static_cast<float>(grid.origin.y + 0.5 * r),
                                                static_cast<float>(grid.origin.z + 0.5 * r)),
                               first) ||
      !tree->coordToKeyChecked(octomap::point3d(static_cast<float>(grid.origin.x + (grid.nx - 0.5) * r),
                                                static_cast<float>(grid.origin.y + (grid.ny - 0.5) * r),
                                                static_cast<float>(grid.origin.z + (grid.nz - 0.5) * r)),
                               first))
    throw SettingError(Setting::scene_position, "the voxel grid does not fit in an octree at this resolution (recentre the scene)");
  tree->coordToKeyChecked(octomap::point3d(static_cast<float>(grid.origin.x + 0.5 * r), static_cast<float>(grid.origin.y + 0.5 * r),
                                           static_cast<float>(grid.origin.z + 0.5 * r)),
                          first);
  // Level 0 in key-aligned coordinates: the grid shifted so that cell 0 sits on a multiple of 2^top.
  constexpr int top = 6;  // cubes of up to 64 voxels a side; prune() merges larger ones
  const int sx = first[0] & ((1 << top) - 1), sy = first[1] & ((1 << top) - 1), sz = first[2] & ((1 << top) - 1);
  std::vector<BitLevel> levels;
  levels.push_back(make_level(grid.nx + sx, grid.ny + sy, grid.nz + sz));
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      std::uint64_t* col = levels[0].column(i + sx, j + sy);
      for (auto [lo, hi] : grid.columns[static_cast<std::size_t>(j) * grid.nx + i])
        for (int k = lo + sz; k < hi + sz; ++k) col[k >> 6] |= std::uint64_t{1} << (k & 63);
    }
  while (static_cast<int>(levels.size()) <= top) levels.push_back(coarsen(levels.back()));
  diagnostics.progress("octree", 0.5);

  // Emit every full cube whose parent is not full, from the largest down.
  const octomap::OcTreeKey base(static_cast<octomap::key_type>(first[0] - sx), static_cast<octomap::key_type>(first[1] - sy),
                                static_cast<octomap::key_type>(first[2] - sz));
  const unsigned depth = tree->getTreeDepth();
  for (int level = top; level >= 0; --level) {
    const BitLevel& l = levels[level];
    for (int j = 0; j < l.ny; ++j)
      for (int i = 0; i < l.nx; ++i) {
        const std::uint64_t* col = l.column(i, j);
        for (int w = 0; w < l.words; ++w)
          for (std::uint64_t bits = col[w]; bits; bits &= bits - 1) {
            const int k = w * 64 + __builtin_ctzll(bits);
            if (level < top && levels[level + 1].get(i / 2, j / 2, k / 2)) continue;
            const octomap::OcTreeKey key(static_cast<octomap::key_type>(base[0] + (i << level)),
                                         static_cast<octomap::key_type>(base[1] + (j << level)),
                                         static_cast<octomap::key_type>(base[2] + (k << level)));
            tree->set_occupied_cube(key, depth - static_cast<unsigned>(level));
          }
      }
  }
  tree->updateInnerOccupancy();
  tree->prune();
  diagnostics.progress("octree", 1.0);
  return tree;
}

}  // namespace hp
