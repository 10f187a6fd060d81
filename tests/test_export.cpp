#include <catch2/catch.hpp>

#include <GeographicLib/LocalCartesian.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "hangarplan/data/geoid.h"
#include "hangarplan/data/utc_time.h"
#include "support/plan_check.h"

using namespace hp;

namespace {

const std::string kCli = HANGARPLAN_CLI;

// "-at-20260101THHMMSSZ" for a take-off t seconds after the default epoch (2026-01-01T00:00:00Z), within its first day.
std::string takeoff_suffix(double t) {
  const long long s = std::llround(t * 1000.0) / 1000;
  REQUIRE(s < 86400);
  char b[40];
  std::snprintf(b, sizeof b, "-at-20260101T%02lld%02lld%02lldZ", s / 3600, s / 60 % 60, s % 60);
  return b;
}
const std::string kPaper = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper.json";

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// A minimal XML well-formedness check: every tag closed in order, attributes quoted, one root.
bool well_formed_xml(const std::string& text, std::string& why) {
  std::vector<std::string> stack;
  int roots = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '<') continue;
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return why = "unclosed tag", false;
    const std::string tag = text.substr(i + 1, end - i - 1);
    i = end;
    if (tag.empty()) return why = "empty tag", false;
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (std::count(tag.begin(), tag.end(), '"') % 2) return why = "unbalanced quotes in <" + tag + ">", false;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return why = "mismatched </" + tag.substr(1) + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (stack.empty()) ++roots;
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  return roots == 1 || (why = "not one root element", false);
}

// Checks that text is well-formed XML, naming it and what is wrong otherwise.
void check_well_formed(const std::string& text, const std::string& name) {
  std::string why;
  const bool ok = well_formed_xml(text, why);
  INFO(name << ": " << why);
  CHECK(ok);
}

struct Fixture {
  std::string dir = test::temp_path("export");
  std::string plan_file = dir + "/plan.json";
  nlohmann::json plan;
  double lat0 = 31.2304, lon0 = 121.4737, alt0 = 0.0;  // where the grid plan is placed (export --origin)
  GeographicLib::LocalCartesian frame{lat0, lon0, 0.0};
  Egm96Geoid geoid;

  Fixture() {
    std::filesystem::create_directories(dir);
    int code = -1;
    if (!std::filesystem::exists(plan_file)) test::run_command(kCli + " plan " + kPaper + " -o " + plan_file, &code);
    plan = nlohmann::json::parse(test::read_text(plan_file));
  }
  std::string run(const std::string& format, const std::string& out) {
    int code = -1;
    const std::string log = test::run_command(kCli + " export " + plan_file + " --format " + format + " -o " + out + " --origin 31.2304,121.4737,0", &code);
    INFO(log);
    REQUIRE(code == 0);
    return log;
  }
  // Exports in an XML format and returns the text, checked to be well-formed.
  std::string exported_xml(const std::string& format, const std::string& out) {
    run(format, out);
    const std::string text = test::read_text(out);
    check_well_formed(text, out);
    return text;
  }
  // The expected WGS84 position of a plan point, computed here with GeographicLib directly; alt is
  // AMSL, or with ellipsoidal, above the ellipsoid.
  void expect(const nlohmann::json& p, double lon, double lat, double alt, bool ellipsoidal = false) {
    double elat, elon, h;
    frame.Reverse(p[0].get<double>(), p[1].get<double>(), 0.0, elat, elon, h);
    CHECK(lat == Approx(elat).margin(1e-7));
    CHECK(lon == Approx(elon).margin(1e-7));
    const double n = ellipsoidal ? geoid.geoid_height_m(elat, elon) : 0.0;
    CHECK(alt == Approx(alt0 + p[2].get<double>() + n).margin(0.01));
    // And back to the local frame.
    double x, y, z, hh = h;
    frame.Forward(lat, lon, hh, x, y, z);
    CHECK(x == Approx(p[0].get<double>()).margin(0.01));
    CHECK(y == Approx(p[1].get<double>()).margin(0.01));
  }
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, sep)) out.push_back(field);
  return out;
}

}  // namespace

