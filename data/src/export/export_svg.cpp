#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "hangarplan/data/exporters.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/text_format.h"

namespace hp {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

std::string num(double v) {
  return fixed(v, 1);
}

constexpr const char* kGroundFill = "#dfe6c8";
constexpr const char* kWaterFill = "#bcd7ee";

// Grey by height: light low buildings, dark towers.
std::string grey(double height_m, double top_m) {
  const int level = static_cast<int>(std::lround(225.0 - 160.0 * std::clamp(height_m / top_m, 0.0, 1.0)));
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", level, level, level);
  return b;
}

// A round length near a fifth of the width: 1, 2 or 5 times a power of ten.
double scale_bar_m(double width_m) {
  const double target = width_m / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double f : {5.0, 2.0, 1.0})
    if (f * p <= target) return f * p;
  return p;
}

}  // namespace

SvgPictures export_svg(const PlanDoc& plan) {
  // The mesh for mesh worlds (roof triangles as footprints), the extent in any case.
  SelectedMesh world;
  const TriangleMesh& mesh = world.solid;
  Box3 extent;
  const GridWorldDoc* g = plan.grid();
  if (g) {
    extent.add({0, 0, 0});
    extent.add({g->cols * g->cell_m, g->rows * g->cell_m, 0});
  } else {
    world = plan_world_mesh(plan);
    extent = mesh.bounds();
  }
  for (const auto& h : plan.hangars) extent.add(h.position_m);
  const double top = plan.layers_m.empty() ? 120.0 : plan.layers_m.back();
  const double width = extent.max.x - extent.min.x, height = extent.max.y - extent.min.y;
  const double s = 1000.0 / std::max(width, height), margin = 40.0;
  auto X = [&](double x) { return (x - extent.min.x) * s + margin; };
  auto Y = [&](double y) { return (extent.max.y - y) * s + margin; };
  const double w_px = width * s + 2 * margin + 160, h_px = height * s + 2 * margin + 30;

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w_px) << "\" height=\""
      << num(h_px) << "\" viewBox=\"0 0 " << num(w_px) << " " << num(h_px) << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  // The ground (terrain, roads, water: the plan's ground classes) apart, under the buildings.
  auto is_ground = [&](std::size_t k) {
    const std::size_t c = mesh.triangle_class.empty() ? 0 : mesh.triangle_class[k];
    return c < world.ground_class.size() && world.ground_class[c];
  };
  auto polygon = [&](std::size_t k, const std::string& fill) {
    const auto [a, b, c] = mesh.triangle(k);
    svg << "<polygon points=\"" << num(X(a.x)) << "," << num(Y(a.y)) << " " << num(X(b.x)) << "," << num(Y(b.y)) << " " << num(X(c.x)) << ","
        << num(Y(c.y)) << "\" fill=\"" << fill << "\"/>\n";
  };
  bool has_ground = false;
  if (!g) {
    svg << "<g id=\"ground\" stroke=\"none\" shape-rendering=\"crispEdges\">\n";
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
      if (is_ground(k)) {
        has_ground = true;
        polygon(k, world.water_class[mesh.triangle_class[k]] ? kWaterFill : kGroundFill);
      }
    svg << "</g>\n";
  }
  svg << "<g id=\"buildings\" stroke=\"none\">\n";
  if (g) {
    for (int r = 0; r < g->rows; ++r)
      for (int c = 0; c < g->cols; ++c) {
        const int h = g->height_m(r, c);
        if (h <= 0) continue;
        // The paper's buildings fill 90 % of their cell.
        const double inset = 0.05 * g->cell_m;
        svg << "<rect x=\"" << num(X(c * g->cell_m + inset)) << "\" y=\"" << num(Y((r + 1) * g->cell_m - inset)) << "\" width=\""
            << num(0.9 * g->cell_m * s) << "\" height=\"" << num(0.9 * g->cell_m * s) << "\" fill=\"" << grey(h, top) << "\"/>\n";
      }
  } else {
    // Lowest first, so that a roof is painted over what stands under it (stilts under a tower).
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      const auto [a, b, c] = mesh.triangle(k);
      const double nz = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (std::fabs(nz) < 1e-9 || is_ground(k)) continue;  // walls; the ground is drawn above
      order.push_back({std::max({a.z, b.z, c.z}), k});
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
    for (const auto& [z, k] : order) polygon(k, grey(z, top));
  }
  svg << "</g>\n<g id=\"routes\" fill=\"none\" stroke-width=\"2.5\" stroke-linejoin=\"round\">\n";
  for (const PlanMissionDoc& m : plan.missions) {
    svg << "<polyline class=\"route\" data-mission=\"" << escape(m.id) << "\" data-layer-m=\"" << m.layer_m << "\" stroke=\""
        << layer_colour(plan, m.layer_m) << "\" points=\"";
    for (const PlanLegDoc& leg : m.legs)
      for (const Vec3& p : leg.waypoints_m) svg << num(X(p.x)) << "," << num(Y(p.y)) << " ";
    svg << "\"/>\n";
  }
  svg << "</g>\n<g id=\"hangars\" font-size=\"9\">\n";
  for (const PlanHangarDoc& h : plan.hangars)
    svg << "<circle cx=\"" << num(X(h.position_m.x)) << "\" cy=\"" << num(Y(h.position_m.y)) << "\" r=\"3.5\" fill=\"#ffffff\" stroke=\"#000000\"/>"
        << "<text x=\"" << num(X(h.position_m.x) + 5) << "\" y=\"" << num(Y(h.position_m.y) - 4) << "\">" << escape(h.id) << "</text>\n";
  svg << "</g>\n<g id=\"labels\" font-size=\"12\" font-weight=\"bold\">\n";
  for (const PlanMissionDoc& m : plan.missions)
    if (!m.legs.empty()) {
      const Vec3 p = m.legs.front().waypoints_m.front();
      svg << "<text x=\"" << num(X(p.x) - 12) << "\" y=\"" << num(Y(p.y) + 16) << "\" fill=\"" << layer_colour(plan, m.layer_m) << "\">"
          << escape(m.id) << "</text>\n";
    }
  // Legend, scale bar, north arrow.
  const double lx = width * s + 2 * margin + 10;
  svg << "</g>\n<g id=\"legend\" font-size=\"11\">\n<text x=\"" << num(lx) << "\" y=\"" << num(margin) << "\" font-weight=\"bold\">Layers</text>\n";
  for (std::size_t k = 0; k < plan.layers_m.size(); ++k) {
    const double y = margin + 18 + 16 * k;
    svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(y) << "\" x2=\"" << num(lx + 24) << "\" y2=\"" << num(y) << "\" stroke=\""
        << layer_colour(plan, plan.layers_m[k]) << "\" stroke-width=\"3\"/><text x=\"" << num(lx + 30) << "\" y=\"" << num(y + 4) << "\">"
        << plan.layers_m[k] << " m</text>\n";
  }
  // The greys of height, as the buildings are painted.
  const double hy = margin + 18 + 16 * plan.layers_m.size() + 70;
  svg << "<g id=\"height-legend\"><text x=\"" << num(lx) << "\" y=\"" << num(hy) << "\" font-weight=\"bold\">Heights</text>\n";
  for (int k = 0; k <= 4; ++k) {
    const double h = top * k / 4.0, y = hy + 8 + 16 * k;
    svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(y) << "\" width=\"24\" height=\"12\" fill=\"" << grey(h, top) << "\" stroke=\"#999999\"/><text x=\""
        << num(lx + 30) << "\" y=\"" << num(y + 10) << "\">" << static_cast<int>(std::lround(h)) << (k == 4 ? " m and more" : " m") << "</text>\n";
  }
  if (has_ground)
    for (const auto& [k, fill, name] : {std::tuple{0, kGroundFill, "ground"}, std::tuple{1, kWaterFill, "water"}}) {
      const double y = hy + 8 + 16 * (5 + k);
      svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(y) << "\" width=\"24\" height=\"12\" fill=\"" << fill << "\" stroke=\"#999999\"/><text x=\""
          << num(lx + 30) << "\" y=\"" << num(y + 10) << "\">" << name << "</text>\n";
    }
  svg << "</g>\n";
  const double bar = scale_bar_m(width);
  const double by = height * s + margin + 18;
  svg << "<line id=\"scale-bar\" x1=\"" << num(margin) << "\" y1=\"" << num(by) << "\" x2=\"" << num(margin + bar * s) << "\" y2=\"" << num(by)
      << "\" stroke=\"#000000\" stroke-width=\"3\"/><text x=\"" << num(margin + bar * s + 6) << "\" y=\"" << num(by + 4) << "\">"
      << (bar >= 1000 ? num(bar / 1000) + " km" : num(bar) + " m") << "</text>\n";
  const double nx = lx + 20, ny = margin + 40 + 16 * plan.layers_m.size();
  svg << "<g id=\"north-arrow\"><polygon points=\"" << num(nx) << "," << num(ny) << " " << num(nx - 8) << "," << num(ny + 24) << " " << num(nx) << ","
      << num(ny + 18) << " " << num(nx + 8) << "," << num(ny + 24) << "\" fill=\"#000000\"/><text x=\"" << num(nx - 4) << "\" y=\"" << num(ny - 4)
      << "\">N</text></g>\n</g>\n</svg>\n";

  SvgPictures out{svg.str(), ""};
  // SOC over time, one line per mission, with its charging stops.
  double t_max = 1.0;
  bool any = false;
  for (const PlanMissionDoc& m : plan.missions)
    if (m.schedule) {
      any = true;
      t_max = std::max(t_max, m.schedule->release_s + m.schedule->total_s);
    }
  if (!any) return out;
  // The legend right of the plot, as wide as its longest line.
  std::size_t longest = 0, rows = 0;
  for (const PlanMissionDoc& m : plan.missions)
    if (m.schedule) longest = std::max(longest, m.id.size() + m.schedule->strategy.size() + 20), ++rows;
  const double plot_w = 760, L = 60, B = 40, W = L + plot_w + 20 + 6.5 * static_cast<double>(longest);
  const double H = std::max(360.0, 40.0 + 16.0 * static_cast<double>(rows));
  auto tx = [&](double t) { return L + t / t_max * plot_w; };
  auto sy = [&](double soc) { return H - B - soc * (H - B - 20); };
  std::ostringstream soc;
  soc << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      << "<line x1=\"" << L << "\" y1=\"" << sy(0) << "\" x2=\"" << tx(t_max) << "\" y2=\"" << sy(0) << "\" stroke=\"#000000\"/>\n"
      << "<line x1=\"" << L << "\" y1=\"" << sy(0) << "\" x2=\"" << L << "\" y2=\"" << sy(1) << "\" stroke=\"#000000\"/>\n";
  for (double v : {0.0, 0.25, 0.5, 0.75, 1.0})
    soc << "<text x=\"" << L - 35 << "\" y=\"" << num(sy(v) + 4) << "\">" << static_cast<int>(v * 100) << " %</text>\n";
  // Time ticks every 1, 2, 5, 10, 15, 30, 60 or 120 min: at most ten.
  double step_min = 120;
  for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0})
    if (t_max / 60.0 / s <= 10.0) {
      step_min = s;
      break;
    }
  for (double t = 0; t <= t_max / 60.0 + 1e-9; t += step_min)
    soc << "<line class=\"tick\" x1=\"" << num(tx(60 * t)) << "\" y1=\"" << num(sy(0)) << "\" x2=\"" << num(tx(60 * t)) << "\" y2=\"" << num(sy(0) + 4)
        << "\" stroke=\"#000000\"/><text x=\"" << num(tx(60 * t) - 8) << "\" y=\"" << num(sy(0) + 16) << "\">" << static_cast<int>(t) << "</text>\n";
  soc << "<text x=\"" << num(L + plot_w / 2 - 30) << "\" y=\"" << num(sy(0) + 32) << "\">time (min)</text>\n";
  int row = 0;
  for (const PlanMissionDoc& m : plan.missions) {
    if (!m.schedule) continue;
    const std::string colour = layer_colour(plan, m.layer_m);
    soc << "<polyline class=\"soc\" data-mission=\"" << escape(m.id) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\""
        << num(tx(m.schedule->release_s)) << "," << num(sy(1.0)) << " ";
    for (const PlanStopDoc& stop : m.schedule->stops)
      soc << num(tx(stop.arrive_s)) << "," << num(sy(stop.soc_arrive)) << " " << num(tx(stop.depart_s)) << "," << num(sy(stop.soc_target)) << " ";
    soc << num(tx(m.schedule->release_s + m.schedule->total_s)) << "," << num(sy(m.schedule->soc_at_goal)) << "\"/>\n";
    for (const PlanStopDoc& stop : m.schedule->stops)
      soc << "<circle class=\"charge\" cx=\"" << num(tx(stop.arrive_s)) << "\" cy=\"" << num(sy(stop.soc_arrive)) << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
    soc << "<text x=\"" << num(L + plot_w + 20) << "\" y=\"" << 30 + 16 * row++ << "\" fill=\"" << colour << "\">mission " << escape(m.id) << " ("
        << m.layer_m << " m, " << escape(m.schedule->strategy) << ")</text>\n";
  }
  soc << "</svg>\n";
  out.soc = soc.str();
  return out;
}

}  // namespace hp
