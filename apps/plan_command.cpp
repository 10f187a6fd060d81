#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "charge_command.h"
#include "hangarplan/charging/strategy_comparison.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/geometry/text_format.h"
#include "hangarplan/planning/pipeline.h"
#include "table.h"

namespace hp {
namespace {

// One line for the terminal: what the world is and how it was built.
std::string world_summary(const BuiltWorld& world, const TerminalDiagnostics& d) {
  if (const GridPlanWorld* g = world.grid) {
    const GridWorld& w = g->grid();
    return "grid world: " + std::to_string(w.rows()) + " x " + std::to_string(w.cols()) + " cells of " +
           std::to_string(static_cast<long long>(std::llround(w.cell_m()))) + " m, " + std::to_string(w.buildings().count_blocked()) +
           " buildings";
  }
  const MeshPlanWorld& m = *world.mesh;
  const ImportReport& r = m.imported().report;
  const bool cached = m.stats().from_cache;
  std::string out = formatted(
                "mesh world: %zu file(s), %zu triangles (%zu degenerate and %zu non-triangle faces dropped), %.0f x %.0f x %.0f m; "
                "octree of %zu nodes at %.2f m in %zu tiles of %g m, %s in %.2f s (%zu evicted); import %.2f s, layers %.2f s, hangars %.2f s",
                r.files.size(), r.triangles, r.dropped_degenerate, r.dropped_non_triangle, r.bounds.max.x - r.bounds.min.x,
                r.bounds.max.y - r.bounds.min.y, r.bounds.max.z - r.bounds.min.z, m.stats().octree_nodes, m.config().mesh.resolution_m,
                m.stats().tiles, m.tiles().grid().tile_m(), cached ? "loaded from the cache" : "voxelized", d.seconds(cached ? BuildStage::voxel_cache_load : BuildStage::voxelize),
                m.tiles().stats().evicted, d.seconds(BuildStage::import),
                d.seconds(BuildStage::layers), d.seconds(BuildStage::hangars));
  std::uint64_t whole = 0;
  for (const MemoryPart& p : m.stats().memory) whole += p.bytes;
  const SceneTilesStats tiles = m.tiles().stats();
  out += "\nmemory: of the " + memory_size_text(m.stats().memory_budget_bytes) + " budget (--max-memory), " + memory_size_text(whole) +
         " kept whole (" + memory_parts_text(m.stats().memory) + "); the tiles' share " + memory_size_text(m.tiles().max_bytes()) +
         " (their lists and indexes in it), the resident tiles (octrees and CGAL trees) at most " + memory_size_text(tiles.peak_resident_bytes) +
         ", all the tiles held at most " + memory_size_text(tiles.peak_held_bytes);
  const SelectedMesh& s = m.selected();
  const GroundModel& g = m.ground();
  const bool above_ground = m.config().mesh.layers_reference == LayersReference::ground;
  if (g.from_classes)
    return out + formatted(
                  "\nground: %zu triangles of ground classes, %zu of obstacles, %zu of neither (left out); of the columns %.0f %% ground "
                  "(%.0f %% water), %.0f %% under obstacles only, %.0f %% no data; layers above the %s",
                  s.ground_triangles, s.obstacle_triangles, s.ignored_triangles, 100.0 * (g.share(GroundCover::land) + g.share(GroundCover::water)),
                  100.0 * g.share(GroundCover::water), 100.0 * g.share(GroundCover::covered), 100.0 * g.share(GroundCover::none),
                  above_ground ? "ground" : "datum");
  return out + formatted("\nground: no triangle of a ground class: flat ground at z = %.1f m (the model's lowest point); layers above the %s",
                  g.height_m.empty() ? 0.0 : g.height_m.front(), above_ground ? "ground" : "datum");
}

std::string route_table(const MissionsPlan& plan) {
  Table table({"mission", "layer", "stops", "coarse km", "fine km", "longest leg km", "re-plans", "flight min",
               "charge min", "total min"});
  for (const MissionResult& r : plan.missions) {
    if (!r.outcome.plan) continue;
    const MissionPlan& m = *r.outcome.plan;
    const std::vector<double> legs = leg_lengths_m(m);
    double fine = 0.0;
    for (double d : legs) fine += d;
    table.add_row({m.id, std::to_string(m.layer_m) + " m" + (r.layer_pinned ? " (pinned)" : ""),
                   std::to_string(m.hangar_sequence.size() - 2), fixed(m.coarse_length_m / 1000.0, 2),
                   fixed(fine / 1000.0, 2), fixed(*std::max_element(legs.begin(), legs.end()) / 1000.0, 2),
                   std::to_string(m.replans), fixed(r.schedule->flight_s / 60.0, 1), fixed(r.schedule->charge_s / 60.0, 1),
                   fixed(r.schedule->total_s / 60.0, 1)});
  }
  return table.markdown();
}

// Table 4 of the paper: the coarse path's characteristics, the priority and the layer.
std::string priority_table(const Scenario& s, const ScenarioPlan& result) {
  Table table({"mission", "coarse km", "L", "C", "T", "P", "layer"});
  const auto& hangars = result.world().hangars();
  for (std::size_t k = 0; k < result.plan.missions.size(); ++k) {
    const MissionResult& r = result.plan.missions[k];
    if (!r.priority || !r.coarse_sequence) continue;
    double coarse = 0.0;
    for (std::size_t i = 1; i < r.coarse_sequence->size(); ++i)
      coarse += distance(hangars[(*r.coarse_sequence)[i - 1]].xy(), hangars[(*r.coarse_sequence)[i]].xy());
    const std::string layer = r.outcome.plan ? std::to_string(r.outcome.plan->layer_m) + " m" : "-";
    table.add_row({s.missions[k].id, fixed(coarse / 1000.0, 2), fixed(r.priority->L, 4), fixed(r.priority->C, 4),
                   fixed(r.priority->T, 4), fixed(r.priority->P, 4), layer + (r.layer_pinned ? " (pinned)" : "")});
  }
  return table.markdown();
}

}  // namespace

int run_plan_command(const PlanCommandOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  Scenario scenario = load_scenario(options.scenario);
  apply_overrides(scenario, options.overrides);
  const WorldBuildOptions build = options.world.build();
  const ScenarioPlan result = plan_scenario(scenario, build, diagnostics, options.isolated ? FleetMode::isolated : FleetMode::fleet, options.every_leg);
  const MissionsPlan& plan = result.plan;
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto& hangars = result.world().hangars();

  out << world_summary(result.built, diagnostics) << "\n\n";
  out << "Priorities and layers (Table 4):\n" << priority_table(scenario, result) << "\n";
  out << "Routes (charging strategy " << plan.strategy.name << "):\n" << route_table(plan);
  for (const MissionResult& r : plan.missions) {
    if (!r.outcome.plan) continue;
    out << "mission " << r.outcome.plan->id << ":";
    for (int h : r.outcome.plan->hangar_sequence) out << " " << hangars[h].id;
    out << "\n";
  }
  if (options.compare_strategies)
    for (const MissionResult& r : plan.missions) {
      if (!r.outcome.plan) continue;
      out << "\nCharging strategies for mission " << r.outcome.plan->id << " (Table 6):\n"
          << comparison_markdown(compare_strategies(leg_lengths_m(*r.outcome.plan), plan.energy, scenario.charging.preset,
                                                    scenario.charging.dynamic));
    }
  out << "\n" << plan.missions.size() << " missions, " << hangars.size() << " hangars, seed " << scenario.seed << ", "
      << fixed(elapsed_ms, 1) << " ms\n";

  std::size_t unplanned = 0;
  for (const MissionResult& r : plan.missions)
    if (!r.outcome.plan) {
      err << "infeasible: " << r.outcome.failure << "\n";
      ++unplanned;
    }
  if (unplanned > 0 && (options.strict || unplanned == plan.missions.size())) {
    if (!options.output.empty()) err << "nothing written to " << options.output << "\n";
    return 1;
  }
  const PlanDoc doc = plan_document(scenario, result);
  if (result.mode == FleetMode::fleet)
    out << "fleet: " << plan.missions.size() - unplanned << " of " << plan.missions.size() << " missions planned, delay against each alone "
        << fixed(doc.fleet.total_delay_s / 60.0, 1) << " min in all; legs: " << result.stats.legs_planned << " planned, "
        << result.stats.legs_from_store << " read from the leg store; " << result.stats.passes << " pass(es), "
        << result.stats.searches << " searches (" << result.stats.searches_unproven << " not proven the earliest), " << result.stats.routes_kept << " routes kept by a repair pass\n";
  if (doc.fleet.violations > 0)
    err << (result.mode == FleetMode::isolated ? "warning: the missions were planned each as if alone: " : "internal error: ")
        << "the fleet check finds " << doc.fleet.violations << " violation(s) of pad capacity or separation"
        << (options.output.empty() ? "" : " (hangarplan check " + options.output + " lists them)") << "\n";
  if (result.mode == FleetMode::fleet && doc.fleet.violations > 0) return 3;
  if (!options.output.empty()) {
    write_file_atomically(options.output, plan_json(doc));
    out << "wrote " << options.output << "\n";
  }
  if (unplanned > 0) {
    err << unplanned << " of " << plan.missions.size() << " missions not planned"
        << (options.output.empty() ? "" : "; " + options.output + " lists them under \"unplanned\"") << "\n";
    return 1;
  }
  return 0;
}

}  // namespace hp