TEST_CASE("GeoJSON round trip: every waypoint within 1e-7 degrees and 0.01 m, heights above the ellipsoid", "[export]") {
  Fixture f;
  f.run("geojson", f.dir + "/plan.geojson");
  const auto doc = nlohmann::json::parse(test::read_text(f.dir + "/plan.geojson"));
  CHECK(doc.at("type") == "FeatureCollection");
  std::size_t legs = 0, hangars = 0;
  for (const auto& feature : doc.at("features")) {
    const auto& props = feature.at("properties");
    if (props.at("kind") == "hangar") {
      ++hangars;
      continue;
    }
    const auto& mission = *std::find_if(f.plan.at("missions").begin(), f.plan.at("missions").end(),
                                        [&](const auto& m) { return m.at("id") == props.at("mission"); });
    const auto& waypoints = mission.at("legs")[props.at("leg").get<int>() - 1].at("waypoints_m");
    const auto& coordinates = feature.at("geometry").at("coordinates");
    REQUIRE(coordinates.size() == waypoints.size());
    for (std::size_t k = 0; k < waypoints.size(); ++k) f.expect(waypoints[k], coordinates[k][0], coordinates[k][1], coordinates[k][2], true);
    CHECK(props.at("layer_m") == mission.at("layer_m"));
    ++legs;
  }
  std::size_t plan_legs = 0;
  for (const auto& m : f.plan.at("missions")) plan_legs += m.at("legs").size();
  CHECK(legs == plan_legs);
  CHECK(hangars == f.plan.at("hangars").size());
}

TEST_CASE("KML round trip: a placemark per mission with absolute altitudes", "[export]") {
  Fixture f;
  const std::string kml = f.exported_xml("kml", f.dir + "/plan.kml");
  std::size_t at = 0;
  for (const auto& m : f.plan.at("missions")) {
    at = kml.find("<LineString><altitudeMode>absolute</altitudeMode><coordinates>", at);
    REQUIRE(at != std::string::npos);
    const std::size_t begin = kml.find("<coordinates>", at) + 13, end = kml.find("</coordinates>", begin);
    std::vector<nlohmann::json> waypoints;
    for (std::size_t k = 0; k < m.at("legs").size(); ++k)
      for (std::size_t i = (k == 0 ? 0 : 1); i < m.at("legs")[k].at("waypoints_m").size(); ++i) waypoints.push_back(m.at("legs")[k].at("waypoints_m")[i]);
    const auto lines = split(kml.substr(begin, end - begin), '\n');
    std::vector<std::string> coordinates;
    for (const auto& l : lines)
      if (!l.empty()) coordinates.push_back(l);
    REQUIRE(coordinates.size() == waypoints.size());
    for (std::size_t k = 0; k < waypoints.size(); ++k) {
      const auto v = split(coordinates[k], ',');
      f.expect(waypoints[k], std::stod(v[0]), std::stod(v[1]), std::stod(v[2]));
    }
    at = end;
  }
}

TEST_CASE("QGC plans: one per flight, every required key, TAKEOFF, WAYPOINT..., LAND", "[export]") {
  Fixture f;
  const std::string out = f.dir + "/qgc";
  f.run("qgc", out);
  std::size_t flights = 0;
  for (const auto& m : f.plan.at("missions"))
    for (std::size_t k = 0; k < m.at("legs").size(); ++k) {
      const auto& leg = m.at("legs")[k];
      const double takeoff = leg.at("times_s")[0];
      const std::string name = "mission-" + m.at("id").get<std::string>() + "-leg-" + std::to_string(k + 1) + "-" +
                               leg.at("from").get<std::string>() + "-" + leg.at("to").get<std::string>() + takeoff_suffix(takeoff) + ".plan";
      const auto doc = nlohmann::json::parse(test::read_text(out + "/" + name));
      ++flights;
      CHECK(doc.at("hangarplan").at("takeoff_s") == takeoff);
      CHECK(doc.at("hangarplan").at("takeoff_utc").get<std::string>().rfind("2026-01-01T", 0) == 0);
      // The climb and descent rates the times assume, and the parameters that set them on each autopilot.
      const double v = f.plan.at("drone").at("speed_mps");
      CHECK(doc.at("hangarplan").at("climb_mps") == v);
      CHECK(doc.at("hangarplan").at("descent_mps") == v);
      CHECK(doc.at("hangarplan").at("vehicle_parameters").at("ArduPilot").at("WPNAV_SPEED_UP").get<double>() == Approx(100.0 * v));
      CHECK(doc.at("hangarplan").at("vehicle_parameters").at("PX4").at("MPC_Z_V_AUTO_DN") == v);
      CHECK(doc.at("fileType") == "Plan");
      CHECK(doc.at("version") == 1);
      CHECK(doc.contains("groundStation"));
      CHECK(doc.at("geoFence").at("circles").empty());
      CHECK(doc.at("geoFence").at("polygons").empty());
      CHECK(doc.at("rallyPoints").at("points").empty());
      const auto& mission = doc.at("mission");
      for (const char* key : {"cruiseSpeed", "firmwareType", "hoverSpeed", "vehicleType", "version", "globalPlanAltitudeMode"})
        CHECK(mission.contains(key));
      const auto& w = leg.at("waypoints_m");
      const auto& home = mission.at("plannedHomePosition");
      f.expect(w[0], home[1], home[0], home[2]);
      // The delay until the take-off's UTC time of day, the take-off, the planned ground speed, the
      // waypoints, the landing.
      const auto& all = mission.at("items");
      REQUIRE(all.size() == w.size() + 1);
      const auto& delay = all[0];
      CHECK(delay.at("command") == 93);
      CHECK(delay.at("frame") == 2);
      const std::string utc = utc_after("2026-01-01T00:00:00Z", takeoff);
      CHECK(delay.at("params")[0] == -1);
      CHECK(delay.at("params")[1] == std::stoi(utc.substr(11, 2)));
      CHECK(delay.at("params")[2] == std::stoi(utc.substr(14, 2)));
      CHECK(delay.at("params")[3].get<double>() == Approx(std::stod(utc.substr(17, 6))));
      const auto& speed = all[2];
      CHECK(speed.at("command") == 178);
      CHECK(speed.at("frame") == 2);
      CHECK(speed.at("params")[0] == 1);  // ground speed
      CHECK(speed.at("params")[1] == f.plan.at("drone").at("speed_mps"));
      CHECK(speed.at("params")[2] == -1);
      nlohmann::json items = nlohmann::json::array();
      for (std::size_t i = 0; i < all.size(); ++i)
        if (i != 0 && i != 2) items.push_back(all[i]);
      REQUIRE(items.size() == w.size() - 1);
      CHECK(items.front().at("command") == 22);
      CHECK(items.back().at("command") == 21);
      for (std::size_t i = 1; i + 1 < items.size(); ++i) CHECK(items[i].at("command") == 16);
      for (std::size_t i = 0; i < items.size(); ++i) {
        const auto& item = items[i];
        CHECK(item.at("type") == "SimpleItem");
        CHECK(item.at("frame") == 3);
        CHECK(item.at("AltitudeMode") == 1);
        const double relative = item.at("params")[6];
        CHECK(relative == Approx(w[i + 1][2].get<double>() - w[0][2].get<double>()).margin(0.01));
        f.expect(w[i + 1], item.at("params")[5], item.at("params")[4], relative + w[0][2].get<double>());
      }
    }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) files += e.path().extension() == ".plan";
  CHECK(files == flights);
}

