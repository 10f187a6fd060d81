// libFuzzer target: the scenario parser and the grid world behind it (hangar placement, buildings),
// in memory.
#include <cstdint>
#include <string>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/grid_plan_world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hp::Scenario s = hp::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), "/tmp/fuzz/scenario.json");
    // Keep each run small: the setup of a huge generated grid is slow, not wrong.
    if (const hp::GridSpec* g = s.grid(); g && static_cast<long long>(g->rows) * g->cols <= 20000) hp::build_grid_world(s, *g);
  } catch (const hp::InputError&) {
  }
  return 0;
}
