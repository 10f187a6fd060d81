#pragma once
// hangarbench --mesh-timings: the mesh pipeline's figures on a mesh scenario, medians over repeated
// runs: import + voxelize, reload from the cache, FCL capsule checks per second, planning every
// mission, peak memory. Prints JSON.

#include <ostream>
#include <string>

namespace hp {

int run_mesh_benchmark(const std::string& scenario, int repeats, std::ostream& out);

}  // namespace hp
