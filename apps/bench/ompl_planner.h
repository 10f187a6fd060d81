#pragma once
// OMPL's planners as LocalPlanners, for the benchmark only: a 2-D real vector space over the leg's
// sampling rectangle whose state validity and motion validator are our exact segment test. They run
// under the same Termination as ours (in the benchmark, its clock is the OMPL time budget), and OMPL seeds its generator once per process,
// so their results are not reproducible run by run as ours are.

#include <memory>
#include <string>

#include "hangarplan/planning/local_planner.h"

namespace hp {

class LayerSpace;

// ompl-rrt, ompl-rrtstar, ompl-informed-rrtstar, ompl-bitstar.
bool is_ompl_planner(const std::string& name);
std::unique_ptr<LocalPlanner> make_ompl_planner(const std::string& name, const LayerSpace& space);
// Must be called before the first OMPL planner is made.
void seed_ompl(std::uint32_t seed);

}  // namespace hp
