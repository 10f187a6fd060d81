#include "hangarplan/geometry/mesh_classes.h"

#include <algorithm>
#include <cctype>

namespace hp {
namespace {

bool glob(const char* p, const char* s) {
  for (; *p; ++p, ++s) {
    if (*p == '*') {
      for (const char* rest = s;; ++rest) {
        if (glob(p + 1, rest)) return true;
        if (!*rest) return false;
      }
    }
    if (!*s || std::tolower(static_cast<unsigned char>(*p)) != std::tolower(static_cast<unsigned char>(*s))) return false;
  }
  return !*s;
}

bool any_matches(const std::vector<std::string>& patterns, const std::string& name) {
  for (const std::string& p : patterns)
    if (class_matches(p, name)) return true;
  return false;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

bool class_matches(const std::string& pattern, const std::string& class_name) {
  if (glob(pattern.c_str(), class_name.c_str())) return true;
  for (std::size_t start = 0; start <= class_name.size();) {
    const std::size_t end = std::min(class_name.find('/', start), class_name.size());
    if (end - start < class_name.size() && glob(pattern.c_str(), class_name.substr(start, end - start).c_str())) return true;
    start = end + 1;
  }
  return false;
}

const std::vector<std::string>& default_ground_classes() {
  static const std::vector<std::string> names{"TINRelief", "LandUse",  "Road",    "Railway", "TransportSquare", "TransportationSquare",
                                              "WaterBody", "Waterway", "Terrain", "Ground",  "Water"};
  return names;
}

SelectedMesh select_classes(const TriangleMesh& mesh, const ClassSelection& selection) {
  const std::vector<std::string>& ground = selection.ground ? *selection.ground : default_ground_classes();
  SelectedMesh out;
  // The verdict per class of the input: 0 left out, 1 obstacle, 2 ground.
  const std::size_t classes = std::max<std::size_t>(1, mesh.class_names.size());
  std::vector<int> kind(classes, 0);
  std::vector<std::uint16_t> solid_class(classes, 0);
  for (std::size_t c = 0; c < classes; ++c) {
    const std::string name = mesh.class_names.empty() ? "" : mesh.class_names[c];
    kind[c] = any_matches(ground, name) ? 2 : selection.obstacles.empty() || any_matches(selection.obstacles, name) ? 1 : 0;
    if (kind[c] == 0) continue;
    solid_class[c] = out.solid.class_index(name);
    out.ground_class.resize(out.solid.class_names.size(), false);
    out.water_class.resize(out.solid.class_names.size(), false);
    out.ground_class[solid_class[c]] = kind[c] == 2;
    out.water_class[solid_class[c]] = kind[c] == 2 && lower(name).find("water") != std::string::npos;
  }
  const std::vector<std::string> none;
  for (const auto& [key, list] : {std::pair{"world.ground", selection.ground ? &*selection.ground : &none}, std::pair{"world.obstacles", &selection.obstacles}})
    for (std::size_t k = 0; k < list->size(); ++k) {
      bool used = false;
      for (const std::string& name : mesh.class_names) used = used || class_matches((*list)[k], name);
      if (!used) out.unmatched.push_back(std::string(key) + "[" + std::to_string(k) + "]: \"" + (*list)[k] + "\"");
    }
  if (std::find(kind.begin(), kind.end(), 0) == kind.end()) {  // all kept: the mesh as it is
    out.whole = true;
    out.solid.vertices = mesh.vertices;
    out.solid.triangles = mesh.triangles;
    out.solid.triangle_class = mesh.triangle_class;
    if (out.solid.triangle_class.empty()) out.solid.triangle_class.assign(mesh.triangles.size(), 0);
    for (std::uint16_t c : out.solid.triangle_class) (kind[c] == 2 ? out.ground_triangles : out.obstacle_triangles) += 1;
    return out;
  }
  // Only the vertices a kept triangle uses.
  std::vector<std::uint32_t> index(mesh.vertices.size(), UINT32_MAX);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::size_t c = mesh.triangle_class.empty() ? 0 : mesh.triangle_class[t];
    if (kind[c] == 0) {
      ++out.ignored_triangles;
      continue;
    }
    (kind[c] == 2 ? out.ground_triangles : out.obstacle_triangles) += 1;
    std::array<std::uint32_t, 3> tri{};
    for (int i = 0; i < 3; ++i) {
      std::uint32_t& v = index[mesh.triangles[t][i]];
      if (v == UINT32_MAX) {
        v = static_cast<std::uint32_t>(out.solid.vertices.size());
        out.solid.vertices.push_back(mesh.vertices[mesh.triangles[t][i]]);
      }
      tri[i] = v;
    }
    out.solid.add_triangle(tri, solid_class[c]);
  }
  return out;
}

}  // namespace hp
