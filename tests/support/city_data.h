#pragma once
// The real city models in ../shared/data/cities (or $HANGARPLAN_CITY_DATA). A test that needs one
// and does not find it is skipped, visibly: it prints a line that ctest's SKIP_REGULAR_EXPRESSION
// (tests/CMakeLists.txt) turns into "Skipped", naming the missing folder; .ci/run fails on skips.

#include <optional>
#include <string>

namespace hp::test {

// The folder holding the city models, wherever it is looked for.
std::string city_data_root();
// The folder of one city (e.g. "nyc_midtown_east") if it is there; otherwise prints the skip line
// and returns nothing, and the test returns at once.
std::optional<std::string> city_or_skip(const std::string& city);
// data/scenarios/<name> (a scenario over the NYC Midtown East tile) with its sources in `folder`
// (wherever the data is), written to a temporary file; returns its path.
std::string nyc_midtown_east_scenario(const std::string& folder, const std::string& name = "nyc_midtown_east.json");

}  // namespace hp::test
