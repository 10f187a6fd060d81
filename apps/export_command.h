#pragma once
// hangarplan export PLAN.json --format F -o OUT: the plan in the formats that ground stations, GIS
// tools and 3-D viewers read. Reads only plan.json (and, for pictures of mesh worlds, the meshes it
// names); refuses plans with unverified legs; writes atomically.

#include <ostream>
#include <string>

namespace hp {

struct ExportOptions {
  std::string plan;
  std::string format;  // geojson, kml, qgc, wpl, csv, svg, gltf, glb
  std::string output;  // a file, or a folder for qgc and wpl
};

int run_export_command(const ExportOptions& options, std::ostream& out);

}  // namespace hp
