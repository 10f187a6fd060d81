#include <catch2/catch.hpp>

#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <vector>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/voxel_columns.h"
#include "hangarplan/geometry/voxelizer.h"

using namespace hp;

namespace {

// Inside the (possibly rotated) box footprint, and between 0 and top.
bool in_box(Vec3 p, Vec2 centre, Vec2 half, double rotation, double top, double grow) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  const double u = c * (p.x - centre.x) + s * (p.y - centre.y), v = -s * (p.x - centre.x) + c * (p.y - centre.y);
  return std::fabs(u) <= half.x + grow && std::fabs(v) <= half.y + grow && p.z >= -grow && p.z <= top + grow;
}

void check_solid(Vec2 centre, Vec2 half, double rotation, double top, double r) {
  TriangleMesh m;
  add_box(m, centre, half, rotation, 0.0, top);
  VoxelizeConfig config;
  config.resolution_m = r;
  const VoxelGrid g = voxelize(m, config);
  const double half_diagonal = 0.5 * r * std::sqrt(3.0);
  std::size_t inside = 0, occupied = 0;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec3 p{g.origin.x + (i + 0.5) * r, g.origin.y + (j + 0.5) * r, g.origin.z + (k + 0.5) * r};
        const bool occ = g.occupied(i, j, k);
        occupied += occ;
        if (in_box(p, centre, half, rotation, top, 0.0)) {
          ++inside;
          REQUIRE(occ);  // the interior is filled
        }
        if (occ) REQUIRE(in_box(p, centre, half, rotation, top, half_diagonal + 1e-9));  // nothing far outside
      }
  // The occupied volume lies between the box's and the box grown by the voxel's half-diagonal.
  const double volume = occupied * r * r * r;
  CHECK(volume >= 4 * half.x * half.y * top * (1 - 1e-9));
  CHECK(volume <= 4 * (half.x + half_diagonal) * (half.y + half_diagonal) * (top + 2 * half_diagonal));
  CHECK(occupied == g.occupied());
}

}  // namespace

TEST_CASE("a box voxelizes to a solid within the resolution's bounds", "[voxels]") {
  for (double r : {0.5, 1.0, 2.0}) {
    INFO("resolution " << r);
    check_solid({10.3, 7.7}, {4.0, 6.0}, 0.0, 12.0, r);
  }
}

TEST_CASE("a rotated box voxelizes to a solid within the resolution's bounds", "[voxels]") {
  for (double r : {0.5, 1.0, 2.0}) {
    INFO("resolution " << r);
    check_solid({20.0, 15.0}, {5.0, 3.0}, M_PI / 5, 9.5, r);
  }
}

TEST_CASE("a floorless building is filled down to the ground", "[voxels]") {
  // The box without its two bottom triangles: an open mesh, as in many city models.
  TriangleMesh m;
  add_box(m, {5, 5}, {3, 3}, 0.0, 0.0, 10.0);
  m.triangles.erase(m.triangles.begin(), m.triangles.begin() + 2);
  VoxelizeConfig config;
  const VoxelGrid g = voxelize(m, config);
  CHECK(g.occupied(5 - static_cast<int>(g.origin.x), 5 - static_cast<int>(g.origin.y), 2));
  CHECK(g.occupied(5 - static_cast<int>(g.origin.x), 5 - static_cast<int>(g.origin.y), 8));
}

TEST_CASE("the octree holds exactly the voxels, and the voxelizer refuses grids over its limit", "[voxels]") {
  TriangleMesh m;
  add_box(m, {3.2, 4.1}, {2.5, 1.5}, 0.3, 0.0, 7.3);
  add_box(m, {12.0, 4.0}, {1.0, 1.0}, 0.0, 2.0, 20.0);
  VoxelizeConfig config;
  config.resolution_m = 0.5;
  const VoxelGrid g = voxelize(m, config);
  const auto tree = build_octree(g);
  double volume = 0.0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    if (tree->isNodeOccupied(*it)) volume += std::pow(it.getSize(), 3);
  CHECK(volume == Approx(g.occupied() * 0.125));
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const auto* node = tree->search(g.origin.x + (i + 0.5) * 0.5, g.origin.y + (j + 0.5) * 0.5, g.origin.z + (k + 0.5) * 0.5);
        REQUIRE((node != nullptr && tree->isNodeOccupied(node)) == g.occupied(i, j, k));
      }
  config.max_memory_bytes = 1000;
  CHECK_THROWS_WITH(voxelize(m, config), Catch::Contains("cells, about") && Catch::Contains("more than the memory limit"));
}

