#pragma once
// hangarbench --fleet: one scenario's missions planned three ways, side by side: each as if alone
// (the conflicts hangarplan check would find in that plan), the first-come-first-served ground-delay
// baseline (each mission in priority order keeps its isolated route and waits at its start until
// the whole route is free), and the fleet planner. Missions planned, conflicts, mean and max delay
// against the isolated plans, makespan and planning time (median over repeated runs; the world is
// built once). Prints Markdown, writes JSON. With warm_cache_dir, every method reads its legs from that
// cache folder's leg store (a `plan` of the scenario filled it) and none plans legs anew: for networks
// whose legs take too long to plan cold for every run (the 5 000-mission hour's 249 000).

#include <ostream>
#include <string>

namespace hp {

int run_fleet_benchmark(const std::string& scenario, int repeats, const std::string& json_file, const std::string& warm_cache_dir, std::ostream& out);

}  // namespace hp
