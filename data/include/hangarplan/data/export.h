#pragma once
// hangarplan's export formats by name, and writing a plan in one of them, every file atomically
// (a folder of flights as a whole).

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/plan_document.h"

namespace hp {

enum class ExportFormat { geojson, kml, qgc, wpl, csv, svg, gltf, glb, f3548, html };

// geojson, kml, qgc, wpl, csv, svg, gltf, glb, f3548.
std::optional<ExportFormat> parse_export_format(const std::string& name);

// What one export wrote.
struct ExportResult {
  std::vector<std::string> paths;  // files, or the folder of flights
  std::size_t flights = 0;         // qgc and wpl: files in the folder
};

// Whether the format puts the plan on the earth (latitudes and longitudes): then the plan needs an
// origin, its own or one given for it.
bool places_on_earth(ExportFormat format);

// output: a file, or a folder for qgc and wpl. given_origin: where a plan without an origin is
// (export --origin). Throws OutputError when it cannot be written, and InputError naming
// world.origin for a format that places the plan on the earth when there is no origin, or naming
// world.origin.alt_m (or --origin) when it needs heights above the sea that nobody gave.
ExportResult write_export(const PlanDoc& plan, ExportFormat format, const std::string& output, const std::optional<GeoOrigin>& given_origin = {});

// A folder of files, replaced as a whole: written beside it, then swapped in.
void write_folder_atomically(const std::string& folder, const std::vector<ExportFile>& files);

}  // namespace hp
