#pragma once
// A procedural city for the built-in demo: a street grid of blocks, each with a few box buildings
// (some rotated) of heights from low houses to towers above the 120 m ceiling, and open lots.
// Closed boxes with outward normals, so the solid voxelizer sees real solids.

#include <cstdint>

#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

struct CityConfig {
  std::uint64_t seed = 7;
  int blocks = 8;          // blocks per side
  double block_m = 70.0;   // block side
  double street_m = 20.0;  // street width; street centre lines at multiples of block_m + street_m
  double open_lot_share = 0.15;
};

// Blocks span [k * pitch + street / 2, (k + 1) * pitch - street / 2] with pitch = block + street, so
// the tile is [0, blocks * pitch] on both axes and every street crossing is free ground.
TriangleMesh generate_city(const CityConfig& config);

// A closed box: footprint centre, half sizes, rotation about z (radians), from z = 0 to height.
void add_box(TriangleMesh& mesh, Vec2 centre, Vec2 half, double rotation_rad, double base_m, double top_m);

}  // namespace hp
