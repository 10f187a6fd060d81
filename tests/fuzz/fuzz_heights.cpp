// libFuzzer target: the explicit grid heights (world.heights_m) of a scenario.
#include <cstdint>
#include <string>

#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/grid_plan_world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The input is the value of heights_m; rows and cols come from its first two bytes.
  if (size < 2) return 0;
  const int rows = 1 + data[0] % 8, cols = 1 + data[1] % 8;
  const std::string heights(reinterpret_cast<const char*>(data + 2), size - 2);
  const std::string text = "{\"format\": \"hangarplan.scenario/1\", \"world\": {\"kind\": \"grid\", \"rows\": " + std::to_string(rows) +
                           ", \"cols\": " + std::to_string(cols) + ", \"cell_m\": 100.0, \"heights_m\": " + heights +
                           "}, \"missions\": [{\"id\": \"m\", \"start\": {\"cell\": [1, 1]}, \"goal\": {\"cell\": [" + std::to_string(rows) +
                           ", " + std::to_string(cols) + "]}}]}";
  try {
    const hp::Scenario s = hp::parse_scenario(text, "/tmp/fuzz/heights.json");
    hp::build_grid_world(s, *s.grid());
  } catch (const hp::InputError&) {
  }
  return 0;
}
