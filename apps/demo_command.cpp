#include "demo_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/errors.h"

namespace hp {

std::string demo_scenario_json(const std::string& mesh_file, std::uint64_t seed, double side_m) {
  // Street crossings of the generated city are free ground: the missions start and end there, 2 m in
  // from its edge. A city wider than 2 km is flown by docked drones (the small city-tile drone would
  // need a hangar every few hundred metres).
  const bool default_size = side_m == 720.0;
  const bool docked = side_m > 2000.0;
  const double far = side_m - 2.0, mid = std::round(0.5 * side_m / 90.0) * 90.0;
  char size[32];
  std::snprintf(size, sizeof size, "%.0f m", side_m);
  nlohmann::ordered_json s = {
      {"format", "hangarplan.scenario/1"},
      {"description", std::string("Built-in demo: a generated ") + size + " city" + (default_size ? " tile" : "") +
                          " (hangarplan demo), planned as a real mesh."},
      {"seed", seed},
      {"world", {{"kind", "mesh"}, {"sources", {mesh_file}}, {"scale", 1.0}, {"up", "z"}, {"resolution_m", 1.0},
                 {"lattice_m", 5.0}, {"origin", {{"lat", 52.0116}, {"lon", 4.3571}, {"alt_m", 0.0}}}}},
      {"layers_m", {30, 60, 90, 120}},
      {"drone", {{"preset", docked ? "docked" : "city-tile"}, {"radius_m", 0.5}, {"safety_margin_m", 1.0}}},
      {"charging", {{"preset", docked ? "physical" : "paper"}, {"strategy", "DMCC"}}},
      {"hangars", {{"spacing_m", docked ? side_m / 4.0 : 150.0 * std::max(1.0, side_m / 720.0)}}},
      {"missions",
       {{{"id", "1"}, {"start", {{"xy_m", {2.0, 2.0}}}}, {"goal", {{"xy_m", {far, far}}}}},
        {{"id", "2"}, {"start", {{"xy_m", {far, 2.0}}}}, {"goal", {{"xy_m", {2.0, far}}}}},
        {{"id", "3"}, {"start", {{"xy_m", {2.0, mid}}}}, {"goal", {{"xy_m", {far, mid}}}}},
        {{"id", "4"}, {"start", {{"xy_m", {mid, 2.0}}}}, {"goal", {{"xy_m", {mid, far}}}}}}}};
  return s.dump(1) + "\n";
}

int run_demo_command(DemoOptions options, TerminalDiagnostics& diagnostics, std::ostream& out, std::ostream& err) {
  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw OutputError(options.dir, "cannot create the demo folder: " + ec.message());
  CityConfig city;
  city.seed = options.seed;
  const double pitch = city.block_m + city.street_m;
  if (!(options.size_m >= pitch) || options.size_m > 100000.0) throw InputError("--size-m", "", "expected a side of 90 to 100000 m");
  city.blocks = static_cast<int>(std::lround(options.size_m / pitch));
  const std::string mesh = options.dir + "/demo_city.stl";
  if (!write_binary_stl(generate_city(city), mesh)) throw OutputError(mesh, "cannot write the demo city");
  const std::string scenario = options.dir + "/demo_city.json";
  write_file_atomically(scenario, demo_scenario_json("demo_city.stl", options.seed, city.blocks * pitch));
  out << "demo city: " << mesh << ", scenario: " << scenario << "\n";
  options.plan.scenario = scenario;
  if (options.plan.output.empty()) options.plan.output = options.dir + "/plan.json";
  return run_plan_command(options.plan, diagnostics, out, err);
}

}  // namespace hp
