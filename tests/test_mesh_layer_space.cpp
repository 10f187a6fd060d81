#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/layer_raster.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/voxel_columns.h"
#include "hangarplan/geometry/voxelizer.h"
#include "hangarplan/planning/mesh_layer_space.h"

using namespace hp;

TEST_CASE("a layer raster marks the cells over voxels in the layer's band and grows them past the clearance", "[mesh][raster]") {
  TriangleMesh m;
  add_box(m, {0, 0}, {10, 10}, 0.0, 0.0, 50.0);
  add_box(m, {25.3, 0.4}, {5.0, 5.0}, 0.4, 0.0, 20.0);  // below the band
  add_box(m, {-25.0, 5.0}, {3.0, 8.0}, 0.0, 29.0, 31.0);  // a floating slab inside it
  VoxelizeConfig config;
  const VoxelGrid g = voxelize(m, config);
  const auto tree = build_octree(g);
  const Vec3 offset{100.0, -50.0, 0.0};  // planning frame = tree frame + offset
  const Rect area{{60.0, -90.0}, {140.0, -10.0}};
  const double z_lo = 28.5, z_hi = 31.5, clearance_m = 1.5;
  const LayerRaster r = rasterize_layer(VoxelColumns(*tree), offset, area, 1.0, z_lo, z_hi, clearance_m);
  REQUIRE(r.occupied.cols() == 80);
  REQUIRE(r.occupied.rows() == 80);
  CHECK(r.grow_cells == 2);

  // Occupied: a voxel of the grid within the band whose footprint meets the closed cell.
  std::vector<int> occupied(80 * 80, 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (auto [lo, hi] : g.columns[static_cast<std::size_t>(j) * g.nx + i]) {
        if (g.origin.z + hi < z_lo || g.origin.z + lo > z_hi) continue;
        const double x0 = g.origin.x + i + offset.x - area.min.x, y0 = g.origin.y + j + offset.y - area.min.y;
        for (int row = std::max(0, static_cast<int>(std::floor(y0)) - 1); row <= std::min(79, static_cast<int>(std::floor(y0 + 1))); ++row)
          for (int col = std::max(0, static_cast<int>(std::floor(x0)) - 1); col <= std::min(79, static_cast<int>(std::floor(x0 + 1))); ++col)
            if (col <= x0 + 1 && col + 1 >= x0 && row <= y0 + 1 && row + 1 >= y0) occupied[row * 80 + col] = 1;
      }
  int blocked = 0;
  for (int row = 0; row < 80; ++row)
    for (int col = 0; col < 80; ++col) {
      INFO("cell row " << row << " col " << col);
      REQUIRE(r.occupied.blocked({row, col}) == (occupied[row * 80 + col] == 1));
      bool near = false;
      for (int dr = -2; dr <= 2; ++dr)
        for (int dc = -2; dc <= 2; ++dc) {
          const int rr = row + dr, cc = col + dc;
          near = near || (rr >= 0 && cc >= 0 && rr < 80 && cc < 80 && occupied[rr * 80 + cc]);
        }
      REQUIRE(r.grown.blocked({row, col}) == near);
      blocked += occupied[row * 80 + col];
    }
  // The tower and the slab, not the low building.
  CHECK(r.occupied.blocked({40, 40}));
  CHECK(r.occupied.blocked({45, 15}));   // the slab at (-25, 5) + offset
  CHECK_FALSE(r.occupied.blocked({40, 65}));  // the low building at (25, 0) + offset
  CHECK(blocked > 22 * 22);
}

TEST_CASE("a segment the mesh layer space calls free is free for FCL", "[mesh][raster][collision]") {
  CityConfig city;
  city.blocks = 3;
  const auto tree = build_octree(voxelize(generate_city(city), VoxelizeConfig{}));
  const Vec3 offset{15.0, -30.0, 0.0};
  const OctreeCollision collision(tree, offset);
  const double tile_m = 3 * (city.block_m + city.street_m), clearance_m = 1.5;
  const Rect area{{offset.x - 10, offset.y - 10}, {offset.x + tile_m + 10, offset.y + tile_m + 10}};
  Rng rng(5);
  for (int h : {30, 60, 90, 120}) {
    INFO("layer " << h);
    const MeshLayerSpace space(rasterize_layer(collision.voxels(), offset, area, 1.0, h - clearance_m, h + clearance_m, clearance_m), h, 5.0);
    int free = 0, fcl_free = 0;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 a{area.min.x + rng.uniform() * area.width(), area.min.y + rng.uniform() * area.height()};
      const double heading = 2 * M_PI * rng.uniform(), length = 80 * rng.uniform();
      const Vec2 b{a.x + length * std::cos(heading), a.y + length * std::sin(heading)};
      const bool fcl_says_free = !collision.fcl_capsule_hits({a.x, a.y, double(h)}, {b.x, b.y, double(h)}, clearance_m);
      fcl_free += fcl_says_free;
      if (!space.bounds().contains(b) || !space.segment_free(a, b)) continue;
      ++free;
      INFO("segment (" << a.x << ", " << a.y << ") - (" << b.x << ", " << b.y << ")");
      REQUIRE(fcl_says_free);
    }
    // Conservative, not empty: most of what FCL clears, the raster clears too.
    CHECK(free > 200);
    CHECK(free > fcl_free / 2);
  }
}