TEST_CASE("MAVLink WPL: tab-separated, lat in P5 and lon in P6, home first", "[export]") {
  Fixture f;
  const std::string out = f.dir + "/wpl";
  f.run("wpl", out);
  const auto& m = f.plan.at("missions")[0];
  const auto& leg = m.at("legs")[0];
  const std::string name = "mission-" + m.at("id").get<std::string>() + "-leg-1-" + leg.at("from").get<std::string>() + "-" +
                           leg.at("to").get<std::string>() + takeoff_suffix(leg.at("times_s")[0]) + ".waypoints";
  const auto lines = split(test::read_text(out + "/" + name), '\n');
  // Home, the delay until take-off, the take-off, the speed, the waypoints, the landing.
  REQUIRE(lines.size() == leg.at("waypoints_m").size() + 3);
  CHECK(lines[0] == "QGC WPL 110");
  std::vector<std::vector<std::string>> places;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto v = split(lines[i], '\t');
    REQUIRE(v.size() == 12);
    CHECK(std::stoi(v[0]) == static_cast<int>(i - 1));
    if (i == 2 || i == 4) continue;
    places.push_back(v);
  }
  const auto delay = split(lines[2], '\t'), speed = split(lines[4], '\t');
  CHECK(delay[3] == "93");
  CHECK(delay[2] == "2");
  const std::string utc = utc_after("2026-01-01T00:00:00Z", leg.at("times_s")[0]);
  CHECK(std::stod(delay[4]) == -1.0);
  CHECK(std::stod(delay[5]) == std::stoi(utc.substr(11, 2)));
  CHECK(std::stod(delay[6]) == std::stoi(utc.substr(14, 2)));
  CHECK(std::stod(delay[7]) == Approx(std::stod(utc.substr(17, 6))).margin(1e-3));
  CHECK(speed[3] == "178");
  CHECK(std::stod(speed[4]) == 1.0);
  CHECK(std::stod(speed[5]) == Approx(f.plan.at("drone").at("speed_mps").get<double>()));
  REQUIRE(places.size() == leg.at("waypoints_m").size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    const auto& v = places[i];
    const auto& w = leg.at("waypoints_m")[i];
    const double home_z = leg.at("waypoints_m")[0][2];
    const double alt = std::stod(v[10]) + (i == 0 ? 0.0 : home_z);
    f.expect(w, std::stod(v[9]), std::stod(v[8]), alt);
    CHECK(std::isnan(std::stod(v[7])));  // yaw: keep the heading, as the .plan's null
  }
  CHECK(places[1][3] == "22");
  CHECK(places.back()[3] == "21");
  // Every flight file, read as MAVWPLoader reads one (the header, then 12 tab-separated fields a
  // line): its take-off time (93) before the take-off (22) and its speed (178) after it.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    if (e.path().extension() != ".waypoints") continue;
    ++files;
    INFO(e.path().filename());
    const auto rows = split(test::read_text(e.path().string()), '\n');
    REQUIRE(rows.size() >= 5);
    CHECK(rows[0] == "QGC WPL 110");
    for (std::size_t i = 1; i < rows.size(); ++i) CHECK(split(rows[i], '\t').size() == 12);
    CHECK(split(rows[2], '\t')[3] == "93");
    CHECK(split(rows[3], '\t')[3] == "22");
    CHECK(split(rows[4], '\t')[3] == "178");
  }
  std::size_t flights = 0;
  for (const auto& mission : f.plan.at("missions")) flights += mission.at("legs").size();
  CHECK(files == flights);
}

