// libFuzzer target: the scenario parser and the grid setup behind it.
#include "fuzz/fuzz_support.h"
#include "grid_setup.h"
#include "input_error.h"
#include "scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hp::fuzz::write_input(data, size, ".json");
  try {
    const hp::Scenario s = hp::load_scenario(path);
    // Keep each run small: the setup of a huge generated grid is slow, not wrong.
    if (!s.is_mesh() && static_cast<long long>(s.world.rows) * s.world.cols <= 20000) hp::build_grid_setup(s);
  } catch (const hp::InputError&) {
  }
  return 0;
}
