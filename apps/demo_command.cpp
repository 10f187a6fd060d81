#include "demo_command.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/errors.h"

namespace hp {

std::string demo_scenario_json(const std::string& mesh_file, std::uint64_t seed) {
  // Street crossings of the generated 720 m tile are free ground: the missions start and end there.
  nlohmann::ordered_json s = {
      {"format", "hangarplan.scenario/1"},
      {"description", "Built-in demo: a generated 720 m city tile (hangarplan demo), planned as a real mesh."},
      {"seed", seed},
      {"world", {{"kind", "mesh"}, {"sources", {mesh_file}}, {"scale", 1.0}, {"up", "z"}, {"resolution_m", 1.0},
                 {"lattice_m", 5.0}, {"origin", {{"lat", 52.0116}, {"lon", 4.3571}, {"alt_m", 0.0}}}}},
      {"layers_m", {30, 60, 90, 120}},
      {"drone", {{"preset", "city-tile"}, {"radius_m", 0.5}, {"safety_margin_m", 1.0}}},
      {"charging", {{"preset", "paper"}, {"strategy", "DMCC"}}},
      {"hangars", {{"spacing_m", 150.0}}},
      {"missions",
       {{{"id", "1"}, {"start", {{"xy_m", {2.0, 2.0}}}}, {"goal", {{"xy_m", {718.0, 718.0}}}}},
        {{"id", "2"}, {"start", {{"xy_m", {718.0, 2.0}}}}, {"goal", {{"xy_m", {2.0, 718.0}}}}},
        {{"id", "3"}, {"start", {{"xy_m", {2.0, 360.0}}}}, {"goal", {{"xy_m", {718.0, 360.0}}}}},
        {{"id", "4"}, {"start", {{"xy_m", {360.0, 2.0}}}}, {"goal", {{"xy_m", {360.0, 718.0}}}}}}}};
  return s.dump(1) + "\n";
}

int run_demo_command(DemoOptions options, TerminalDiagnostics& diagnostics, std::ostream& out, std::ostream& err) {
  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw OutputError(options.dir, "cannot create the demo folder: " + ec.message());
  CityConfig city;
  city.seed = options.seed;
  const std::string mesh = options.dir + "/demo_city.stl";
  const std::string tmp = mesh + ".tmp";
  if (!write_binary_stl(generate_city(city), tmp)) throw OutputError(mesh, "cannot write the demo city");
  std::filesystem::rename(tmp, mesh, ec);
  if (ec) throw OutputError(mesh, "cannot write the demo city: " + ec.message());
  const std::string scenario = options.dir + "/demo_city.json";
  write_file_atomically(scenario, demo_scenario_json("demo_city.stl", options.seed));
  out << "demo city: " << mesh << ", scenario: " << scenario << "\n";
  options.plan.scenario = scenario;
  if (options.plan.output.empty()) options.plan.output = options.dir + "/plan.json";
  return run_plan_command(options.plan, diagnostics, out, err);
}

}  // namespace hp
