#pragma once
// Independent references for the mesh tests: a binary STL reader and brute-force distances from a
// segment to triangles (Ericson, Real-Time Collision Detection, 5.1.5 and 5.1.9), no CGAL, no FCL.

#include <array>
#include <string>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp::test {

using Tri = std::array<Vec3, 3>;

std::vector<Tri> read_binary_stl(const std::string& path);
double segment_triangle_distance(Vec3 p, Vec3 q, const Tri& t);
// The minimum over all triangles (those whose bounding box is farther than `cutoff` are skipped).
double segment_mesh_distance(Vec3 p, Vec3 q, const std::vector<Tri>& mesh, double cutoff);

}  // namespace hp::test
