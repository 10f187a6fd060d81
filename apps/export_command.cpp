#include "export_command.h"

#include "hangarplan/data/export.h"
#include "hangarplan/geometry/georef.h"
#include "hangarplan/data/plan_reader.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "store_command.h"

namespace hp {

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
  if (!plan.origin && *format != ExportFormat::f3548) {  // (f3548 refuses such a plan)
    const GeoOrigin d = default_geo_origin();
    out << "note: the plan has no WGS84 origin; using the default " << d.lat << ", " << d.lon << "\n";
  }
  const ExportResult result = write_export(plan, *format, o.output);
  if (result.flights > 0 || *format == ExportFormat::qgc || *format == ExportFormat::wpl) {
    out << "wrote " << result.flights << " flights into " << o.output << "\n";
    return 0;
  }
  for (std::size_t k = result.paths.size(); k-- > 0;) out << "wrote " << result.paths[k] << "\n";
  return 0;
}

}  // namespace hp
