#include "support/city_data.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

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

}  // namespace hp::test
