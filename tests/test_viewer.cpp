// The HTML viewer in a real browser (headless Chromium): the page of the paper plan and of the NYC
// fleet plan reports, at fixed times, the drones in flight and on pads and where they are; the test
// works the same out from plan.json on its own and compares. A screenshot must not be blank.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "support/browser.h"
#include "support/city_data.h"
#include "support/plan_check.h"
#include "support/png_image.h"

using namespace hp;
using json = nlohmann::json;

namespace {

const std::string kCli = HANGARPLAN_CLI;

struct Drone {
  std::string mission;
  bool flying = false;
  double x = 0, y = 0, z = 0;
};

// Where every mission's drone is at t, from plan.json alone: in flight inside a leg's time span
// (linearly between its timed waypoints), else on the pad it stands on, from its release until it
// has stood on its goal for goal_dwell_s (or to the end).
std::vector<Drone> drones_at(const json& plan, double t) {
  std::map<std::string, json> hangars;
  for (const auto& h : plan.at("hangars")) hangars[h.at("id")] = h;
  const json& dwell = plan.at("fleet").at("goal_dwell_s");
  std::vector<Drone> out;
  for (const auto& m : plan.at("missions")) {
    const auto& legs = m.at("legs");
    if (t < m.at("release_s").get<double>()) continue;
    std::optional<Drone> d;
    std::string on = legs[0].at("from");
    for (const auto& leg : legs) {
      const auto& ts = leg.at("times_s");
      const auto& w = leg.at("waypoints_m");
      if (t >= ts.back().get<double>()) on = leg.at("to");
      if (t <= ts.front().get<double>() || t >= ts.back().get<double>()) continue;
      for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
        const double t0 = ts[k], t1 = ts[k + 1];
        if (t < t0 || t > t1) continue;
        const double u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
        d = Drone{m.at("id"), true, w[k][0].get<double>() + u * (w[k + 1][0].get<double>() - w[k][0].get<double>()),
                  w[k][1].get<double>() + u * (w[k + 1][1].get<double>() - w[k][1].get<double>()),
                  w[k][2].get<double>() + u * (w[k + 1][2].get<double>() - w[k][2].get<double>())};
        break;
      }
    }
    const double landed = legs.back().at("times_s").back();
    if (!d && !dwell.is_null() && t >= landed + dwell.get<double>()) continue;
    if (!d) {
      const auto& h = hangars.at(on);
      d = Drone{m.at("id"), false, h.at("x_m"), h.at("y_m"), h.at("z_m")};
    }
    out.push_back(*d);
  }
  std::sort(out.begin(), out.end(), [](const Drone& a, const Drone& b) { return a.mission < b.mission; });
  return out;
}

// Times through the plan that no take-off, landing or release is within a second of.
std::vector<double> sample_times(const json& plan, int count) {
  std::vector<double> events;
  double end = 0.0;
  for (const auto& m : plan.at("missions")) {
    events.push_back(m.at("release_s"));
    for (const auto& leg : m.at("legs")) {
      events.push_back(leg.at("times_s").front());
      events.push_back(leg.at("times_s").back());
      end = std::max(end, leg.at("times_s").back().get<double>());
    }
  }
  std::vector<double> out;
  for (int k = 0; k < count; ++k) {
    double t = std::floor(end * (k + 0.5) / count) + 0.25;
    while (std::any_of(events.begin(), events.end(), [&](double e) { return std::fabs(e - t) < 1.0; })) t += 1.0;
    out.push_back(t);
  }
  return out;
}

