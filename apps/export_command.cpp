#include "export_command.h"

#include <cmath>
#include <optional>
#include <vector>

#include "hangarplan/data/export.h"
#include "hangarplan/data/plan_reader.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "store_command.h"

namespace hp {

GeoOrigin parse_origin(const std::string& text) {
  std::vector<double> v;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(x)) throw InputError("--origin", text, "expected LAT,LON or LAT,LON,ALT_M in degrees and metres");
    v.push_back(x);
    at = comma + 1;
  }
  if (v.size() < 2 || v.size() > 3) throw InputError("--origin", text, "expected LAT,LON or LAT,LON,ALT_M in degrees and metres");
  if (v[0] < -90.0 || v[0] > 90.0) throw InputError("--origin", text, "the latitude must be within -90 to 90 degrees (latitude first, then longitude)");
  if (v[1] < -180.0 || v[1] > 180.0) throw InputError("--origin", text, "the longitude must be within -180 to 180 degrees");
  if (v.size() == 3 && std::fabs(v[2]) > 10000.0) throw InputError("--origin", text, "ALT_M is the height above mean sea level of the frame's z = 0, in metres: within 10 km");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0, v.size() == 3};
}

int run_export_command(const ExportOptions& o, std::ostream& out) {
  const auto format = parse_export_format(o.format);
  if (!format && o.format != "plan") throw InputError("--format", o.format, "expected plan, geojson, kml, qgc, wpl, csv, svg, gltf, glb, f3548 or html");
  if (o.output.empty()) throw InputError("-o", "", "an output path is needed");
  const PlanDoc plan = read_plan_or_store(o.plan);
  if (!format) {
    write_file_atomically(o.output, plan_json(plan));
    out << "wrote " << o.output << "\n";
    return 0;
  }
  const ExportResult result = write_export(plan, *format, o.output, o.origin ? std::optional<GeoOrigin>(parse_origin(*o.origin)) : std::nullopt);
  if (result.flights > 0 || *format == ExportFormat::qgc || *format == ExportFormat::wpl) {
    out << "wrote " << result.flights << " flights into " << o.output << "\n";
    return 0;
  }
  for (std::size_t k = result.paths.size(); k-- > 0;) out << "wrote " << result.paths[k] << "\n";
  return 0;
}

}  // namespace hp