TEST_CASE("CSV, SVG and glTF: one row per waypoint, one route element per mission, a scene that re-imports", "[export]") {
  Fixture f;
  f.run("csv", f.dir + "/plan.csv");
  const auto rows = split(test::read_text(f.dir + "/plan.csv"), '\n');
  std::size_t waypoints = 0;
  for (const auto& m : f.plan.at("missions"))
    for (const auto& leg : m.at("legs")) waypoints += leg.at("waypoints_m").size();
  CHECK(rows.size() == waypoints + 1);
  CHECK(rows[0] == "mission,leg,index,x_m,y_m,z_m,lat,lon,alt_amsl_m,time_s,time_utc");
  // Each row's UTC time is its seconds after the epoch.
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto v = split(rows[r], ',');
    REQUIRE(v.size() == 11);
    CHECK(v[10] == utc_after("2026-01-01T00:00:00Z", std::stod(v[9])).substr(0, v[10].size()));
  }

  const std::string svg = f.exported_xml("svg", f.dir + "/plan.svg");
  CHECK(occurrences(svg, "class=\"route\"") == f.plan.at("missions").size());
  for (const char* part : {"id=\"legend\"", "id=\"scale-bar\"", "id=\"north-arrow\"", "id=\"buildings\"", "id=\"hangars\"", "id=\"height-legend\"",
                           "120 m and more"})
    CHECK(svg.find(part) != std::string::npos);
  // Mission labels as the missions are named.
  for (const auto& m : f.plan.at("missions")) CHECK(svg.find(">" + m.at("id").get<std::string>() + "</text>") != std::string::npos);
  const std::string soc = test::read_text(f.dir + "/plan-soc.svg");
  check_well_formed(soc, "plan-soc.svg");
  CHECK(occurrences(soc, "class=\"soc\"") == f.plan.at("missions").size());
  // Time ticks (the paper's missions take about 5 h: a tick an hour), and the legend inside the picture.
  CHECK(occurrences(soc, "class=\"tick\"") >= 5);
  const double width = std::stod(soc.substr(soc.find("width=\"") + 7));
  for (std::size_t at = soc.find(">mission "); at != std::string::npos; at = soc.find(">mission ", at + 1)) {
    const std::size_t x = soc.rfind("x=\"", at);
    const std::size_t end = soc.find('<', at);
    CHECK(std::stod(soc.substr(x + 3)) + 6.5 * static_cast<double>(end - at) <= width);
  }

  for (const std::string format : {"glb", "gltf"}) {
    const std::string path = f.dir + "/plan." + format;
    f.run(format, path);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);
    REQUIRE(scene);
    std::set<std::string> names;
    for (unsigned k = 0; k < scene->mNumMeshes; ++k) names.insert(scene->mMeshes[k]->mName.C_Str());
    CHECK(names.count("world") == 1);
    for (const auto& m : f.plan.at("missions")) CHECK(names.count("route-" + m.at("id").get<std::string>()) == 1);
    // A tube (12 triangles) per distinct segment: the descent onto a stop and the climb out of it once.
    for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
      const std::string name = scene->mMeshes[k]->mName.C_Str();
      if (name.rfind("route-", 0) != 0) continue;
      const auto& mission = *std::find_if(f.plan.at("missions").begin(), f.plan.at("missions").end(),
                                          [&](const nlohmann::json& m) { return "route-" + m.at("id").get<std::string>() == name; });
      std::set<std::pair<std::string, std::string>> segments;
      for (const auto& leg : mission.at("legs"))
        for (std::size_t i = 1; i < leg.at("waypoints_m").size(); ++i)
          segments.insert(std::minmax(leg.at("waypoints_m")[i - 1].dump(), leg.at("waypoints_m")[i].dump()));
      CHECK(scene->mMeshes[k]->mNumFaces == 12 * segments.size());
    }
  }
  // The .gltf (its .bin beside it): double-sided materials, no extension declared that nothing uses,
  // route tubes wide enough to see, with what they stand for in their extras.
  const auto gltf = nlohmann::json::parse(test::read_text(f.dir + "/plan.gltf"));
  CHECK(std::filesystem::exists(f.dir + "/plan.bin"));
  CHECK_FALSE(gltf.contains("extensionsUsed"));
  for (const auto& m : gltf.at("materials")) CHECK(m.at("doubleSided") == true);
  int routes = 0;
  for (const auto& n : gltf.at("nodes"))
    if (n.at("name").get<std::string>().rfind("route-", 0) == 0) {
      ++routes;
      CHECK(n.at("extras").at("tube_width_m").get<double>() == 15.0);  // 0.2 % of the paper's 100 km map, but half its 30 m layer spacing
      CHECK(n.at("extras").contains("drone_radius_m"));
    }
  CHECK(routes == static_cast<int>(f.plan.at("missions").size()));
}

