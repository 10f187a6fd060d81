#include "hangarplan/data/export.h"

#include <filesystem>

#include <unistd.h>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"

namespace hp {

std::optional<ExportFormat> parse_export_format(const std::string& f) {
  if (f == "geojson") return ExportFormat::geojson;
  if (f == "kml") return ExportFormat::kml;
  if (f == "qgc") return ExportFormat::qgc;
  if (f == "wpl") return ExportFormat::wpl;
  if (f == "csv") return ExportFormat::csv;
  if (f == "svg") return ExportFormat::svg;
  if (f == "gltf") return ExportFormat::gltf;
  if (f == "glb") return ExportFormat::glb;
  if (f == "f3548") return ExportFormat::f3548;
  if (f == "html") return ExportFormat::html;
  return std::nullopt;
}

void write_folder_atomically(const std::string& output, const std::vector<ExportFile>& files) {
  namespace fs = std::filesystem;
  const std::string folder = prepare_output_folder(output);
  const fs::path target(folder);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  const fs::path old = target.string() + ".old" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw OutputError(folder, "cannot create the output folder: " + ec.message());
  try {
    for (const ExportFile& f : files) write_file_atomically((tmp / f.name).string(), f.content);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  if (fs::exists(target)) {
    fs::rename(target, old, ec);
    if (ec) {
      fs::remove_all(tmp, ec);
      throw OutputError(folder, "cannot replace the folder: " + ec.message());
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove_all(tmp, ec);
    fs::rename(old, target, ec);
    throw OutputError(folder, "cannot write: " + why);
  }
  fs::remove_all(old, ec);
}

bool places_on_earth(ExportFormat f) {
  switch (f) {
    case ExportFormat::geojson:
    case ExportFormat::kml:
    case ExportFormat::csv:
    case ExportFormat::qgc:
    case ExportFormat::wpl:
    case ExportFormat::f3548: return true;
    case ExportFormat::svg:
    case ExportFormat::gltf:
    case ExportFormat::glb:
    case ExportFormat::html: return false;
  }
  return false;
}

ExportResult write_export(const PlanDoc& plan, ExportFormat f, const std::string& output, const std::optional<GeoOrigin>& given_origin) {
  // One rule for every format that puts the plan on the earth: the plan's own origin, or the one the
  // user gives for a plan without one; never a made-up place.
  std::optional<GeoOrigin> origin = plan.origin;
  if (given_origin) {
    if (plan.origin)
      throw InputError("--origin", "", "the plan has an origin of its own (world.origin, " + std::to_string(plan.origin->lat) + ", " +
                                           std::to_string(plan.origin->lon) + "): --origin places only a plan without one");
    origin = given_origin;
  }
  if (!origin && places_on_earth(f))
    throw InputError(plan.file, "world.origin",
                     "the plan has no origin (its frame is a place of its own, as the paper's grid is), and this format puts it on the earth: "
                     "give export --origin LAT,LON[,ALT_M], or the scenario's world an origin and plan again");
  // Heights above mean sea level (QGC's and WPL's home, F3548's volumes) that nobody gave are not made up.
  if ((f == ExportFormat::f3548 || f == ExportFormat::qgc || f == ExportFormat::wpl) && origin && !origin->alt_known)
    throw InputError(given_origin ? "--origin" : plan.file, given_origin ? "" : "world.origin.alt_m",
                     std::string(f == ExportFormat::f3548 ? "F3548 volumes are in heights above the ellipsoid" : "the home position is in metres above mean sea level") +
                         ", and the plan does not know how high its frame is: " +
                         (given_origin ? std::string("give the height as --origin LAT,LON,ALT_M (the height above mean sea level of the frame's z = 0)")
                                       : std::string("give the scenario's world.origin an alt_m (the height above mean sea level of the frame's z = 0, the "
                                                     "ground under the model's origin for most city models) and plan again")));
  ExportResult result;
  const Georef geo(origin.value_or(GeoOrigin{}));
  switch (f) {
    case ExportFormat::geojson: write_file_atomically(output, export_geojson(plan, geo, Egm96Geoid())); break;
    case ExportFormat::kml: write_file_atomically(output, export_kml(plan, geo)); break;
    case ExportFormat::csv: write_file_atomically(output, export_csv(plan, geo)); break;
    case ExportFormat::qgc:
    case ExportFormat::wpl: {
      const auto files = f == ExportFormat::qgc ? export_qgc(plan, geo) : export_wpl(plan, geo);
      write_folder_atomically(output, files);
      result.flights = files.size();
      break;
    }
    case ExportFormat::svg: {
      const SvgPictures pictures = export_svg(plan);
      write_file_atomically(output, pictures.map);
      if (!pictures.soc.empty()) {
        const std::filesystem::path p(output);
        const std::string soc = (p.parent_path() / (p.stem().string() + "-soc.svg")).string();
        write_file_atomically(soc, pictures.soc);
        result.paths.push_back(soc);
      }
      break;
    }
    case ExportFormat::gltf:
    case ExportFormat::glb: export_gltf(plan, output, f == ExportFormat::glb); break;
    case ExportFormat::f3548: write_file_atomically(output, export_f3548(plan, geo, Egm96Geoid())); break;
    case ExportFormat::html: write_file_atomically(output, export_html(plan)); break;
  }
  result.paths.insert(result.paths.begin(), output);
  return result;
}

}  // namespace hp
