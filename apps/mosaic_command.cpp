#include "mosaic_command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/mosaic.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {
namespace {

std::string city_data_folder(const MosaicOptions& options) {
  if (!options.data.empty()) return options.data;
  if (const char* d = std::getenv("HANGARPLAN_CITY_DATA"); d && *d) return d;
  return "../shared/data/cities";
}

TriangleMesh read_block(const std::vector<std::string>& files, Diagnostics& diagnostics) {
  for (const std::string& f : files)
    if (!std::filesystem::exists(f))
      throw InputError("--data", "", f + " is missing: the mosaic is made of the NYC tiles in the city data folder (give --data or set HANGARPLAN_CITY_DATA)");
  MeshImportConfig config;
  config.sources = files;
  try {
    return import_meshes(config, diagnostics).mesh;
  } catch (const MeshImportError& e) {
    throw InputError("--data", "", e.what());
  }
}

void write_stl(const TriangleMesh& mesh, const std::string& path) {
  if (!write_binary_stl(mesh, path)) throw OutputError(path, "cannot write the mosaic");
}

// Points on the streets (the cell borders, 2 m inside the city's edge), seeded.
class StreetPoints {
 public:
  StreetPoints(int cells, double cell_m, std::uint64_t seed) : cells_(cells), cell_m_(cell_m), side_(cells * cell_m), rng_(seed) {}
  Vec2 next() {
    const double line = std::clamp(static_cast<double>(rng_.below(static_cast<std::uint64_t>(cells_) + 1)) * cell_m_, 2.0, side_ - 2.0);
    const double along = std::round(2.0 + rng_.uniform() * (side_ - 4.0));
    return rng_.below(2) ? Vec2{line, along} : Vec2{along, line};
  }
  std::uint64_t below(std::uint64_t n) { return rng_.below(n); }
  double side_m() const { return side_; }

