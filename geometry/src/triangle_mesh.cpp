#include "hangarplan/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace hp {

void Box3::add(Vec3 p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
}

Box3 TriangleMesh::bounds() const {
  Box3 b;
  for (const auto& t : triangles)
    for (std::uint32_t i : t) b.add(vertices[i]);
  return b;
}

const std::string& TriangleMesh::class_of(std::size_t triangle) const {
  static const std::string none;
  return triangle_class.empty() ? none : class_names[triangle_class[triangle]];
}

std::uint16_t TriangleMesh::class_index(const std::string& name) {
  const auto f = std::find(class_names.begin(), class_names.end(), name);
  if (f != class_names.end()) return static_cast<std::uint16_t>(f - class_names.begin());
  if (class_names.size() >= 65535) throw std::length_error("more than 65535 classes of triangles");
  class_names.push_back(name);
  return static_cast<std::uint16_t>(class_names.size() - 1);
}

void TriangleMesh::add_triangle(std::array<std::uint32_t, 3> t, std::uint16_t cls) {
  if (triangle_class.size() < triangles.size()) triangle_class.resize(triangles.size(), class_index(""));
  triangles.push_back(t);
  triangle_class.push_back(cls);
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  if (triangle_class.empty() && other.triangle_class.empty()) {
    for (auto t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return;
  }
  std::vector<std::uint16_t> map;
  for (const std::string& name : other.class_names) map.push_back(class_index(name));
  for (std::size_t k = 0; k < other.triangles.size(); ++k) {
    const auto t = other.triangles[k];
    add_triangle({t[0] + base, t[1] + base, t[2] + base}, other.triangle_class.empty() ? class_index("") : map[other.triangle_class[k]]);
  }
}

double doubled_area(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 u = b - a, v = c - a;
  const Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  return norm(n);
}

namespace {

bool write_stl_to(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  char header[80] = {};
  std::strncpy(header, "hangarplan", sizeof header);
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto [a, b, c] = mesh.triangle(k);
    const Vec3 u = b - a, v = c - a;
    Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    const double len = norm(n);
    if (len > 0) n = {n.x / len, n.y / len, n.z / len};
    const float values[12] = {float(n.x), float(n.y), float(n.z), float(a.x), float(a.y), float(a.z),
                              float(b.x), float(b.y), float(b.z), float(c.x), float(c.y), float(c.z)};
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  return static_cast<bool>(out);
}

}  // namespace

bool write_binary_stl(const TriangleMesh& mesh, const std::string& path) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  if (!write_stl_to(mesh, tmp)) {
    std::remove(tmp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::remove(tmp.c_str());
  return !ec;
}

}  // namespace hp
