#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include <nlohmann/json.hpp>

#include "hangarplan/data/exporters.h"
#include "hangarplan/planning/fleet_check.h"

namespace hp {

extern const std::string kViewerHtml;  // data/src/export/viewer/viewer.html, embedded at build time

namespace {

using json = nlohmann::json;

constexpr double kQuantumM = 0.1;  // the city's vertices in the page, in tenths of a metre

// The world as the page draws it: grid heights, or the city's triangles (vertices shared and
// quantized, a kind per triangle: 0 obstacle, 1 ground, 2 water; the order to paint the top view in,
// lowest first, without the vertical ones, which a top view does not see).
json world_json(const PlanDoc& plan, Box3& bounds) {
  if (const GridWorldDoc* g = plan.grid()) {
    bounds.add({0, 0, 0});
    bounds.add({g->cols * g->cell_m, g->rows * g->cell_m, 0});
    return {{"kind", "grid"}, {"rows", g->rows}, {"cols", g->cols}, {"cell_m", g->cell_m}, {"heights_m", g->heights_m}};
  }
  const SelectedMesh world = plan_world_mesh(plan);
  const TriangleMesh& mesh = world.solid;
  std::map<std::array<long long, 3>, std::uint32_t> index;
  json vertices = json::array(), triangles = json::array(), kinds = json::array(), heights = json::array();
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto corners = mesh.triangle(t);
    double top = -1e300;
    for (const Vec3& v : corners) {
      bounds.add(v);
      top = std::max(top, v.z);
      const std::array<long long, 3> q{std::llround(v.x / kQuantumM), std::llround(v.y / kQuantumM), std::llround(v.z / kQuantumM)};
      auto [it, added] = index.emplace(q, static_cast<std::uint32_t>(index.size()));
      if (added) vertices.insert(vertices.end(), {q[0], q[1], q[2]});
      triangles.push_back(it->second);
    }
    const std::size_t cls = mesh.triangle_class.empty() ? 0 : mesh.triangle_class[t];
    const bool ground = cls < world.ground_class.size() && world.ground_class[cls];
    kinds.push_back(!ground ? 0 : world.water_class[cls] ? 2 : 1);
    heights.push_back(std::round(top * 10.0) / 10.0);
    const Vec3 u = corners[1] - corners[0], v = corners[2] - corners[0];
    if (std::fabs(u.x * v.y - u.y * v.x) > 1e-9) order.push_back({top, t});
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  json top_order = json::array();
  for (const auto& [z, t] : order) top_order.push_back(t);
  return {{"kind", "mesh"}, {"quantum_m", kQuantumM}, {"vertices", vertices}, {"triangles", triangles},
          {"kinds", kinds},  {"heights_m", heights},   {"top_order", top_order}};
}

json optional_time(const std::optional<double>& t) { return t ? json(*t) : json(nullptr); }

}  // namespace

std::string export_html(const PlanDoc& plan) {
  Box3 bounds;
  json doc;
  doc["epoch_utc"] = plan.epoch_utc;
  doc["layers_m"] = plan.layers_m;
  json colours = json::object();
  for (int layer : plan.layers_m) colours[std::to_string(layer)] = layer_colour(plan, layer);
  doc["layer_colours"] = colours;
  doc["top_layer_m"] = plan.layers_m.empty() ? 120 : plan.layers_m.back();
  doc["world"] = world_json(plan, bounds);
  doc["fleet"] = {{"separation_m", plan.fleet.rules.separation_m}, {"vertical_separation_m", plan.fleet.rules.vertical_separation_m},
                  {"goal_dwell_s", optional_time(plan.fleet.goal_dwell_s)}, {"violations", plan.fleet.violations}};
  json hangars = json::array();
  for (const PlanHangarDoc& h : plan.hangars) {
    bounds.add(h.position_m);
    hangars.push_back({{"id", h.id}, {"x", h.position_m.x}, {"y", h.position_m.y}, {"z", h.position_m.z}, {"pads", h.pads}});
  }
  doc["hangars"] = hangars;
  // What hangarplan check finds, listed and per mission (a fleet plan has none; an isolated one may).
  const FleetInput fleet = fleet_input(plan);
  std::map<std::string, std::vector<std::string>> violations;
  json found = json::array();
  for (const FleetViolation& v : check_fleet(fleet)) {
    for (const std::string& m : v.missions) violations[m].push_back(v.description);
    found.push_back({{"kind", violation_kind_name(v.kind)}, {"missions", v.missions}, {"time_s", v.time_s}, {"horizontal_m", v.horizontal_m},
                     {"vertical_m", v.vertical_m}, {"description", v.description}});
  }
  doc["check"] = {{"planner", plan.fleet.planner}, {"violations", found}};
  json missions = json::array();
  for (const PlanMissionDoc& m : plan.missions) {
    json legs = json::array();
    for (const PlanLegDoc& leg : m.legs) {
      json points = json::array();
      for (const Vec3& p : leg.waypoints_m) {
        bounds.add(p);
        points.push_back({p.x, p.y, p.z});
      }
      legs.push_back({{"from", leg.from}, {"to", leg.to}, {"length_m", leg.length_m}, {"points", points}, {"times", leg.times_s}});
    }
    json stops = json::array();
    double start_wait = 0.0, soc_at_goal = 0.0;
    if (m.schedule) {
      start_wait = m.schedule->start_wait_s;
      soc_at_goal = m.schedule->soc_at_goal;
      for (const PlanStopDoc& s : m.schedule->stops)
        stops.push_back({{"hangar", s.hangar}, {"arrive_s", s.arrive_s}, {"soc_arrive", s.soc_arrive}, {"soc_target", s.soc_target},
                         {"charge_s", s.charge_s}, {"wait_s", s.wait_s}, {"depart_s", s.depart_s}});
    }
    missions.push_back({{"id", m.id}, {"layer_m", m.layer_m}, {"release_s", m.release_s}, {"start_wait_s", start_wait},
                        {"delay_s", m.delay_s}, {"hangar_sequence", m.hangar_sequence}, {"soc_at_goal", soc_at_goal},
                        {"legs", legs}, {"stops", stops}, {"violations", violations[m.id]}, {"assigned_layer_m", m.assigned_layer_m},
                        {"alone", m.alone ? json{{"layer_m", m.alone->layer_m}, {"hangar_sequence", m.alone->hangar_sequence}} : json(nullptr)}});
  }
  doc["missions"] = missions;
  json stays = json::array(), bookings = json::array(), unplanned = json::array();
  for (const PadStay& s : fleet.stays) stays.push_back({{"mission", s.mission}, {"hangar", s.hangar}, {"from_s", s.from_s}, {"to_s", optional_time(s.to_s)}});
  for (const PadBooking& b : fleet.bookings)
    bookings.push_back({{"hangar", b.hangar}, {"mission", b.mission}, {"from_s", b.from_s}, {"to_s", optional_time(b.to_s)}});
  for (const PlanUnplannedDoc& u : plan.unplanned) unplanned.push_back({{"id", u.id}, {"reason", u.reason}});
  doc["stays"] = stays;
  doc["bookings"] = bookings;
  doc["unplanned"] = unplanned;
  if (bounds.empty()) bounds.add({0, 0, 0});
  doc["bounds"] = {bounds.min.x, bounds.min.y, bounds.max.x, bounds.max.y};

  // Inside a <script> element "</" may not appear: JSON allows "<\/" for it.
  std::string data = doc.dump();
  for (std::size_t at = 0; (at = data.find("</", at)) != std::string::npos; at += 3) data.replace(at, 2, "<\\/");
  std::string title = std::filesystem::path(plan.file).stem().string();
  for (char& c : title)
    if (c == '<' || c == '>' || c == '&') c = '_';
  std::string page = kViewerHtml;
  const auto put = [&page](const std::string& key, const std::string& value) {
    const std::size_t at = page.find(key);
    if (at != std::string::npos) page.replace(at, key.size(), value);
  };
  put("__HANGARPLAN_TITLE__", title);
  put("__HANGARPLAN_DATA__", data);
  return page;
}

}  // namespace hp
