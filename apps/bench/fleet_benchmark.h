#pragma once
// hangarbench --fleet: one scenario's missions planned three ways, side by side: each as if alone
// (the conflicts hangarplan check would find in that plan), the first-come-first-served ground-delay
// baseline (each mission in priority order keeps its isolated route and waits at its start until
// the whole route is free), and the fleet planner. Missions planned, conflicts, mean and max delay
// against the isolated plans, makespan and planning time (median over repeated runs; the world is
// built once). Prints Markdown, writes JSON.

#include <ostream>
#include <string>

namespace hp {

int run_fleet_benchmark(const std::string& scenario, int repeats, const std::string& json_file, std::ostream& out);

}  // namespace hp
