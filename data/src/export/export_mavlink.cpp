#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/utc_time.h"

namespace hp {
namespace {

constexpr int kTakeoff = 22, kWaypoint = 16, kLand = 21, kDelay = 93, kChangeSpeed = 178;
constexpr int kFrameGlobal = 0, kFrameMission = 2, kFrameRelative = 3;
constexpr int kGroundSpeed = 1;  // MAV_CMD_DO_CHANGE_SPEED param 1: SPEED_TYPE_GROUNDSPEED

// A mission item: a place to fly to (frame relative to home), or a command with parameters only
// (frame MISSION: the delay until the take-off time, the speed).
struct FlightItem {
  int command = 0;
  int frame = kFrameRelative;
  double params[4] = {0, 0, 0, 0};
  LatLonAlt at;
  double relative_alt_m = 0.0;
};

// One flight, hangar to hangar: wait on the pad until the planned take-off (NAV_DELAY to the UTC time
// of day: param 1 = -1, then hour, minute, second), take off to the layer over the start pad, fly on at
// the planned ground speed (DO_CHANGE_SPEED), the waypoints at the layer, land on the goal pad.
// Altitudes relative to the start pad (home).
std::vector<FlightItem> flight_items(const PlanDoc& plan, const PlanLegDoc& leg, const Georef& geo) {
  const auto& w = leg.waypoints_m;
  const double home_z = w.front().z;
  // "YYYY-MM-DDTHH:MM:SS.mmmZ", in UTC.
  const std::string takeoff = utc_after(plan.epoch_utc, leg.times_s.front());
  const double hour = std::stod(takeoff.substr(11, 2)), minute = std::stod(takeoff.substr(14, 2)), second = std::stod(takeoff.substr(17, 6));
  std::vector<FlightItem> items;
  items.push_back({kDelay, kFrameMission, {-1.0, hour, minute, second}, {}, 0.0});
  for (std::size_t k = 1; k < w.size(); ++k) {
    const int command = k == 1 ? kTakeoff : k + 1 == w.size() ? kLand : kWaypoint;
    items.push_back({command, kFrameRelative, {0, 0, 0, 0}, geo.to_wgs84(w[k]), w[k].z - home_z});
    if (k == 1) items.push_back({kChangeSpeed, kFrameMission, {kGroundSpeed, plan.drone.speed_mps, -1.0, 0.0}, {}, 0.0});
  }
  return items;
}

}  // namespace

std::vector<ExportFile> export_qgc(const PlanDoc& plan, const Georef& geo) {
  using json = nlohmann::ordered_json;
  std::vector<ExportFile> files;
  for (const PlanMissionDoc& m : plan.missions)
    for (std::size_t k = 0; k < m.legs.size(); ++k) {
      const LatLonAlt home = geo.to_wgs84(m.legs[k].waypoints_m.front());
      json items = json::array();
      int id = 1;
      for (const FlightItem& item : flight_items(plan, m.legs[k], geo)) {
        if (item.frame == kFrameMission) {
          items.push_back({{"autoContinue", true},
                           {"command", item.command},
                           {"doJumpId", id++},
                           {"frame", kFrameMission},
                           {"params", {item.params[0], item.params[1], item.params[2], item.params[3], 0, 0, 0}},
                           {"type", "SimpleItem"}});
          continue;
        }
        items.push_back({{"AMSLAltAboveTerrain", nullptr},
                         {"Altitude", item.relative_alt_m},
                         {"AltitudeMode", 1},
                         {"autoContinue", true},
                         {"command", item.command},
                         {"doJumpId", id++},
                         {"frame", kFrameRelative},
                         {"params", {0, 0, 0, nullptr, item.at.lat, item.at.lon, item.relative_alt_m}},
                         {"type", "SimpleItem"}});
      }
      const json doc = {{"fileType", "Plan"},
                        {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
                        {"groundStation", "hangarplan"},
                        {"mission",
                         {{"cruiseSpeed", plan.drone.speed_mps},
                          {"firmwareType", 12},
                          {"globalPlanAltitudeMode", 1},
                          {"hoverSpeed", plan.drone.speed_mps},
                          {"items", items},
                          {"plannedHomePosition", {home.lat, home.lon, home.alt_m}},
                          {"vehicleType", 2},
                          {"version", 2}}},
                        {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
                        {"version", 1},
                        // Ours, beside QGroundControl's keys (it reads only its own): when this flight takes off,
                        // and the climb and descent rates the plan's times assume, with the vehicle parameters
                        // that set them (no mission item sets them on both autopilots: README, "Flying it as planned").
                        {"hangarplan", {{"mission", m.id}, {"leg", k + 1}, {"takeoff_utc", utc_after(plan.epoch_utc, m.legs[k].times_s.front())},
                                        {"takeoff_s", m.legs[k].times_s.front()}, {"landing_utc", utc_after(plan.epoch_utc, m.legs[k].times_s.back())},
                                        {"climb_mps", plan.drone.speed_mps}, {"descent_mps", plan.drone.speed_mps},
                                        {"vehicle_parameters",
                                         {{"ArduPilot", {{"WPNAV_SPEED_UP", plan.drone.speed_mps * 100.0}, {"WPNAV_SPEED_DN", plan.drone.speed_mps * 100.0}}},
                                          {"PX4", {{"MPC_Z_V_AUTO_UP", plan.drone.speed_mps}, {"MPC_Z_V_AUTO_DN", plan.drone.speed_mps}}}}}}}};
      files.push_back({flight_name(plan, m, k) + ".plan", doc.dump(1) + "\n"});
    }
  return files;
}

std::vector<ExportFile> export_wpl(const PlanDoc& plan, const Georef& geo) {
  std::vector<ExportFile> files;
  for (const PlanMissionDoc& m : plan.missions)
    for (std::size_t k = 0; k < m.legs.size(); ++k) {
      // Line 0 is home (absolute, AMSL); the items follow, relative to home. Param 4 (yaw) is NaN, as the
      // .plan's null: the vehicle keeps its heading (0 would turn it north at every item).
      const LatLonAlt home = geo.to_wgs84(m.legs[k].waypoints_m.front());
      std::string text = "QGC WPL 110\n";
      text += formatted("0\t1\t%d\t%d\t0\t0\t0\tnan\t%.10f\t%.10f\t%.3f\t1\n", kFrameGlobal, kWaypoint, home.lat, home.lon, home.alt_m);
      int index = 1;
      for (const FlightItem& item : flight_items(plan, m.legs[k], geo)) {
        if (item.frame == kFrameMission)
          text += formatted("%d\t0\t%d\t%d\t%.3f\t%.3f\t%.3f\t%.3f\t0\t0\t0\t1\n", index++, kFrameMission, item.command, item.params[0], item.params[1],
                            item.params[2], item.params[3]);
        else
          text += formatted("%d\t0\t%d\t%d\t0\t0\t0\tnan\t%.10f\t%.10f\t%.3f\t1\n", index++, kFrameRelative, item.command, item.at.lat, item.at.lon,
                            item.relative_alt_m);
      }
      files.push_back({flight_name(plan, m, k) + ".waypoints", text});
    }
  return files;
}

// RFC 4180: a field with a comma, a quote or a line break goes in quotes, its quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string export_csv(const PlanDoc& plan, const Georef& geo) {
  std::string out = "mission,leg,index,x_m,y_m,z_m,lat,lon,alt_amsl_m,time_s,time_utc\n";
  for (const PlanMissionDoc& m : plan.missions)
    for (std::size_t k = 0; k < m.legs.size(); ++k) {
      const auto& times = m.legs[k].times_s;
      for (std::size_t i = 0; i < m.legs[k].waypoints_m.size(); ++i) {
        const Vec3 p = m.legs[k].waypoints_m[i];
        const LatLonAlt g = geo.to_wgs84(p);
        // An empty alt_amsl_m where the plan does not know how high its frame is.
        const std::string alt = geo.origin().alt_known ? formatted("%.3f", g.alt_m) : "";
        out += csv_field(m.id) + formatted(",%zu,%zu,%.3f,%.3f,%.3f,%.10f,%.10f,%s,%.3f,", k + 1, i, p.x, p.y, p.z, g.lat, g.lon, alt.c_str(), times[i]) +
               utc_after(plan.epoch_utc, times[i]) + "\n";
      }
    }
  return out;
}

}  // namespace hp
