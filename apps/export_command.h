#pragma once
// hangarplan export PLAN.json --format F -o OUT: the plan in the formats that ground stations, GIS
// tools and 3-D viewers read. Reads only plan.json (and, for pictures of mesh worlds, the meshes it
// names); refuses plans with unverified legs; writes atomically.

#include <optional>
#include <ostream>
#include <string>

#include "hangarplan/geometry/georef.h"

namespace hp {

struct ExportOptions {
  std::string plan;
  std::string format;  // geojson, kml, qgc, wpl, csv, svg, gltf, glb
  std::string output;  // a file, or a folder for qgc and wpl
  std::optional<std::string> origin;  // --origin LAT,LON[,ALT_M]: where a plan without an origin is
};

// --origin's LAT,LON[,ALT_M]; throws InputError naming --origin.
GeoOrigin parse_origin(const std::string& text);

int run_export_command(const ExportOptions& options, std::ostream& out);

}  // namespace hp
