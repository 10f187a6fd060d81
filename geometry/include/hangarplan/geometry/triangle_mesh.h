#pragma once
// A triangle soup in the planning frame (x east, y north, z up, metres), in double precision.

#include <array>
#include <string>
#include <cstdint>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace hp {

struct Box3 {
  Vec3 min{1e300, 1e300, 1e300};
  Vec3 max{-1e300, -1e300, -1e300};
  bool empty() const { return min.x > max.x; }
  void add(Vec3 p);
};

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  Box3 bounds() const;
  std::array<Vec3, 3> triangle(std::size_t k) const {
    const auto& t = triangles[k];
    return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
  // Appends another mesh (indices shifted).
  void append(const TriangleMesh& other);
};

// Twice the triangle's area.
double doubled_area(Vec3 a, Vec3 b, Vec3 c);

// Writes a binary STL (float32, so keep coordinates small); returns false on an I/O error.
bool write_binary_stl(const TriangleMesh& mesh, const std::string& path);

}  // namespace hp
