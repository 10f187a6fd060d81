#include "export/export_command.h"

#include <filesystem>

#include <unistd.h>

#include "atomic_file.h"
#include "export/exporters.h"
#include "input_error.h"

namespace hp {
namespace {

// A folder of files, replaced as a whole: written beside it, then swapped in.
void write_folder_atomically(const std::string& folder, const std::vector<ExportFile>& files) {
  namespace fs = std::filesystem;
  const fs::path target(folder);
  const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
  const fs::path old = target.string() + ".old" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) throw InputError(folder, "", "cannot create the output folder: " + ec.message());
  try {
    for (const ExportFile& f : files) write_file_atomically((tmp / f.name).string(), f.content);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  if (fs::exists(target)) {
    if (!fs::is_directory(target)) {
      fs::remove_all(tmp, ec);
      throw InputError(folder, "", "exists and is not a folder");
    }
    fs::rename(target, old, ec);
  }
  fs::rename(tmp, target, ec);
  if (ec) throw InputError(folder, "", "cannot write: " + ec.message());
  fs::remove_all(old, ec);
}

}  // namespace

int run_export_command(const ExportOptions& o, std::ostream& out) {
  const std::string& f = o.format;
  if (f != "geojson" && f != "kml" && f != "qgc" && f != "wpl" && f != "csv" && f != "svg" && f != "gltf" && f != "glb")
    throw InputError("--format", f, "expected geojson, kml, qgc, wpl, csv, svg, gltf or glb");
  if (o.output.empty()) throw InputError("-o", "", "an output path is needed");
  const PlanDoc plan = read_plan(o.plan);
  const Georef geo(plan.origin);
  if (!plan.origin.given)
    out << "note: the plan has no WGS84 origin; using the default " << plan.origin.lat << ", " << plan.origin.lon << "\n";
  if (f == "geojson") write_file_atomically(o.output, export_geojson(plan, geo));
  if (f == "kml") write_file_atomically(o.output, export_kml(plan, geo));
  if (f == "csv") write_file_atomically(o.output, export_csv(plan, geo));
  if (f == "qgc" || f == "wpl") {
    const auto files = f == "qgc" ? export_qgc(plan, geo) : export_wpl(plan, geo);
    write_folder_atomically(o.output, files);
    out << "wrote " << files.size() << " flights into " << o.output << "\n";
    return 0;
  }
  if (f == "svg") {
    const SvgPictures pictures = export_svg(plan);
    write_file_atomically(o.output, pictures.map);
    if (!pictures.soc.empty()) {
      const std::filesystem::path p(o.output);
      const std::string soc = (p.parent_path() / (p.stem().string() + "-soc.svg")).string();
      write_file_atomically(soc, pictures.soc);
      out << "wrote " << soc << "\n";
    }
  }
  if (f == "gltf" || f == "glb") export_gltf(plan, o.output, f == "glb");
  out << "wrote " << o.output << "\n";
  return 0;
}

}  // namespace hp
