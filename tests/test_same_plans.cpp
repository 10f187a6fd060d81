#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "support/city_data.h"
#include "support/plan_check.h"

// The plans of the committed scenarios and the demo, byte for byte against tests/expected/, which
// were written before the library moved under the CLI: a change that alters a plan must say so by
// updating them (HANGARPLAN_UPDATE_EXPECTED=1 rewrites them). Folders that differ between machines
// (the city data, the demo's folder) are written as fixed names (CITY_DATA, DEMO_DIR) first.

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kSource = HANGARPLAN_SOURCE_DIR;

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

void check_against_expected(const std::string& plan_file, const std::string& expected_name,
                            const std::vector<std::pair<std::string, std::string>>& machine_folders) {
  std::string actual = test::read_text(plan_file);
  for (const auto& [folder, name] : machine_folders) actual = replace_all(actual, folder, name);
  const std::string expected_file = kSource + "/tests/expected/" + expected_name;
  if (std::getenv("HANGARPLAN_UPDATE_EXPECTED")) std::ofstream(expected_file, std::ios::binary) << actual;
  const std::string expected = test::read_text(expected_file);
  REQUIRE_FALSE(expected.empty());
  if (actual == expected) return;
  // Say where they part.
  std::size_t line = 1, k = 0;
  for (; k < actual.size() && k < expected.size() && actual[k] == expected[k]; ++k) line += actual[k] == '\n';
  const auto line_at = [&](const std::string& s) {
    const std::size_t b = s.rfind('\n', k == 0 ? 0 : k - 1);
    return s.substr(b == std::string::npos ? 0 : b + 1, s.find('\n', k) - (b == std::string::npos ? 0 : b + 1));
  };
  FAIL(expected_name << " differs from the plan at line " << line << ":\n  expected: " << line_at(expected) << "\n  actual:   "
                     << line_at(actual));
}

}  // namespace

TEST_CASE("the paper scenario plans exactly as committed", "[cli][e2e][regression]") {
  const std::string out = test::temp_path("same-paper.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + kSource + "/data/scenarios/paper.json -o " + out, &code);
  INFO(log);
  REQUIRE(code == 0);
  check_against_expected(out, "paper.plan.json", {});
}

TEST_CASE("the demo plans exactly as committed", "[cli][e2e][regression][mesh]") {
  const std::string dir = test::temp_path("same-demo");
  int code = -1;
  const std::string log = test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + test::temp_path("same-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  check_against_expected(dir + "/plan.json", "demo.plan.json", {{dir, "DEMO_DIR"}});
}

TEST_CASE("the NYC Midtown East scenario plans exactly as committed", "[cli][e2e][regression][mesh][city]") {
  const auto data = test::city_or_skip("nyc_midtown_east");
  if (!data) return;
  const std::string path = test::nyc_midtown_east_scenario(*data);
  const std::string out = test::temp_path("same-nyc-plan.json");
  int code = -1;
  const std::string log = test::run_command(kCli + " plan " + path + " -o " + out + " --cache-dir " + test::temp_path("same-cache"), &code);
  INFO(log);
  REQUIRE(code == 0);
  check_against_expected(out, "nyc_midtown_east.plan.json", {{*data, "CITY_DATA/nyc_midtown_east"}});
}
