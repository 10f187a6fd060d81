#include "support/city_data.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "support/plan_check.h"

namespace hp::test {

std::string city_data_root() {
  if (const char* d = std::getenv("HANGARPLAN_CITY_DATA"); d && *d) return d;
  return std::string(HANGARPLAN_SOURCE_DIR) + "/../shared/data/cities";
}

std::optional<std::string> city_or_skip(const std::string& city) {
  const std::string folder = city_data_root() + "/" + city;
  if (std::filesystem::is_directory(folder)) return std::filesystem::absolute(folder).lexically_normal().string();
  std::cout << "HANGARPLAN-SKIP: the city data folder " << folder
            << " is absent (set HANGARPLAN_CITY_DATA to the folder holding " << city << ")" << std::endl;
  return std::nullopt;
}

std::string nyc_midtown_east_scenario(const std::string& folder, const std::string& name) {
  auto scenario = nlohmann::json::parse(read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/" + name));
  scenario["world"]["sources"] = {folder + "/surroundings.stl", folder + "/citicorp_tower.stl", folder + "/citicorp_stilts.stl"};
  const std::string path = temp_path(name);
  std::ofstream(path) << scenario.dump();
  return path;
}

}  // namespace hp::test
