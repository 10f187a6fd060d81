#include "plan_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "atomic_file.h"
#include "charge_table.h"
#include "plan_pipeline.h"
#include "hangarplan/charging/strategy.h"
#include "input_error.h"
#include "plan_json.h"
#include "table.h"

namespace hp {
namespace {

std::string route_table(const ScenarioPlan& plan) {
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
std::string priority_table(const Scenario& s, const ScenarioPlan& plan) {
  Table table({"mission", "coarse km", "L", "C", "T", "P", "layer"});
  for (std::size_t k = 0; k < plan.missions.size(); ++k) {
    const MissionResult& r = plan.missions[k];
    if (!r.priority || !r.coarse_sequence) continue;
    double coarse = 0.0;
    for (std::size_t i = 1; i < r.coarse_sequence->size(); ++i)
      coarse += distance(plan.world->hangars()[(*r.coarse_sequence)[i - 1]].xy(), plan.world->hangars()[(*r.coarse_sequence)[i]].xy());
    const std::string layer = r.outcome.plan ? std::to_string(r.outcome.plan->layer_m) + " m" : "-";
    table.add_row({s.missions[k].id, fixed(coarse / 1000.0, 2), fixed(r.priority->L, 4), fixed(r.priority->C, 4),
                   fixed(r.priority->T, 4), fixed(r.priority->P, 4), layer + (r.layer_pinned ? " (pinned)" : "")});
  }
  return table.markdown();
}

}  // namespace

int run_plan_command(const PlanCommandOptions& options, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario scenario = load_scenario(options.scenario);
  PlanOptions plan_options{options.seed, options.strategy, options.planner, {}};
  plan_options.mesh.cache_dir = options.cache_dir.value_or(default_cache_dir());
  plan_options.mesh.progress = options.progress;
  if (!(options.max_memory_gib > 0.0)) throw InputError("--max-memory", "", "expected a positive size in GiB");
  plan_options.mesh.max_memory_bytes = static_cast<std::uint64_t>(options.max_memory_gib * (1 << 30));
  const ScenarioPlan plan = plan_scenario(scenario, plan_options);
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto& hangars = plan.world->hangars();

  out << plan.world->summary() << "\n\n";
  out << "Priorities and layers (Table 4):\n" << priority_table(scenario, plan) << "\n";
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
          << comparison_markdown(compare_strategies(leg_lengths_m(*r.outcome.plan), plan.energy,
                                                    scenario.charging.preset, scenario.charging.dynamic));
    }
  out << "\n" << plan.missions.size() << " missions, " << hangars.size() << " hangars, seed " << plan.seed << ", "
      << fixed(elapsed_ms, 1) << " ms\n";

  if (!plan.all_planned()) {
    for (const MissionResult& r : plan.missions)
      if (!r.outcome.plan) err << "infeasible: " << r.outcome.failure << "\n";
    if (!options.output.empty()) err << "nothing written to " << options.output << "\n";
    return 1;
  }
  if (!options.output.empty()) {
    write_file_atomically(options.output, plan_to_json(scenario, plan).dump(1) + "\n");
    out << "wrote " << options.output << "\n";
  }
  return 0;
}

int run_charge_command(const ChargeCommandOptions& options, std::ostream& out) {
  if (options.legs_km.empty()) throw InputError("--legs-km", "", "expected at least one leg length");
  for (double d : options.legs_km)
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--legs-km", "", "leg lengths must be positive numbers");
  if (!is_charging_preset(options.preset)) throw InputError("--preset", options.preset, "expected paper or physical");
  if (!(options.range_km > 0.0)) throw InputError("--range-km", "", "expected a positive range");
  if (!(options.reserve_soc >= 0.0 && options.reserve_soc < 1.0)) throw InputError("--reserve-soc", "", "expected a value in [0, 1)");
  std::vector<double> legs_m;
  for (double d : options.legs_km) legs_m.push_back(d * 1000.0);
  const EnergyModel energy{options.range_km * 1000.0, 10.0, options.reserve_soc, 1.0};
  const StrategyComparison c = compare_strategies(legs_m, energy, options.preset, SocPolicy::dynamic());
  out << comparison_markdown(c);
  for (const Schedule& s : c.schedules)
    if (!s.feasible()) {
      out << s.strategy << ": " << s.failure << "\n";
      return 1;
    }
  return 0;
}

}  // namespace hp
