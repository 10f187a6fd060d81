// libFuzzer target: the plan.json reader used by export, in memory; whatever it accepts must write
// back to text it reads again as the same document.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hangarplan/data/plan_reader.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hp::PlanDoc plan = hp::parse_plan(std::string(reinterpret_cast<const char*>(data), size), "fuzz-plan.json");
    const std::string text = hp::plan_json(plan);
    if (hp::plan_json(hp::parse_plan(text, "fuzz-plan.json")) != text) std::abort();
  } catch (const hp::InputError&) {
  }
  return 0;
}