void check_page(const std::string& chromium, const std::string& plan_path, const std::string& name, std::size_t max_bytes) {
  const std::string html = test::temp_path(name + ".html");
  int code = -1;
  const std::string log = test::run_command(kCli + " export " + plan_path + " --format html -o " + html, &code);
  INFO(log);
  REQUIRE(code == 0);
  CHECK(std::filesystem::file_size(html) < max_bytes);
  CHECK(test::read_text(html).find("http") == std::string::npos);  // nothing to fetch: the page is the file
  const json plan = json::parse(test::read_text(plan_path));
  const std::vector<double> times = sample_times(plan, 12);
  std::string fragment = "test=";
  for (double t : times) fragment += (fragment.size() > 5 ? "," : "") + std::to_string(t);
  const std::string dom = test::dump_dom(chromium, html, fragment);
  const std::string text = test::element_text(dom, "hp-report");
  INFO(dom.substr(0, 400));
  REQUIRE_FALSE(text.empty());
  const json report = json::parse(text);
  REQUIRE(report.at("states").size() == times.size());
  std::size_t flying_seen = 0, on_pads_seen = 0;
  for (const auto& s : report.at("states")) {
    const double t = s.at("t");
    const std::vector<Drone> expected = drones_at(plan, t);
    INFO("t = " << t);
    std::size_t flying = 0;
    for (const Drone& d : expected) flying += d.flying;
    CHECK(s.at("in_flight") == flying);
    CHECK(s.at("on_pads") == expected.size() - flying);
    flying_seen += flying;
    on_pads_seen += expected.size() - flying;
    REQUIRE(s.at("drones").size() == expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const auto& got = s.at("drones")[k];
      INFO("mission " << expected[k].mission);
      CHECK(got.at("mission") == expected[k].mission);
      CHECK(got.at("state") == (expected[k].flying ? "flight" : "pad"));
      CHECK(std::hypot(got.at("x").get<double>() - expected[k].x, got.at("y").get<double>() - expected[k].y) < 0.01);
      CHECK(std::fabs(got.at("z").get<double>() - expected[k].z) < 0.01);
    }
  }
  CHECK(flying_seen > 0);  // the sample times see drones in the air and on pads
  CHECK(on_pads_seen > 0);
  // A screenshot at one of those times, with a mission selected: not a blank page.
  const std::string png = test::temp_path(name + ".png");
  REQUIRE(test::screenshot(chromium, html, "t=" + std::to_string(times[times.size() / 2]) + "&select=" + plan.at("missions")[0].at("id").get<std::string>(),
                           png, 1200, 760));
  const auto image = test::read_png(png);
  REQUIRE(image);
  CHECK(image->width == 1200);
  CHECK(image->share_off_background() > 0.05);
}

}  // namespace

