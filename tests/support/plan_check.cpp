#include "support/plan_check.h"

#include <array>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "hangarplan/geometry/cell_mask.h"
#include "support/brute_force_grid.h"

namespace hp::test {

std::vector<std::string> check_grid_plan(const nlohmann::json& plan) {
  std::vector<std::string> problems;
  const auto& world = plan.at("world");
  const int rows = world.at("rows");
  const int cols = world.at("cols");
  const double cell = world.at("cell_m");
  const auto& heights = world.at("heights_m");
  const double range = plan.at("drone").at("range_m");
  auto mask_at = [&](double z) {
    CellMask m(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const int h = heights.at(r).at(c);
        m.set_blocked({r, c}, h > 0 && h >= z);
      }
    return m;
  };
  auto units = [&](double v) { return static_cast<std::int64_t>(std::llround(v / cell * kGridUnitsPerCell)); };
  std::map<std::string, std::array<double, 3>> hangars;
  for (const auto& h : plan.at("hangars")) hangars[h.at("id")] = {h.at("x_m"), h.at("y_m"), h.at("z_m")};

  for (const auto& m : plan.at("missions")) {
    const std::string id = m.at("id");
    const auto& seq = m.at("hangar_sequence");
    const auto& legs = m.at("legs");
    if (legs.size() + 1 != seq.size()) problems.push_back("mission " + id + ": legs do not match the sequence");
    for (std::size_t k = 0; k < legs.size(); ++k) {
      const auto& leg = legs[k];
      const std::string where = "mission " + id + " leg " + std::to_string(k + 1);
      if (leg.at("from") != seq[k] || leg.at("to") != seq[k + 1]) problems.push_back(where + ": wrong hangars");
      const auto& w = leg.at("waypoints_m");
      const auto from = hangars.at(leg.at("from"));
      const auto to = hangars.at(leg.at("to"));
      if (w.front()[0] != from[0] || w.front()[1] != from[1] || w.front()[2] != from[2] || w.back()[0] != to[0] ||
          w.back()[1] != to[1] || w.back()[2] != to[2])
        problems.push_back(where + ": does not start and end on its hangars");
      double length = 0.0;
      for (std::size_t p = 1; p < w.size(); ++p) {
        const double ax = w[p - 1][0], ay = w[p - 1][1], az = w[p - 1][2];
        const double bx = w[p][0], by = w[p][1], bz = w[p][2];
        length += std::sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by) + (az - bz) * (az - bz));
        if (az != bz && (ax != bx || ay != by)) problems.push_back(where + ": sloped segment");
        const CellMask mask = mask_at(std::min(az, bz));
        if (brute_force_crosses(mask, {units(ax), units(ay)}, {units(bx), units(by)}))
          problems.push_back(where + ": segment " + std::to_string(p - 1) + " crosses a building");
        if (az == bz && az != m.at("layer_m").get<double>()) problems.push_back(where + ": flies off its layer");
      }
      if (std::fabs(length - leg.at("length_m").get<double>()) > 1e-6)
        problems.push_back(where + ": length_m is not the waypoint length");
      if (length > range) problems.push_back(where + ": longer than the range");
    }
    // The schedule: stops at the intermediate hangars in order, times adding up, SOC within [0, 1].
    const auto& schedule = m.at("schedule");
    const auto& stops = schedule.at("stops");
    if (stops.size() + 2 != seq.size()) problems.push_back("mission " + id + ": wrong number of stops");
    // Take-off after the release and any wait on the start pad.
    double t = schedule.at("release_s").get<double>() + schedule.at("start_wait_s").get<double>(), soc = 1.0;
    for (std::size_t k = 0; k < legs.size(); ++k) {
      if (k > 0) {
        const auto& stop = stops.at(k - 1);
        if (stop.at("hangar") != seq[k]) problems.push_back("mission " + id + ": stop at the wrong hangar");
        if (std::fabs(stop.at("arrive_s").get<double>() - t) > 1e-6) problems.push_back("mission " + id + ": arrival time");
        if (std::fabs(stop.at("soc_arrive").get<double>() - soc) > 1e-9) problems.push_back("mission " + id + ": arrival SOC");
        soc = stop.at("soc_target");
        t = stop.at("depart_s");
        if (std::fabs(stop.at("arrive_s").get<double>() + stop.at("charge_s").get<double>() + stop.at("wait_s").get<double>() - t) > 1e-6)
          problems.push_back("mission " + id + ": a stop's departure is not its arrival, charge and wait");
        if (stop.at("wait_s").get<double>() < 0.0) problems.push_back("mission " + id + ": a negative wait");
      }
      if (soc < 0.0 || soc > 1.0) problems.push_back("mission " + id + ": SOC out of [0, 1]");
      const double d = legs[k].at("length_m");
      soc -= d / range;
      t += d / plan.at("drone").at("speed_mps").get<double>();
      if (soc < -1e-12) problems.push_back("mission " + id + ": leg " + std::to_string(k + 1) + " drains the battery");
    }
    if (std::fabs(schedule.at("arrive_s").get<double>() - t) > 1e-6) problems.push_back("mission " + id + ": goal time");
  }
  return problems;
}

std::string run_command(const std::string& command, int* exit_code) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return output;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

// The test process's folder, removed when that process ends (not by a child forked from it; set
// HANGARPLAN_KEEP_TEST_FILES to keep it for a look).
struct TestFolder {
  pid_t owner = ::getpid();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("hangarplan-test-" + std::to_string(owner));
  ~TestFolder() {
    if (::getpid() != owner || std::getenv("HANGARPLAN_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

}  // namespace

std::string temp_path(const std::string& name) {
  static const TestFolder folder;
  std::filesystem::create_directories(folder.dir);
  return (folder.dir / name).string();
}

}  // namespace hp::test
