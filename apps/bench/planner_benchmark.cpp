#include "planner_benchmark.h"

#include <algorithm>
#include <chrono>

#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {

bool MissionRun::solved() const {
  return std::all_of(legs.begin(), legs.end(), [](const LegRun& l) { return l.solved; });
}

double MissionRun::length_m() const {
  double s = 0.0;
  for (const LegRun& l : legs) s += l.length_m;
  return s;
}

double MissionRun::time_s() const {
  double s = 0.0;
  for (const LegRun& l : legs) s += l.time_s;
  return s;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<MissionRun> run_planner(const LayerSpace& space, const std::vector<BenchLeg>& legs, const PlannerMaker& make,
                                    int runs, std::uint64_t base_seed, std::size_t iterations, double time_cap_s, double max_leg_m,
                                    const std::function<void(int)>& progress) {
  std::vector<MissionRun> out;
  for (int r = 0; r < runs; ++r) {
    MissionRun run;
    run.seed = base_seed + static_cast<std::uint64_t>(r);
    for (std::size_t k = 0; k < legs.size(); ++k) {
      const BenchLeg& leg = legs[k];
      auto planner = make(space);
      const auto t0 = std::chrono::steady_clock::now();
      const LegSolution s = planner->solve({leg.start, leg.goal, run.seed * 1000003ULL + k}, Termination(leg_iterations_for(planner->name(), iterations), time_cap_s));
      LegRun l;
      l.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      l.found = s.solved;
      if (s.solved) l.length_m = polyline_length(leg_waypoints(s.path, leg.start_z_m, leg.goal_z_m, space));
      l.solved = l.found && l.length_m <= max_leg_m;
      run.legs.push_back(l);
    }
    out.push_back(std::move(run));
    if (progress) progress(r + 1);
  }
  return out;
}

PlannerSummary summarise(const std::string& planner, const std::vector<MissionRun>& runs, double range_m,
                         double optimum_m) {
  PlannerSummary s;
  s.planner = planner;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> times, leg_times, lengths;
  double ratio_sum = 0.0;
  for (const MissionRun& r : runs) {
    times.push_back(r.time_s());
    bool over = false;
    for (const LegRun& l : r.legs) {
      leg_times.push_back(l.time_s);
      if (!l.found) continue;
      s.longest_leg_km = std::max(s.longest_leg_km, l.length_m / 1000.0);
      if (l.length_m > range_m) {
        ++s.legs_over_range;
        over = true;
      }
    }
    s.runs_over_range += over;
    if (r.solved()) {
      lengths.push_back(r.length_m() / 1000.0);
      ratio_sum += r.length_m() / optimum_m;
    }
  }
  s.success_rate = runs.empty() ? 0.0 : static_cast<double>(lengths.size()) / runs.size();
  for (double t : times) s.mean_time_s += t / times.size();
  s.median_time_s = median(times);
  s.median_leg_time_s = median(leg_times);
  for (double l : lengths) s.mean_length_km += l / lengths.size();
  for (double l : lengths) s.length_variance_km2 += (l - s.mean_length_km) * (l - s.mean_length_km) / lengths.size();
  s.mean_ratio_to_optimum = lengths.empty() ? 0.0 : ratio_sum / lengths.size();
  return s;
}

}  // namespace hp
