#pragma once
// A planar polygon with holes in 3-D (a CityJSON surface: its outer ring, then its inner rings) as
// triangles: projected onto the plane of its Newell normal and triangulated there by CGAL's
// constrained Delaunay triangulation, keeping the faces inside the outer ring and outside every hole.

#include <array>
#include <cstdint>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

// rings[0] is the outer ring, the others holes; no ring repeats its first vertex at the end. Returns
// triangles as indices into the rings' vertices taken in order (ring 0's first, then ring 1's, ...);
// nothing for a degenerate polygon (no area, or fewer than 3 vertices).
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(const std::vector<std::vector<Vec3>>& rings);

}  // namespace hp
