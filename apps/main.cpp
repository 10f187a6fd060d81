// hangarplan: plans drone routes through a network of charging hangars.
// Exit codes (README: "Errors"): 0 planned, 1 infeasible (some mission cannot be planned), 2 bad
// input or usage, 3 internal error, 4 an output file could not be written. Only here are the
// libraries' typed errors turned into them.

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "charge_command.h"
#include "check_command.h"
#include "demo_command.h"
#include "export_command.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/planner_registry.h"
#include "hangarplan/planning/setting_keys.h"
#include "huge_page_heap.h"
#include "mosaic_command.h"
#include "plan_command.h"
#include "store_command.h"
#include "terminal_diagnostics.h"
#include "tiles_command.h"
#include "validate_command.h"

int main(int argc, char** argv) {
  hp::restart_with_huge_page_heap(argv);
  CLI::App app{"hangarplan: spatiotemporal route planning for drone hangar networks"};
  app.require_subcommand(1);
  hp::PlanCommandOptions plan_options;
  CLI::App* plan = app.add_subcommand("plan", "Plan every mission of a scenario");
  plan->add_option("scenario", plan_options.scenario, "scenario.json")->required();
  plan->add_option("-o,--output", plan_options.output, "write plan.json here");
  plan->add_option("--seed", plan_options.overrides.seed, "random seed (overrides the scenario's)");
  plan->add_option("--strategy", plan_options.overrides.strategy, "charging strategy: CC100, DCC, MCC100, DMCC or <cc|mcc>+<full|dynamic>");
  plan->add_option("--planner", plan_options.overrides.planner, "local planner: " + hp::planner_list());
  plan->add_flag("--compare-strategies", plan_options.compare_strategies, "print Table 6 (all four strategies) per mission");
  plan->add_flag("--isolated", plan_options.isolated, "plan every mission as if alone (the paper's tables), not as a fleet");
  plan->add_flag("--strict", plan_options.strict, "write no plan when a mission cannot be planned");
  plan->add_flag("--every-leg", plan_options.every_leg,
                 "plan every leg between the hangars at every layer first, on every core, into the leg store (for dense networks; the same plan)");
  hp::add_world_options(*plan, plan_options.world, "cache folder: mesh worlds' voxel tiles, and the legs of every world (default ~/.cache/hangarplan)");

  hp::ChargeCommandOptions charge_options;
  CLI::App* charge = app.add_subcommand("charge", "Charging times of the four strategies for given leg lengths (Table 6)");
  charge->add_option("--legs-km", charge_options.legs_km, "leg lengths in km, comma separated")->required()->delimiter(',');
  charge->add_option("--preset", charge_options.preset, "paper (T_1C 7.78 min) or physical (T_1C 60 min)")->capture_default_str();
  charge->add_option("--range-km", charge_options.range_km, "d_max: the leg length that empties a full battery")->capture_default_str();
  charge->add_option("--reserve-soc", charge_options.reserve_soc, "SOC no leg may cut into")->capture_default_str();

  hp::DemoOptions demo_options;
  CLI::App* demo = app.add_subcommand("demo", "Generate a city, write it as a mesh scenario and plan it (no outside data)");
  demo->add_option("--dir", demo_options.dir, "folder for demo_city.stl, demo_city.json and plan.json")->capture_default_str();
  demo->add_option("--seed", demo_options.seed, "seed of the city and the plan")->capture_default_str();
  demo->add_option("--size-m", demo_options.size_m, "the city's side (whole 90 m blocks; beyond 2 km flown by docked drones)")->capture_default_str();
  demo->add_option("--planner", demo_options.plan.overrides.planner, "local planner");
  demo->add_option("--cache-dir", demo_options.plan.world.cache_dir, "voxel cache folder");

  hp::MosaicOptions mosaic_options;
  CLI::App* mosaic = app.add_subcommand("mosaic", "Lay the real NYC tiles on a street grid: a city-scale mesh scenario (docked drones)");
  mosaic->add_option("--size-m", mosaic_options.size_m, "the city's side, in whole km")->capture_default_str();
  mosaic->add_option("--dir", mosaic_options.dir, "folder for buildings.stl, ground.stl and mosaic.json")->capture_default_str();
  mosaic->add_option("--data", mosaic_options.data, "city data folder (default $HANGARPLAN_CITY_DATA, else ../shared/data/cities)");
  mosaic->add_option("--seed", mosaic_options.seed, "seed of the layout and the missions")->capture_default_str();
  mosaic->add_option("--missions", mosaic_options.missions, "missions between street crossings")->capture_default_str();
  mosaic->add_option("--release-over-s", mosaic_options.release_over_s, "the missions' releases spread evenly over this many seconds (0: all at 0)")
      ->capture_default_str();
  mosaic->add_option("--docks", mosaic_options.docks, "a dock network: this many hangars on the streets, the missions between them (0: each mission's ends its own)")
      ->capture_default_str();
  mosaic->add_option("--pads", mosaic_options.pads, "pads of every hangar")->capture_default_str();
  mosaic->add_option("--goal-dwell-s", mosaic_options.goal_dwell_s, "with --docks: how long a drone holds its goal dock's pad")->capture_default_str();
  mosaic->add_option("--min-stop-s", mosaic_options.min_stop_s, "with --docks: the least time a drone stands on a dock it stops at, landing to take-off")
      ->capture_default_str();
  mosaic->add_option("--planner", mosaic_options.planner, "the scenario's leg planner (planner.name)")->capture_default_str();
  mosaic->add_option("--order", mosaic_options.order, "fleet.order: the order the fleet planner inserts missions in, priority (the paper's P) or release (time)")
      ->check(CLI::IsMember({"priority", "release"}))
      ->capture_default_str();

  hp::ValidateOptions validate_options;
  CLI::App* validate = app.add_subcommand("validate", "Check the paper's grid abstraction of a mesh scenario against the real geometry");
  validate->add_option("scenario", validate_options.scenario, "mesh scenario.json")->required();
  validate->add_option("--cell-m", validate_options.cell_m, "grid cell size")->capture_default_str();
  validate->add_option("--json", validate_options.json, "write the report here");
  validate->add_option("--cache-dir", validate_options.cache_dir, "voxel cache folder");

  hp::ExportOptions export_options;
  CLI::App* exporter = app.add_subcommand("export", "Write a plan as GeoJSON, KML, QGC plans, MAVLink WPL, CSV, SVG or glTF");
  exporter->add_option("plan", export_options.plan, "plan.json, or a store")->required();
  exporter->add_option("--format", export_options.format, "plan (plan.json: a store's bookings as one plan), geojson, kml, qgc, wpl, csv, svg, gltf, glb, f3548 (ASTM F3548-21 volumes) or html (the fleet in time, in a browser)")->required();
  exporter->add_option("-o,--output", export_options.output, "output file (a folder for qgc and wpl)")->required();
  exporter->add_option("--origin", export_options.origin, "LAT,LON[,ALT_M]: where a plan without an origin (the paper's grid) is on the earth, for the formats that place it there");

  hp::TilesOptions tiles_options;
  CLI::App* tiles = app.add_subcommand("tiles", "A mesh scenario's voxel tiles, one job each, for a batch system (README: \"Tiles on many machines\")");
  tiles->require_subcommand(1);
  CLI::App* tiles_list = tiles->add_subcommand("list", "Print the scenario's tile names, one per line and nothing else");
  tiles_list->add_option("scenario", tiles_options.scenario, "mesh scenario.json")->required();
  tiles_list->add_option("--cache-dir", tiles_options.cache_dir, "voxel cache folder: the import, each tile's triangles and their manifest are kept there for the build jobs");
  CLI::App* tiles_build = tiles->add_subcommand("build", "Voxelize one tile into the cache folder, from the triangles `tiles list` kept there");
  tiles_build->add_option("scenario", tiles_options.scenario, "mesh scenario.json")->required();
  tiles_build->add_option("--tile", tiles_options.tile, "the tile, as `tiles list` names it")->required();
  tiles_build->add_option("--cache-dir", tiles_options.cache_dir, "voxel cache folder shared by the jobs (default ~/.cache/hangarplan)");

  std::string store_path, store_scenario, orders_file;
  std::vector<std::string> cancel_ids;
  hp::WorldOptions store_world;
  hp::OutageOptions outage_options;
  auto world_options = [&](CLI::App* c) {
    hp::add_world_options(*c, store_world, "voxel and leg cache folder (default ~/.cache/hangarplan)");
  };
  CLI::App* store = app.add_subcommand("store", "A reservation store for running a network through the day (README: \"Orders through the day\")");
  store->require_subcommand(1);
  CLI::App* store_init = store->add_subcommand("init", "Make a store from a scenario's network (its missions are not booked)");
  store_init->add_option("store", store_path, "the store to make: a SQLite file, or a postgresql:// URI to a database without one")->required();
  store_init->add_option("--scenario", store_scenario, "scenario.json: world, layers, drone, charging, hangars, fleet rules, epoch")->required();
  world_options(store_init);
  CLI::App* book = app.add_subcommand("book", "Book orders into a store, each planned against everything it holds and committed on its own");
  book->add_option("store", store_path, "the store")->required();
  bool serve = false;
  CLI::Option* orders_option = book->add_option("orders", orders_file, "ORDERS.json: {\"missions\": [...]} in the scenario's mission form");
  book->add_flag("--serve", serve, "stay up: book one orders document a line from standard input until its end, the world and legs loaded once")
      ->excludes(orders_option);
  world_options(book);
  CLI::App* cancel = app.add_subcommand("cancel", "Cancel booked missions: their pads and airspace are free again");
  cancel->add_option("store", store_path, "the store")->required();
  cancel->add_option("ids", cancel_ids, "mission ids")->required();
  CLI::App* outage = app.add_subcommand("outage", "Take a hangar out of service for a time; the missions through it that have not taken off are re-planned");
  outage->add_option("store", store_path, "the store")->required();
  outage->add_option("--hangar", outage_options.hangar, "hangar id")->required();
  outage->add_option("--from-s", outage_options.from_s, "start of the outage, seconds from the epoch")->required();
  outage->add_option("--to-s", outage_options.to_s, "end of the outage")->required();
  outage->add_option("--now-s", outage_options.now_s, "the time now: missions that took off by then are reported, not moved");
  world_options(outage);

  std::string check_plan, check_json;
  CLI::App* check = app.add_subcommand("check", "Check a plan's fleet: pad bookings and the separation of every pair of flights");
  check->add_option("plan", check_plan, "plan.json, or a store")->required();
  check->add_option("--json", check_json, "also write the result as JSON here (hangarplan.check/1)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    hp::TerminalDiagnostics diagnostics;
    if (*plan) return hp::run_plan_command(plan_options, diagnostics, std::cout, std::cerr);
    if (*charge) return hp::run_charge_command(charge_options, std::cout);
    if (*demo) return hp::run_demo_command(demo_options, diagnostics, std::cout, std::cerr);
    if (*exporter) return hp::run_export_command(export_options, std::cout);
    if (*mosaic) return hp::run_mosaic_command(mosaic_options, diagnostics, std::cout);
    if (*check) return hp::run_check_command(check_plan, std::cout, check_json);
    if (*store_init) return hp::run_store_init(store_path, store_scenario, store_world, diagnostics, std::cout);
    if (*book && serve) return hp::run_book_served(store_path, store_world, diagnostics, std::cin, std::cout, std::cerr);
    if (*book && orders_file.empty()) throw hp::InputError("book", "", "give ORDERS.json, or --serve to read orders from standard input");
    if (*book) return hp::run_book(store_path, orders_file, store_world, diagnostics, std::cout);
    if (*cancel) return hp::run_cancel(store_path, cancel_ids, std::cout);
    if (*outage) return hp::run_outage(store_path, outage_options, store_world, diagnostics, std::cout);
    if (*tiles_list) return hp::run_tiles_list(tiles_options, diagnostics, std::cout);
    if (*tiles_build) return hp::run_tiles_build(tiles_options, diagnostics, std::cout);
    if (*validate) return hp::run_validate_command(validate_options, diagnostics, std::cout, std::cerr);
  } catch (const hp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const hp::InfeasibleError& e) {
    std::cerr << "infeasible: " << e.what() << "\n";
    return 1;
  } catch (const hp::OutputError& e) {
    std::cerr << "error: cannot write the output: " << e.what() << "\n";
    return 4;
  } catch (const hp::SettingError& e) {
    // A setting no edge turned into an InputError with its file: still the input's fault, by its key.
    std::cerr << "error: " << hp::setting_key(e.setting()) << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
