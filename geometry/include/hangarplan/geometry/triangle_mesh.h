#pragma once
// A triangle soup in the planning frame (x east, y north, z up, metres), in double precision, with a
// class per triangle (what it is: "Building/RoofSurface", "TINRelief", an OBJ material, an STL file's
// name), by which the world tells obstacles from the ground (mesh_classes.h).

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
  void merge(const Box3& b) {
    if (!b.empty()) add(b.min), add(b.max);
  }
};

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  // Per triangle, an index into class_names; empty: no triangle has a class (each has the class "").
  std::vector<std::string> class_names;
  std::vector<std::uint16_t> triangle_class;

  Box3 bounds() const;
  const std::string& class_of(std::size_t triangle) const;
  // What the mesh takes of the heap (its arrays, not the class names).
  std::size_t bytes() const {
    return vertices.capacity() * sizeof(Vec3) + triangles.capacity() * sizeof(triangles[0]) + triangle_class.capacity() * sizeof(std::uint16_t);
  }
  // The index of a class name, added if new; throws std::length_error past 65535 classes.
  std::uint16_t class_index(const std::string& name);
  // Appends a triangle of the given class.
  void add_triangle(std::array<std::uint32_t, 3> t, std::uint16_t cls);
  std::array<Vec3, 3> triangle(std::size_t k) const {
    const auto& t = triangles[k];
    return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
  // Appends another mesh (indices shifted, classes merged by name).
  void append(const TriangleMesh& other);
};

// Twice the triangle's area.
double doubled_area(Vec3 a, Vec3 b, Vec3 c);

// Writes a binary STL (float32, so keep coordinates small) under a temporary name, then renames it;
// returns false on an I/O error, leaving nothing behind.
bool write_binary_stl(const TriangleMesh& mesh, const std::string& path);

}  // namespace hp
