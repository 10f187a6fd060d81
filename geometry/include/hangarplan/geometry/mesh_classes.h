#pragma once
// Which triangles of a city model are obstacles and which are the ground (world.obstacles and
// world.ground): each a list of class names, matched without regard to case against a triangle's
// whole class or any of its '/'-separated parts ("Building" matches "Building/RoofSurface"), with
// '*' standing for any run of characters. The ground is not an obstacle to the layers: it is the
// surface they are measured from and the pads stand on; but no drone may fly into it either, so the
// solid mesh (what FCL and CGAL check against) holds both. A triangle of neither is left out.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

struct ClassSelection {
  std::vector<std::string> obstacles;  // empty: every class that is not ground
  std::optional<std::vector<std::string>> ground;  // none: default_ground_classes(); empty: no ground
};

// CityJSON's terrain, land use, transport and water, and the usual names of such classes in other
// formats (3dfier's OBJ materials "Terrain", "Road", "Water").
const std::vector<std::string>& default_ground_classes();

struct SelectedMesh {
  TriangleMesh solid;               // obstacles and ground, their classes kept
  std::vector<bool> ground_class;   // per class of solid
  std::vector<bool> water_class;    // per class of solid: ground whose name says water
  std::size_t obstacle_triangles = 0;
  std::size_t ground_triangles = 0;
  std::size_t ignored_triangles = 0;  // of neither selection
  std::vector<std::string> unmatched;  // "world.ground[1]: \"Terain\"" for a name no class matches
  bool whole = false;  // every class kept: solid is the mesh as it is, vertices no triangle uses too
};

SelectedMesh select_classes(const TriangleMesh& mesh, const ClassSelection& selection);

// Does the pattern (case-insensitive, '*' any run) match the class or one of its '/' parts?
bool class_matches(const std::string& pattern, const std::string& class_name);

}  // namespace hp