TEST_CASE("export refuses a plan with an unverified leg and writes nothing", "[export][errors]") {
  Fixture f;
  auto bad = f.plan;
  bad["missions"][1]["legs"][2]["verified"]["collision_free"] = false;
  const std::string file = f.dir + "/unverified.json";
  std::ofstream(file) << bad.dump();
  for (const std::string format : {"geojson", "qgc"}) {
    const std::string out = f.dir + "/refused." + format;
    std::filesystem::remove_all(out);
    int code = -1;
    const std::string log = test::run_command(kCli + " export " + file + " --format " + format + " -o " + out, &code);
    CHECK(code == 2);
    CHECK_THAT(log, Catch::Contains("missions[1].legs[2].verified.collision_free") && Catch::Contains("not verified"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  int code = -1;
  test::run_command(kCli + " export " + f.plan_file + " --format shp -o " + f.dir + "/x.shp", &code);
  CHECK(code == 2);
}

TEST_CASE("a mesh plan exports its city as the picture and the scene", "[export][mesh]") {
  const std::string dir = test::temp_path("export-demo");
  int code = -1;
  test::run_command(kCli + " demo --dir " + dir + " --cache-dir " + test::temp_path("export-cache"), &code);
  REQUIRE(code == 0);
  test::run_command(kCli + " export " + dir + "/plan.json --format svg -o " + dir + "/city.svg", &code);
  CHECK(code == 0);
  const std::string svg = test::read_text(dir + "/city.svg");
  CHECK(svg.find("<polygon") != std::string::npos);  // roofs
  // Painted lowest first: the greys get darker (or stay) along the file.
  int last = 256, polygons = 0;
  bool ordered = true;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) {
    const std::size_t fill = svg.find("fill=\"#", at);
    const int level = std::stoi(svg.substr(fill + 7, 2), nullptr, 16);
    ordered = ordered && level <= last;
    last = level;
    ++polygons;
  }
  CHECK(polygons > 100);
  CHECK(ordered);
  test::run_command(kCli + " export " + dir + "/plan.json --format glb -o " + dir + "/city.glb", &code);
  CHECK(code == 0);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir + "/city.glb", 0);
  REQUIRE(scene);
  CHECK(scene->mNumMeshes == 1 + 4);
}

TEST_CASE("a grid scenario's origin reaches the exports, and CSV quotes ids with commas", "[export]") {
  auto scenario = nlohmann::json::parse(test::read_text(kPaper));
  scenario["world"]["origin"] = {{"lat", 52.0}, {"lon", 4.36}, {"alt_m", 2.5}};
  scenario["missions"][0]["id"] = "north, then \"west\"";
  const std::string dir = test::temp_path("origin");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/scenario.json") << scenario.dump();
  int code = -1;
  test::run_command(kCli + " plan " + dir + "/scenario.json -o " + dir + "/plan.json", &code);
  REQUIRE(code == 0);
  const auto plan = nlohmann::json::parse(test::read_text(dir + "/plan.json"));
  CHECK(plan.at("world").at("origin").at("lat") == 52.0);
  const std::string log = test::run_command(kCli + " export " + dir + "/plan.json --format geojson -o " + dir + "/plan.geojson", &code);
  CHECK(code == 0);
  CHECK(log.find("no WGS84 origin") == std::string::npos);
  const auto doc = nlohmann::json::parse(test::read_text(dir + "/plan.geojson"));
  GeographicLib::LocalCartesian frame(52.0, 4.36, 0.0);
  const auto& hangar = doc.at("features")[0];
  double lat, lon, h;
  const auto& first = plan.at("hangars")[0];
  frame.Reverse(first.at("x_m").get<double>(), first.at("y_m").get<double>(), 0.0, lat, lon, h);
  CHECK(hangar.at("geometry").at("coordinates")[1].get<double>() == Approx(lat).margin(1e-7));
  // Den Haag: the ellipsoid is 43.5 m below mean sea level there (EGM96), so heights are 43.5 m more.
  CHECK(hangar.at("geometry").at("coordinates")[2].get<double>() == Approx(2.5 + first.at("z_m").get<double>() + 43.5).margin(0.15));
  test::run_command(kCli + " export " + dir + "/plan.json --format csv -o " + dir + "/plan.csv", &code);
  CHECK(code == 0);
  CHECK_THAT(test::read_text(dir + "/plan.csv"), Catch::Contains("\n\"north, then \"\"west\"\"\",1,0,"));
}

TEST_CASE("KML plays the fleet in time: each route has its time span, each drone a track with a time per waypoint", "[export][fleet]") {
  Fixture f;
  const std::string kml = f.exported_xml("kml", f.dir + "/timed.kml");
  std::size_t whens = 0, coords = 0, spans = 0;
  for (std::size_t at = kml.find("<when>"); at != std::string::npos; at = kml.find("<when>", at + 1)) ++whens;
  for (std::size_t at = kml.find("<gx:coord>"); at != std::string::npos; at = kml.find("<gx:coord>", at + 1)) ++coords;
  for (std::size_t at = kml.find("<TimeSpan>"); at != std::string::npos; at = kml.find("<TimeSpan>", at + 1)) ++spans;
  std::size_t waypoints = 0;
  for (const auto& m : f.plan.at("missions"))
    for (const auto& leg : m.at("legs")) waypoints += leg.at("waypoints_m").size();
  CHECK(whens == waypoints);
  CHECK(coords == waypoints);
  CHECK(spans == f.plan.at("missions").size());
  CHECK_THAT(kml, Catch::Contains("xmlns:gx=\"http://www.google.com/kml/ext/2.2\"") && Catch::Contains("<when>2026-01-01T00:00:00.000Z</when>"));
}

TEST_CASE("F3548 volumes: a Volume4D per piece of flight, the buffers of the plan's separation, heights above the ellipsoid",
          "[export][fleet][f3548]") {
  // Without an origin there is no place to file the volumes: refused, nothing written.
  Fixture f;
  int code = -1;
  std::string log = test::run_command(kCli + " export " + f.plan_file + " --format f3548 -o " + f.dir + "/none.json", &code);
  CHECK(code == 2);
  CHECK_THAT(log, Catch::Contains("world.origin"));
  CHECK_FALSE(std::filesystem::exists(f.dir + "/none.json"));

  // The paper's map placed at Midtown Manhattan, its z = 0 at 10 m above mean sea level.
  auto scenario = nlohmann::json::parse(test::read_text(kPaper));
  const double lat0 = 40.7579, lon0 = -73.9690, alt0 = 10.0;
  scenario["world"]["origin"] = {{"lat", lat0}, {"lon", lon0}, {"alt_m", alt0}};
  scenario["fleet"]["time_buffer_s"] = 20.0;  // the volumes' times widened by it
  const std::string dir = test::temp_path("f3548");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/scenario.json") << scenario.dump();
  test::run_command(kCli + " plan " + dir + "/scenario.json -o " + dir + "/plan.json", &code);
  REQUIRE(code == 0);
  log = test::run_command(kCli + " export " + dir + "/plan.json --format f3548 -o " + dir + "/volumes.json", &code);
  INFO(log);
  REQUIRE(code == 0);
  const auto plan = nlohmann::json::parse(test::read_text(dir + "/plan.json"));
  const auto doc = nlohmann::json::parse(test::read_text(dir + "/volumes.json"));
  const double b = doc.at("buffers").at("horizontal_m"), vb = doc.at("buffers").at("vertical_m"), tb = doc.at("buffers").at("time_s");
  CHECK(b == 15.0);
  CHECK(vb == 7.5);
  CHECK(tb == 25.0);
  const auto& intents = doc.at("operational_intents");
  REQUIRE(intents.size() == plan.at("missions").size());
  GeographicLib::LocalCartesian frame(lat0, lon0, 0.0);
  std::size_t circles = 0, polygons = 0;
  for (std::size_t m = 0; m < intents.size(); ++m) {
    const auto& mission = plan.at("missions")[m];
    CHECK(intents[m].at("mission") == mission.at("id"));
    std::size_t e = 0;
    const auto& extents = intents[m].at("extents");
    for (const auto& leg : mission.at("legs"))
      for (std::size_t i = 0; i + 1 < leg.at("waypoints_m").size(); ++i) {
        const auto& wa = leg.at("waypoints_m")[i];
        const auto& wb = leg.at("waypoints_m")[i + 1];
        const double t0 = leg.at("times_s")[i], t1 = leg.at("times_s")[i + 1];
        const int pieces = std::max(1, static_cast<int>(std::ceil((t1 - t0) / 60.0)));
        for (int p = 0; p < pieces; ++p, ++e) {
          REQUIRE(e < extents.size());
          const auto& x = extents[e];
          const auto& v = x.at("volume");
          const double f0 = double(p) / pieces, f1 = double(p + 1) / pieces;
          CHECK(x.at("time_start").at("value") == utc_after(plan.at("epoch_utc").get<std::string>(), t0 + f0 * (t1 - t0) - tb));
          CHECK(x.at("time_end").at("format") == "RFC3339");
          const double z0 = wa[2].get<double>() + f0 * (wb[2].get<double>() - wa[2].get<double>());
          const double z1 = wa[2].get<double>() + f1 * (wb[2].get<double>() - wa[2].get<double>());
          const double lower = v.at("altitude_lower").at("value"), upper = v.at("altitude_upper").at("value");
          CHECK(v.at("altitude_lower").at("reference") == "W84");
          CHECK(upper - lower == Approx(std::fabs(z1 - z0) + 2 * vb).margin(0.02));
          // The ellipsoid lies 28-37 m above mean sea level everywhere within 150 km of Midtown (EGM96).
          const double n = lower - (alt0 + std::min(z0, z1) - vb);
          CHECK(n < -28.0);
          CHECK(n > -37.0);
          const double ax = wa[0].get<double>() + f0 * (wb[0].get<double>() - wa[0].get<double>());
          const double ay = wa[1].get<double>() + f0 * (wb[1].get<double>() - wa[1].get<double>());
          const double bx = wa[0].get<double>() + f1 * (wb[0].get<double>() - wa[0].get<double>());
          const double by = wa[1].get<double>() + f1 * (wb[1].get<double>() - wa[1].get<double>());
          const double run = std::hypot(bx - ax, by - ay);
          if (run < 1e-6) {
            ++circles;
            CHECK(v.at("outline_circle").at("radius").at("value") == b);
            continue;
          }
          ++polygons;
          const double ux = (bx - ax) / run, uy = (by - ay) / run;
          const double corners[4][2] = {{ax - b * ux + b * uy, ay - b * uy - b * ux},
                                        {bx + b * ux + b * uy, by + b * uy - b * ux},
                                        {bx + b * ux - b * uy, by + b * uy + b * ux},
                                        {ax - b * ux - b * uy, ay - b * uy + b * ux}};
          const auto& vertices = v.at("outline_polygon").at("vertices");
          REQUIRE(vertices.size() == 4);
          for (int c = 0; c < 4; ++c) {
            double lat, lon, h;
            frame.Reverse(corners[c][0], corners[c][1], 0.0, lat, lon, h);
            CHECK(vertices[c].at("lat").get<double>() == Approx(lat).margin(1e-7));
            CHECK(vertices[c].at("lng").get<double>() == Approx(lon).margin(1e-7));
          }
        }
      }
    CHECK(e == extents.size());
  }
  CHECK(circles > 0);  // the climbs and descents at the hangars
  CHECK(polygons > 0);
}

TEST_CASE("Khronos' glTF validator finds no error and no warning in the glTF and GLB of a grid plan and a city plan", "[export][gltf]") {
  const std::string validator = std::string(HANGARPLAN_SOURCE_DIR) + "/tools/gltf-validator";
  if (!std::filesystem::exists(validator + "/node_modules/gltf-validator/package.json")) {
    std::cout << "HANGARPLAN-SKIP: gltf-validator is not installed in " << validator << " (scripts/install-deps.sh runs npm ci there)" << std::endl;
    return;
  }
  Fixture f;  // the paper's grid plan
  const std::string demo = test::temp_path("gltf-demo");
  int code = -1;
  test::run_command(kCli + " demo --dir " + demo + " --cache-dir " + test::temp_path("gltf-demo-cache"), &code);
  REQUIRE(code == 0);
  for (const std::string& plan : {f.plan_file, demo + "/plan.json"})
    for (const std::string format : {"gltf", "glb"}) {
      const std::string out = test::temp_path("validated-" + std::to_string(plan.size()) + "." + format);
      test::run_command(kCli + " export " + plan + " --format " + format + " -o " + out, &code);
      REQUIRE(code == 0);
      const std::string log = test::run_command("node " + validator + "/validate.js " + out, &code);
      INFO(plan << " as " << format << ": " << log);
      REQUIRE(code == 0);
      const auto report = nlohmann::json::parse(log);
      CHECK(report.at("numErrors") == 0);
      CHECK(report.at("numWarnings") == 0);
    }
}

TEST_CASE("Every format that places a plan on the earth refuses a plan without an origin, and places it where --origin says", "[export]") {
  Fixture f;
  for (const std::string format : {"geojson", "kml", "csv", "qgc", "wpl", "f3548"}) {
    INFO(format);
    const std::string out = f.dir + "/no-origin-" + format;
    int code = -1;
    std::string log = test::run_command(kCli + " export " + f.plan_file + " --format " + format + " -o " + out, &code);
    CHECK(code == 2);
    CHECK(log.find("world.origin") != std::string::npos);
    CHECK(log.find("--origin LAT,LON[,ALT_M]") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
    log = test::run_command(kCli + " export " + f.plan_file + " --format " + format + " -o " + out + " --origin 31.2304,121.4737,4.5", &code);
    INFO(log);
    CHECK(code == 0);
    CHECK(std::filesystem::exists(out));
  }
  // Heights above the sea that nobody gave are not made up: QGC's home needs ALT_M.
  int code = -1;
  std::string log = test::run_command(kCli + " export " + f.plan_file + " --format qgc -o " + f.dir + "/qgc-no-alt --origin 31.2304,121.4737", &code);
  CHECK(code == 2);
  CHECK(log.find("--origin LAT,LON,ALT_M") != std::string::npos);
  // A map picture needs no place on the earth.
  log = test::run_command(kCli + " export " + f.plan_file + " --format svg -o " + f.dir + "/no-origin.svg", &code);
  CHECK(code == 0);
  // Bad --origin values, named.
  for (const std::string bad : {"121.47,31.23", "31.2", "a,b", "31.2,121.4,7,8", "91,0", "31,181"}) {
    log = test::run_command(kCli + " export " + f.plan_file + " --format geojson -o " + f.dir + "/bad.geojson --origin " + bad, &code);
    INFO(bad << ": " << log);
    CHECK(code == 2);
    CHECK(log.find("--origin") != std::string::npos);
  }
  // A plan with an origin of its own: --origin would move it, and is refused.
  const std::string placed = f.dir + "/placed.json";
  nlohmann::json plan = f.plan;
  plan["world"]["origin"] = {{"lat", 40.7}, {"lon", -74.0}, {"alt_m", 10.0}};
  std::ofstream(placed) << plan.dump();
  log = test::run_command(kCli + " export " + placed + " --format geojson -o " + f.dir + "/placed.geojson --origin 31.2,121.4,0", &code);
  INFO(log);
  CHECK(code == 2);
  CHECK(log.find("an origin of its own") != std::string::npos);
}

TEST_CASE("Every format takes -o the same way: a missing folder is made, a folder or a trailing slash is refused for a file, nothing is left behind", "[export][errors]") {
  Fixture f;
  const std::string root = f.dir + "/outputs";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root + "/existing");
  auto run = [&](const std::string& format, const std::string& out, int* code) {
    return test::run_command("cd " + root + " && " + kCli + " export " + f.plan_file + " --format " + format + " -o " + out + " --origin 31.2,121.4,0", code);
  };
  auto leftovers = [&] {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
      const std::string name = e.path().filename().string();
      if (name.find(".tmp") != std::string::npos || name.find(".old") != std::string::npos || name.rfind(".hangarplan-export", 0) == 0)
        out.push_back(e.path().string());
    }
    return out;
  };
  for (const std::string format : {"geojson", "svg", "gltf", "glb", "html", "plan", "csv", "kml"}) {
    INFO(format);
    int code = -1;
    std::string log = run(format, "made/for/" + format + "/out." + format, &code);
    INFO(log);
    CHECK(code == 0);
    CHECK(std::filesystem::is_regular_file(root + "/made/for/" + format + "/out." + format));
    for (const std::string bad : {"existing", "existing/", "new-folder/", "."}) {
      log = run(format, bad, &code);
      INFO(bad << ": " << log);
      CHECK(code == 4);
      CHECK(log.find("is a folder") != std::string::npos);
    }
    CHECK(std::filesystem::is_empty(root + "/existing"));
    CHECK_FALSE(std::filesystem::exists(root + "/new-folder"));
  }
  for (const std::string format : {"qgc", "wpl"}) {
    INFO(format);
    int code = -1;
    std::string log = run(format, "flights/" + format + "/", &code);
    INFO(log);
    CHECK(code == 0);
    CHECK_FALSE(std::filesystem::is_empty(root + "/flights/" + format));
    log = run(format, ".", &code);
    CHECK(code == 4);
    CHECK(log.find("the current folder") != std::string::npos);
    log = run(format, "made/for/geojson/out.geojson", &code);
    CHECK(code == 4);
    CHECK(log.find("not a folder") != std::string::npos);
  }
  CHECK(leftovers().empty());
}