TEST_CASE("FCL finds a segment through a building and clears one beside it", "[voxels][collision]") {
  TriangleMesh m;
  add_box(m, {0, 0}, {10, 10}, 0.0, 0.0, 50.0);  // [-10, 10]^2 x [0, 50]
  VoxelizeConfig config;
  const auto tree = build_octree(voxelize(m, config));
  const OctreeCollision collision(tree, {0, 0, 0});
  const MeshDistance exact(m);
  // Both ways of asking: FCL alone, and through the voxel index.
  for (auto hits : {&OctreeCollision::fcl_capsule_hits, &OctreeCollision::capsule_hits}) {
    auto hit = [&](Vec3 a, Vec3 b) { return (collision.*hits)(a, b, 1.5); };
    // Straight through the building.
    CHECK(hit({-30, 0, 25}, {30, 0, 25}));
    // Beside it, 4 m from the wall: free with a 1.5 m capsule (voxels add at most one voxel).
    CHECK_FALSE(hit({-30, 14, 25}, {30, 14, 25}));
    // Beside it, 1 m from the wall: the 1.5 m capsule touches, though the segment stays outside.
    CHECK(hit({-30, 11, 25}, {30, 11, 25}));
    // Over the roof, and a climb next to the wall.
    CHECK_FALSE(hit({-30, 0, 55}, {30, 0, 55}));
    CHECK(hit({-30, 0, 51}, {30, 0, 51}));
    CHECK_FALSE(hit({14, 0, 1}, {14, 0, 120}));
    CHECK(hit({11, 0, 1}, {11, 0, 120}));
    // A hover (zero length) beside the wall and inside the building.
    CHECK_FALSE(hit({13, 0, 20}, {13, 0, 20}));
    CHECK(hit({0, 0, 20}, {0, 0, 20}));
    // Far longer than any city.
    CHECK(hit({-1e6, 0, 25}, {1e6, 0, 25}));
    CHECK_FALSE(hit({-1e6, 40, 25}, {1e6, 40, 25}));
  }
  CHECK(exact.segment_distance({-30, 0, 25}, {30, 0, 25}, 100) == 0.0);
  CHECK(exact.segment_distance({-30, 14, 25}, {30, 14, 25}, 100) == Approx(4.0));
  CHECK(exact.top_at(0, 0) == Approx(50.0));
  CHECK_FALSE(exact.top_at(30, 30).has_value());
}

// The distance query opens only the tree's nodes that may hold a nearer triangle: it must still be
// the least over every triangle, to the bit (each triangle asked alone is the brute force).
TEST_CASE("the distance to the triangles is the least over every triangle, to the bit", "[voxels][collision]") {
  CityConfig city;
  city.blocks = 2;
  const TriangleMesh m = generate_city(city);
  const MeshDistance whole(m);
  std::vector<std::unique_ptr<MeshDistance>> each;
  for (std::size_t k = 0; k < m.triangles.size(); ++k) {
    TriangleMesh one;
    one.vertices = m.vertices;
    one.add_triangle(m.triangles[k], 0);
    each.push_back(std::make_unique<MeshDistance>(one));
  }
  const double extent_m = 2 * (city.block_m + city.street_m);
  Rng rng(5);
  int clear = 0, touching = 0, capped = 0;
  for (double length : {0.0, 4.0, 30.0, 200.0})
    for (int k = 0; k < 150; ++k) {
      const Vec3 a{(rng.uniform() * 1.6 - 0.3) * extent_m, (rng.uniform() * 1.6 - 0.3) * extent_m, rng.uniform() * 120 - 10};
      const double heading = 2 * M_PI * rng.uniform(), climb = (rng.uniform() - 0.5) * M_PI;
      const Vec3 b{a.x + length * std::cos(climb) * std::cos(heading), a.y + length * std::cos(climb) * std::sin(heading),
                   a.z + length * std::sin(climb)};
      const double cutoff = k % 2 ? 100.0 : 8.0;
      double brute = cutoff;
      for (const auto& d : each) brute = std::min(brute, d->segment_distance(a, b, cutoff));
      INFO("segment (" << a.x << ", " << a.y << ", " << a.z << ") - (" << b.x << ", " << b.y << ", " << b.z << "), cutoff " << cutoff);
      REQUIRE(whole.segment_distance(a, b, cutoff) == brute);
      (brute == 0.0 ? touching : brute == cutoff ? capped : clear) += 1;
    }
  // The cases are all there: through a wall, clear of every wall, and nothing within the cutoff.
  CHECK(touching > 20);
  CHECK(clear > 100);
  CHECK(capped > 20);
}

