#include <catch2/catch.hpp>

#include <octomap/OcTree.h>

#include <cmath>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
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
  const OctreeCollision fcl(tree, {0, 0, 0});
  const MeshDistance exact(m);
  // Straight through the building.
  CHECK(fcl.capsule_hits({-30, 0, 25}, {30, 0, 25}, 1.5));
  CHECK(exact.segment_distance({-30, 0, 25}, {30, 0, 25}, 100) == 0.0);
  // Beside it, 4 m from the wall: free with a 1.5 m capsule (voxels add at most one voxel).
  CHECK_FALSE(fcl.capsule_hits({-30, 14, 25}, {30, 14, 25}, 1.5));
  CHECK(exact.segment_distance({-30, 14, 25}, {30, 14, 25}, 100) == Approx(4.0));
  // Beside it, 1 m from the wall: the 1.5 m capsule touches.
  CHECK(fcl.capsule_hits({-30, 11, 25}, {30, 11, 25}, 1.5));
  // Over the roof, and a climb next to the wall.
  CHECK_FALSE(fcl.capsule_hits({-30, 0, 55}, {30, 0, 55}, 1.5));
  CHECK(fcl.capsule_hits({-30, 0, 51}, {30, 0, 51}, 1.5));
  CHECK_FALSE(fcl.capsule_hits({14, 0, 1}, {14, 0, 120}, 1.5));
  CHECK(exact.top_at(0, 0) == Approx(50.0));
  CHECK_FALSE(exact.top_at(30, 30).has_value());
}

TEST_CASE("an empty octree is never handed to FCL", "[voxels][collision]") {
  const OctreeCollision fcl(std::make_shared<octomap::OcTree>(1.0), {0, 0, 0});
  CHECK_FALSE(fcl.capsule_hits({0, 0, 0}, {10, 0, 0}, 1.0));
}
