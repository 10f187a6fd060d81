#include "viewer_benchmark.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench_support.h"
#include "hangarplan/data/export.h"
#include "hangarplan/data/plan_reader.h"
#include "hangarplan/geometry/errors.h"
#include "planner_benchmark.h"

namespace hp {
namespace {

// The page's report of its first frame, from the DOM Chromium dumps.
double first_frame_ms(const std::string& chromium, const std::string& html) {
  const std::string dom = output_of(chromium + " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --no-first-run 'file://" +
                                    html + "#test=0' --dump-dom 2>/dev/null");
  const std::string key = "\"first_frame_ms\":";
  const std::size_t at = dom.find(key);
  if (at == std::string::npos) throw InfeasibleError("the viewer page reported no first frame: is Chromium working?");
  return std::stod(dom.substr(at + key.size()));
}

}  // namespace

int run_viewer_benchmark(const std::string& plan_file, int repeats, std::ostream& out) {
  std::string chromium;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(path)) chromium = path;
  if (chromium.empty()) throw InfeasibleError("--viewer needs Debian's chromium (scripts/install-deps.sh installs it)");
  const PlanDoc plan = read_plan(plan_file);
  const std::string html = std::filesystem::absolute(std::filesystem::temp_directory_path() / "hangarplan-bench-viewer.html").string();
  const double t0 = now_s();
  write_export(plan, ExportFormat::html, html);
  const double export_s = now_s() - t0;
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) ms.push_back(first_frame_ms(chromium, html));
  nlohmann::ordered_json doc = {{"plan", plan_file},
                                {"html_bytes", std::filesystem::file_size(html)},
                                {"export_s", export_s},
                                {"first_frame_ms_median", median(ms)},
                                {"first_frame_ms", ms},
                                {"browser", chromium + " --headless (software WebGL)"}};
  std::filesystem::remove(html);
  out << doc.dump(1) << "\n";
  return 0;
}

}  // namespace hp
