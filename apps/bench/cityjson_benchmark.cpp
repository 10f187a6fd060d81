#include "cityjson_benchmark.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "bench_support.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/mesh_import.h"
#include "planner_benchmark.h"

namespace hp {
namespace {

// Adds k to every vertex index below a geometry's boundaries.
void shift_indices(nlohmann::json& b, std::int64_t k) {
  if (b.is_array())
    for (auto& x : b) shift_indices(x, k);
  else if (b.is_number_integer())
    b = b.get<std::int64_t>() + k;
}

// tiles copies of a CityJSON 1.1/2.0 file side by side (in rows), ids suffixed, as one file.
std::string tiled(const std::string& text, int tiles, const std::string& file) {
  const nlohmann::json doc = nlohmann::json::parse(text);
  if (!doc.contains("transform")) throw InputError(file, "transform", "--tiles needs a CityJSON file with a transform (1.1 or 2.0)");
  const auto& vertices = doc.at("vertices");
  double span[2] = {0.0, 0.0};
  for (int axis = 0; axis < 2; ++axis) {
    std::int64_t lo = INT64_MAX, hi = INT64_MIN;
    for (const auto& v : vertices) lo = std::min(lo, v[axis].get<std::int64_t>()), hi = std::max(hi, v[axis].get<std::int64_t>());
    span[axis] = static_cast<double>(hi - lo) * 1.05;
  }
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles))));
  nlohmann::json out = doc;
  out["CityObjects"] = nlohmann::json::object();
  out["vertices"] = nlohmann::json::array();
  for (int t = 0; t < tiles; ++t) {
    const auto base = static_cast<std::int64_t>(out["vertices"].size());
    const auto dx = static_cast<std::int64_t>(span[0] * (t % per_row)), dy = static_cast<std::int64_t>(span[1] * (t / per_row));
    for (const auto& v : vertices) out["vertices"].push_back({v[0].get<std::int64_t>() + dx, v[1].get<std::int64_t>() + dy, v[2]});
    for (const auto& [id, object] : doc.at("CityObjects").items()) {
      nlohmann::json copy = object;
      if (copy.contains("geometry"))
        for (auto& g : copy["geometry"]) shift_indices(g["boundaries"], base);
      for (const char* link : {"parents", "children"})
        if (copy.contains(link))
          for (auto& x : copy[link]) x = x.get<std::string>() + "-" + std::to_string(t);
      out["CityObjects"][id + "-" + std::to_string(t)] = std::move(copy);
    }
  }
  return out.dump();
}

nlohmann::ordered_json time_import(const std::string& path, int repeats) {
  std::vector<double> seconds;
  std::size_t triangles = 0;
  for (int r = 0; r < repeats; ++r) {
    MeshImportConfig config;
    config.sources = {path};
    config.offset_m = {1.0, 0.0, 0.0};  // an offset: no CRS the file declares applies, the import alone is timed
    const double t0 = now_s();
    triangles = import_meshes(config).report.triangles;
    seconds.push_back(now_s() - t0);
  }
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  return {{"file", path},           {"file_mb", mb}, {"triangles", triangles}, {"import_s_median", median(seconds)},
          {"import_s", seconds},    {"mb_per_s", mb / median(seconds)}, {"peak_rss_mb_so_far", peak_rss_mb()}};
}

}  // namespace

int run_cityjson_benchmark(const std::string& file, int tiles, int repeats, std::ostream& out) {
  nlohmann::ordered_json doc;
  doc["as_it_is"] = time_import(file, repeats);
  if (tiles > 1) {
    std::string text;
    read_file(file, text);
    const std::string big = (std::filesystem::temp_directory_path() / "hangarplan-bench-tiled.city.json").string();
    write_file_atomically(big, tiled(text, tiles, file));
    doc["tiled"] = time_import(big, repeats);
    doc["tiled"]["tiles"] = tiles;
    std::filesystem::remove(big);
  }
  out << doc.dump(1) << "\n";
  return 0;
}

}  // namespace hp