TEST_CASE("the HTML viewer of the paper plan shows in Chromium what plan.json says, at every sampled time", "[cli][export][html][browser]") {
  const auto chromium = test::chromium_or_skip();
  if (!chromium) return;
  const std::string plan = test::temp_path("viewer-paper.plan.json");
  int code = -1;
  test::run_command(kCli + " plan " + std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json -o " + plan, &code);
  REQUIRE(code == 0);
  check_page(*chromium, plan, "viewer-paper", 5u << 20);
}

TEST_CASE("the HTML viewer of the NYC fleet plan (the city's triangles in it) shows in Chromium what plan.json says", "[cli][export][html][browser][city]") {
  const auto chromium = test::chromium_or_skip();
  if (!chromium) return;
  const auto folder = test::city_or_skip("nyc_midtown_east");
  if (!folder) return;
  const std::string plan = test::temp_path("viewer-nyc.plan.json");
  int code = -1;
  test::run_command(kCli + " plan " + test::nyc_midtown_east_scenario(*folder, "nyc_midtown_east_fleet.json") + " -o " + plan + " --cache-dir " +
                        test::temp_path("nyc-cache"),
                    &code);
  REQUIRE(code == 0);
  check_page(*chromium, plan, "viewer-nyc", 20u << 20);
}

TEST_CASE("the viewer of an isolated plan says what check finds, lists it, and a click on a violation moves the clock there", "[cli][export][html][browser]") {
  const auto chromium = test::chromium_or_skip();
  if (!chromium) return;
  const std::string plan = test::temp_path("viewer-isolated.plan.json"), report = test::temp_path("viewer-isolated.check.json");
  const std::string html = test::temp_path("viewer-isolated.html");
  int code = -1;
  test::run_command(kCli + " plan " + std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json --isolated -o " + plan, &code);
  REQUIRE(code == 0);
  test::run_command(kCli + " check " + plan + " --json " + report, &code);
  REQUIRE(code == 1);
  test::run_command(kCli + " export " + plan + " --format html -o " + html, &code);
  REQUIRE(code == 0);
  const json check = json::parse(test::read_text(report));
  const auto& violations = check.at("violations");
  REQUIRE(violations.size() == 4);
  std::set<std::string> flagged;
  for (const auto& v : violations)
    for (const auto& m : v.at("missions")) flagged.insert(m);
  for (std::size_t k = 0; k < violations.size(); ++k) {
    INFO("violation " << k);
    const json page = json::parse(test::element_text(test::dump_dom(*chromium, html, "click=" + std::to_string(k)), "hp-report"));
    CHECK(page.at("check") == "Isolated plan: each mission planned as if alone. 4 violations: 3 pad, 1 separation");
    CHECK(page.at("violations_listed") == 4);
    CHECK(page.at("flagged") == flagged.size());
    // The clock at the violation's time (a pad's just inside its overlap), its first mission selected
    // and both drones found there.
    CHECK(page.at("clock_s").get<double>() == Approx(violations[k].at("time_s").get<double>()).margin(0.002));
    CHECK(page.at("selected") == violations[k].at("missions")[0]);
    CHECK(page.at("pair") == violations[k].at("missions"));
  }
}

TEST_CASE("the viewer of a fleet plan says it is clean and why each mission is late or early, with labels decluttered and heights exaggerated", "[cli][export][html][browser]") {
  const auto chromium = test::chromium_or_skip();
  if (!chromium) return;
  const std::string fleet = test::temp_path("viewer-fleet40.plan.json"), html = test::temp_path("viewer-fleet40.html");
  int code = -1;
  test::run_command(kCli + " plan " + std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper_fleet40.json -o " + fleet, &code);
  REQUIRE(code == 0);
  test::run_command(kCli + " export " + fleet + " --format html -o " + html, &code);
  REQUIRE(code == 0);
  const json plan = json::parse(test::read_text(fleet));
  const json page = json::parse(test::element_text(test::dump_dom(*chromium, html, "test=60"), "hp-report"));
  CHECK(page.at("check") == "Clean: hangarplan check finds no violation.");
  CHECK(page.at("violations_listed") == 0);
  CHECK(page.at("flagged") == 0);
  // 70 hangars on a 100 km map: not every label fits, none drawn over another (the page counts those drawn).
  CHECK(page.at("hangar_labels").get<int>() > 10);
  CHECK(page.at("hangar_labels").get<std::size_t>() < plan.at("hangars").size());
  // The 30 m layers of a 100 km map are a hair apart at 1x: the 3-D view's default stretches heights.
  CHECK(page.at("exaggeration").get<int>() >= 20);
  // Each mission's reason against plan.json: a route that differs from its route alone names the
  // hangars it left out; a wait beyond charging names its hangar; the same route and no wait says so.
  std::map<std::string, std::string> why;
  for (const auto& w : page.at("why_all")) why[w[0]] = w[1];
  int rerouted = 0, same = 0;
  for (const auto& m : plan.at("missions")) {
    const std::string id = m.at("id");
    INFO("mission " << id << ": " << why.at(id));
    REQUIRE_FALSE(m.at("alone").is_null());
    const auto& alone = m.at("alone").at("hangar_sequence");
    std::set<std::string> now(m.at("hangar_sequence").begin(), m.at("hangar_sequence").end());
    std::vector<std::string> left;
    for (const auto& h : alone)
      if (!now.count(h)) left.push_back(h);
    if (!left.empty()) {
      ++rerouted;
      CHECK_THAT(why.at(id), Catch::Contains("re-routed round " + left.front()));
    }
    bool waited = m.at("schedule").at("start_wait_s").get<double>() > 0.05;
    for (const auto& s : m.at("schedule").at("stops"))
      if (s.at("wait_s").get<double>() > 0.05) {
        waited = true;
        CHECK_THAT(why.at(id), Catch::Contains("at " + s.at("hangar").get<std::string>() + " beyond charging"));
      }
    if (left.empty() && !waited && alone == m.at("hangar_sequence") && m.at("alone").at("layer_m") == m.at("layer_m")) {
      ++same;
      CHECK_THAT(why.at(id), Catch::Contains("the same route, no wait beyond charging"));
    }
  }
  CHECK(rerouted > 3);
  CHECK(same > 3);
}