TEST_CASE("the voxel index holds exactly the voxels FCL can touch", "[voxels][collision]") {
  TriangleMesh m;
  add_box(m, {3.2, 4.1}, {2.5, 1.5}, 0.3, 0.0, 7.3);
  add_box(m, {12.0, 4.0}, {1.0, 1.0}, 0.0, 2.0, 20.0);  // floats above the ground
  add_box(m, {-6.0, -2.0}, {4.0, 4.0}, 0.0, 0.0, 16.0);  // solid enough for pruned cubes
  VoxelizeConfig config;
  config.resolution_m = 0.5;
  const VoxelGrid g = voxelize(m, config);
  const auto tree = build_octree(g);
  const VoxelColumns columns(*tree);
  // Every voxel of the grid and a margin around it, by its centre.
  for (int k = -2; k < g.nz + 2; ++k)
    for (int j = -2; j < g.ny + 2; ++j)
      for (int i = -2; i < g.nx + 2; ++i) {
        const Vec3 c{g.origin.x + (i + 0.5) * 0.5, g.origin.y + (j + 0.5) * 0.5, g.origin.z + (k + 0.5) * 0.5};
        const bool in_grid = i >= 0 && j >= 0 && k >= 0 && i < g.nx && j < g.ny && k < g.nz;
        REQUIRE(columns.occupied_at(c) == (in_grid && g.occupied(i, j, k)));
      }
  // Boxes against a brute-force scan of the voxels they meet (closed: a shared face counts).
  Rng rng(3);
  int met = 0;
  for (int n = 0; n < 3000; ++n) {
    auto coordinate = [&](double lo, double span) { return lo + 0.5 * std::floor(rng.uniform() * span * 2 * 4) / 4; };
    Vec3 lo{coordinate(g.origin.x - 1, g.nx * 0.5 + 2), coordinate(g.origin.y - 1, g.ny * 0.5 + 2), coordinate(g.origin.z - 1, g.nz * 0.5 + 2)};
    const Vec3 hi{lo.x + 0.5 * std::floor(rng.uniform() * 8) / 4, lo.y + 0.5 * std::floor(rng.uniform() * 8) / 4, lo.z + 0.5 * std::floor(rng.uniform() * 8) / 4};
    bool expected = false;
    for (int k = 0; k < g.nz && !expected; ++k)
      for (int j = 0; j < g.ny && !expected; ++j)
        for (int i = 0; i < g.nx && !expected; ++i) {
          const double x0 = g.origin.x + i * 0.5, y0 = g.origin.y + j * 0.5, z0 = g.origin.z + k * 0.5;
          expected = g.occupied(i, j, k) && x0 <= hi.x && x0 + 0.5 >= lo.x && y0 <= hi.y && y0 + 0.5 >= lo.y && z0 <= hi.z && z0 + 0.5 >= lo.z;
        }
    met += expected;
    INFO("box (" << lo.x << ", " << lo.y << ", " << lo.z << ") - (" << hi.x << ", " << hi.y << ", " << hi.z << ")");
    REQUIRE(columns.any_occupied(lo, hi) == expected);
  }
  CHECK(met > 300);
  CHECK(met < 2700);
}

TEST_CASE("capsule checks through the voxel index give FCL's answer", "[voxels][collision]") {
  // 0.7 m: voxel faces that are not whole numbers, as FCL's halved boxes and the index's keys compute them.
  const double resolution_m = GENERATE(1.0, 0.7);
  INFO("resolution " << resolution_m);
  CityConfig city;
  city.blocks = 3;
  const TriangleMesh m = generate_city(city);
  VoxelizeConfig config;
  config.resolution_m = resolution_m;
  const auto tree = build_octree(voxelize(m, config));
  const Vec3 offset{-40.0, 25.0, 0.0};  // a tree frame that is not the planning frame
  const OctreeCollision collision(tree, offset);
  const double tile_m = 3 * (city.block_m + city.street_m);
  Rng rng(11);
  int hits = 0, n = 0;
  std::uint64_t index_fcl_queries = 0;
  for (double length : {0.0, 3.0, 12.0, 60.0, 250.0})
    for (int k = 0; k < 1500; ++k, ++n) {
      const Vec3 a{offset.x + rng.uniform() * tile_m, offset.y + rng.uniform() * tile_m, rng.uniform() * 130};
      // Level, slanted and vertical segments.
      const double heading = 2 * M_PI * rng.uniform(), climb = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 0.3 : M_PI / 2) * (rng.uniform() - 0.5) * 2;
      const Vec3 b{a.x + length * std::cos(climb) * std::cos(heading), a.y + length * std::cos(climb) * std::sin(heading),
                   a.z + length * std::sin(climb)};
      const double radius = 0.5 + 2.5 * rng.uniform();
      const bool expected = collision.fcl_capsule_hits(a, b, radius);
      hits += expected;
      INFO("segment (" << a.x << ", " << a.y << ", " << a.z << ") - (" << b.x << ", " << b.y << ", " << b.z << "), radius " << radius);
      const std::uint64_t before = collision.fcl_queries();
      REQUIRE(collision.capsule_hits(a, b, radius) == expected);
      index_fcl_queries += collision.fcl_queries() - before;
    }
  CHECK(hits > n / 10);
  CHECK(hits < n * 9 / 10);
  // FCL still decides some pieces (near a wall), but the index settles most checks.
  CHECK(index_fcl_queries > 0);
  CHECK(index_fcl_queries < static_cast<std::uint64_t>(n) / 3);
}

TEST_CASE("an empty octree is never handed to FCL", "[voxels][collision]") {
  const OctreeCollision fcl(std::make_shared<octomap::OcTree>(1.0), {0, 0, 0});
  CHECK_FALSE(fcl.capsule_hits({0, 0, 0}, {10, 0, 0}, 1.0));
  CHECK_FALSE(fcl.fcl_capsule_hits({0, 0, 0}, {10, 0, 0}, 1.0));
  CHECK(VoxelColumns(octomap::OcTree(1.0)).intervals() == 0);
}
