// libFuzzer target: the plan.json reader used by export.
#include "export/plan_reader.h"
#include "fuzz/fuzz_support.h"
#include "input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hp::fuzz::write_input(data, size, ".json");
  try {
    hp::read_plan(path);
  } catch (const hp::InputError&) {
  }
  return 0;
}