 private:
  int cells_;
  double cell_m_, side_;
  Rng rng_;
};

// The docks: distinct street points, at least 100 m apart.
std::vector<Vec2> dock_sites(StreetPoints& streets, int docks) {
  std::vector<Vec2> out;
  for (int tries = 0; static_cast<int>(out.size()) < docks; ++tries) {
    if (tries > 1000 * docks) throw InputError("--docks", "", "cannot place " + std::to_string(docks) + " docks 100 m apart on the streets");
    const Vec2 p = streets.next();
    if (std::all_of(out.begin(), out.end(), [&](Vec2 q) { return distance(p, q) >= 100.0; })) out.push_back(p);
  }
  return out;
}

// Missions with start and goal at least half the city's side apart: between the docks if there are
// any, else between street points each its own; released evenly over release_over_s (mission k of
// n at k * release_over_s / n, whole seconds rounded down).
nlohmann::ordered_json missions(StreetPoints& streets, const std::vector<Vec2>& docks, const MosaicOptions& options) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  auto endpoint = [&](std::size_t dock, Vec2 p) -> nlohmann::ordered_json {
    if (docks.empty()) return {{"xy_m", {p.x, p.y}}};
    return {{"hangar", "D" + std::to_string(dock + 1)}};
  };
  while (static_cast<int>(out.size()) < options.missions) {
    const std::size_t i = docks.empty() ? 0 : streets.below(docks.size()), j = docks.empty() ? 0 : streets.below(docks.size());
    const Vec2 a = docks.empty() ? streets.next() : docks[i], b = docks.empty() ? streets.next() : docks[j];
    if (distance(a, b) < 0.5 * streets.side_m()) continue;
    nlohmann::ordered_json m = {{"id", std::to_string(out.size() + 1)}, {"start", endpoint(i, a)}, {"goal", endpoint(j, b)}};
    if (options.release_over_s > 0.0) m["release_s"] = std::floor(options.release_over_s * static_cast<double>(out.size()) / options.missions);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

MosaicFiles write_mosaic(const MosaicOptions& options, Diagnostics& diagnostics) {
  if (!(options.size_m >= 1000.0) || options.size_m > 100000.0) throw InputError("--size-m", "", "expected a side of 1000 to 100000 m");
  if (options.missions < 1 || options.missions > 10000) throw InputError("--missions", "", "expected 1 to 10000 missions");
  if (options.docks < 0 || options.docks > 10000) throw InputError("--docks", "", "expected 0 (each mission's ends their own) to 10000 docks");
  if (options.docks == 1) throw InputError("--docks", "", "expected at least 2 docks, for missions between them");
  if (options.pads < 1 || options.pads > 1000) throw InputError("--pads", "", "expected 1 to 1000 pads a hangar");
  if (!(options.goal_dwell_s >= 0.0) || options.goal_dwell_s > 7.0 * 86400.0)
    throw InputError("--goal-dwell-s", "", "expected 0 to 604800 s (a week)");
  if (!(options.min_stop_s >= 0.0) || options.min_stop_s > 86400.0) throw InputError("--min-stop-s", "", "expected 0 to 86400 s (a day)");
  if (!parse_planner(options.planner)) throw InputError("--planner", "", "expected " + planner_list());
  if (!(options.release_over_s >= 0.0) || options.release_over_s > 7.0 * 86400.0)
    throw InputError("--release-over-s", "", "expected 0 (every mission released at 0) to 604800 s (a week)");
  const std::string data = city_data_folder(options);
  const std::vector<TriangleMesh> blocks = {
      read_block({data + "/nyc_midtown_east/surroundings.stl", data + "/nyc_midtown_east/citicorp_tower.stl",
                  data + "/nyc_midtown_east/citicorp_stilts.stl"},
                 diagnostics),
      read_block({data + "/nyc_turtle_bay/un_hq_surroundings.stl"}, diagnostics)};
  MosaicConfig config;
  config.size_m = options.size_m;
  config.seed = options.seed;
  const TriangleMesh buildings = make_mosaic(blocks, config);
  const int cells = mosaic_cells(config);
  const double side = cells * config.cell_m;
  TriangleMesh ground;
  ground.vertices = {{0, 0, 0}, {side, 0, 0}, {side, side, 0}, {0, side, 0}};
  ground.triangles = {{0, 1, 2}, {0, 2, 3}};

  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw OutputError(options.dir, "cannot create the mosaic folder: " + ec.message());
  write_stl(buildings, options.dir + "/buildings.stl");
  write_stl(ground, options.dir + "/ground.stl");
  nlohmann::ordered_json s = {
      {"format", "hangarplan.scenario/1"},
      {"description", "A " + std::to_string(cells) + " x " + std::to_string(cells) +
                          " km mosaic of the real NYC tiles (Midtown East, Turtle Bay: NYC 3D Building Model, see their PROVENANCE.md), "
                          "turned and mirrored on a 1 km street grid by hangarplan mosaic; flat ground. Docked drones."},
      {"seed", options.seed},
      {"world", {{"kind", "mesh"}, {"sources", {"buildings.stl", "ground.stl"}}, {"scale", 1.0}, {"up", "z"}, {"resolution_m", 1.0},
                 {"lattice_m", 5.0}, {"origin", {{"lat", 40.70}, {"lon", -74.02}}}}},
      {"layers_m", {30, 60, 90, 120}},
      {"drone", {{"preset", "docked"}, {"radius_m", 0.5}, {"safety_margin_m", 1.0}}},
      {"charging", {{"strategy", "DMCC"}}},
      {"planner", {{"name", options.planner}}},
      {"hangars", {{"spacing_m", std::max(1000.0, side / 4.0)}, {"pads", options.pads}}}};
  StreetPoints streets(cells, config.cell_m, options.seed ^ 0x6d6f73616963ULL);
  const std::vector<Vec2> docks = dock_sites(streets, options.docks);
  if (!docks.empty()) {
    // A dock network: the docks are the hangars, the drones leave their goal dock after goal_dwell_s
    // and stand on a dock they stop at for min_stop_s at least (the landing, the cover, the checks).
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < docks.size(); ++k)
      list.push_back({{"id", "D" + std::to_string(k + 1)}, {"x_m", docks[k].x}, {"y_m", docks[k].y}, {"pads", options.pads}});
    s["hangars"] = std::move(list);
    s["fleet"] = {{"goal_dwell_s", options.goal_dwell_s}};
    s["charging"]["min_stop_s"] = options.min_stop_s;
  }
  if (options.order != "priority") s["fleet"]["order"] = options.order;
  s["missions"] = missions(streets, docks, options);
  const std::string scenario = options.dir + "/mosaic.json";
  write_file_atomically(scenario, s.dump(1) + "\n");
  return {scenario, buildings.triangles.size() + ground.triangles.size()};
}

int run_mosaic_command(const MosaicOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out) {
  const MosaicFiles files = write_mosaic(options, diagnostics);
  out << "mosaic: " << files.triangles << " triangles, scenario " << files.scenario << "\n";
  return 0;
}

}  // namespace hp
