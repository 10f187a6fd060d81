#include "hangarplan/geometry/tile_grid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "hangarplan/geometry/errors.h"

namespace hp {
namespace {

long long floor_div(long long a, long long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

std::string tile_name(TileId id) { return "x" + std::to_string(id.i) + "y" + std::to_string(id.j); }

std::optional<TileId> parse_tile_name(const std::string& name) {
  int i = 0, j = 0, used = 0;
  if (std::sscanf(name.c_str(), "x%dy%d%n", &i, &j, &used) != 2 || used != static_cast<int>(name.size())) return std::nullopt;
  const TileId id{i, j};
  if (tile_name(id) != name) return std::nullopt;  // "x+1y01": not a name this program writes
  return id;
}

bool row_by_row(TileId a, TileId b) { return a.j != b.j ? a.j < b.j : a.i < b.i; }

std::string tile_size_name(double tile_m) {
  char size[32];
  std::snprintf(size, sizeof size, ".t%g", tile_m);
  return size;
}

int TileGrid::check_tile_size(double tile_m, double resolution_m) {
  const double n = tile_m / resolution_m;
  if (!(tile_m > 0.0) || !(n >= kMinTileVoxels) || std::fabs(n - std::round(n)) > 1e-9 * n || n > kMaxTileVoxels)
    throw SettingError(Setting::tile_size, "a tile must be a whole number of voxels a side, " + std::to_string(kMinTileVoxels) + " to " + std::to_string(kMaxTileVoxels) +
                                " of world.resolution_m (256 m at 1 m is the default)");
  return static_cast<int>(std::round(n));
}

TileGrid::TileGrid(const Box3& scene, double tile_m, double resolution_m)
    : tile_m_(tile_m), resolution_m_(resolution_m), n_(check_tile_size(tile_m, resolution_m)), scene_(scene_window(scene, resolution_m)) {}

Rect TileGrid::footprint(TileId id) const {
  return {{id.i * tile_m_, id.j * tile_m_}, {(id.i + 1) * tile_m_, (id.j + 1) * tile_m_}};
}

VoxelWindow TileGrid::window(TileId id) const {
  VoxelWindow w = scene_;
  w.i0 = std::max(scene_.i0, static_cast<long long>(id.i) * n_);
  w.j0 = std::max(scene_.j0, static_cast<long long>(id.j) * n_);
  w.nx = static_cast<int>(std::max(0LL, std::min(scene_.i0 + scene_.nx, static_cast<long long>(id.i + 1) * n_) - w.i0));
  w.ny = static_cast<int>(std::max(0LL, std::min(scene_.j0 + scene_.ny, static_cast<long long>(id.j + 1) * n_) - w.j0));
  return w;
}

TileId TileGrid::tile_of_voxel(long long i, long long j) const { return {static_cast<int>(floor_div(i, n_)), static_cast<int>(floor_div(j, n_))}; }

std::vector<std::pair<TileId, std::vector<std::uint32_t>>> TileGrid::bin_beyond_scene(const TriangleMesh& mesh) const {
  std::map<TileId, std::vector<std::uint32_t>> bins;
  const double r = resolution_m_;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Box3 b;
    for (const Vec3& v : mesh.triangle(t)) b.add(v);
    const TileId lo = tile_of_voxel(static_cast<long long>(std::floor(b.min.x / r)) - 1, static_cast<long long>(std::floor(b.min.y / r)) - 1);
    const TileId hi = tile_of_voxel(static_cast<long long>(std::floor(b.max.x / r)), static_cast<long long>(std::floor(b.max.y / r)));
    for (int j = lo.j; j <= hi.j; ++j)
      for (int i = lo.i; i <= hi.i; ++i) bins[{i, j}].push_back(static_cast<std::uint32_t>(t));
  }
  return {std::make_move_iterator(bins.begin()), std::make_move_iterator(bins.end())};
}

std::vector<std::pair<TileId, std::vector<std::uint32_t>>> TileGrid::bin(const TriangleMesh& mesh) const {
  auto bins = bin_beyond_scene(mesh);
  std::erase_if(bins, [&](const auto& bin) { return !holds(bin.first); });
  return bins;
}

bool TileGrid::holds(TileId id) const {
  const TileId first = tile_of_voxel(scene_.i0, scene_.j0), last = tile_of_voxel(scene_.i0 + scene_.nx - 1, scene_.j0 + scene_.ny - 1);
  return id.i >= first.i && id.i <= last.i && id.j >= first.j && id.j <= last.j;
}

TriangleMesh submesh(const TriangleMesh& mesh, const std::vector<std::uint32_t>& keep) {
  TriangleMesh out;
  out.class_names = mesh.class_names;
  std::unordered_map<std::uint32_t, std::uint32_t> renumber;
  auto vertex = [&](std::uint32_t v) {
    auto [it, added] = renumber.try_emplace(v, static_cast<std::uint32_t>(out.vertices.size()));
    if (added) out.vertices.push_back(mesh.vertices[v]);
    return it->second;
  };
  out.triangles.reserve(keep.size());
  for (std::uint32_t t : keep) {
    const auto& tri = mesh.triangles[t];
    out.triangles.push_back({vertex(tri[0]), vertex(tri[1]), vertex(tri[2])});
    if (!mesh.triangle_class.empty()) out.triangle_class.push_back(mesh.triangle_class[t]);
  }
  return out;
}

}  // namespace hp
