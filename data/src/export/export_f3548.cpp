#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/utc_time.h"

namespace hp {
namespace {

using json = nlohmann::ordered_json;

json altitude(double w84_m) { return {{"value", std::round(w84_m * 100.0) / 100.0}, {"reference", "W84"}, {"units", "M"}}; }
json time_of(const PlanDoc& plan, double s) { return {{"value", utc_after(plan.epoch_utc, s)}, {"format", "RFC3339"}}; }
json point(const LatLonAlt& g) { return {{"lat", g.lat}, {"lng", g.lon}}; }

}  // namespace

F3548Buffers f3548_buffers(const PlanDoc& plan) {
  return {plan.fleet.rules.separation_m / 2.0, plan.fleet.rules.vertical_separation_m / 2.0, 5.0 + plan.fleet.rules.time_buffer_s, 60.0};
}

std::string export_f3548(const PlanDoc& plan, const Georef& geo, const Egm96Geoid& geoid) {
  const F3548Buffers b = f3548_buffers(plan);
  json intents = json::array();
  for (const PlanMissionDoc& m : plan.missions) {
    json extents = json::array();
    for (const PlanLegDoc& leg : m.legs)
      for (std::size_t i = 0; i + 1 < leg.waypoints_m.size(); ++i) {
        const Vec3 a = leg.waypoints_m[i], c = leg.waypoints_m[i + 1];
        const double t0 = leg.times_s[i], t1 = leg.times_s[i + 1];
        // Long segments in pieces of at most max_piece_s, so that each volume stays near the drone.
        const int pieces = std::max(1, static_cast<int>(std::ceil((t1 - t0) / b.max_piece_s)));
        for (int p = 0; p < pieces; ++p) {
          const double f0 = static_cast<double>(p) / pieces, f1 = static_cast<double>(p + 1) / pieces;
          const Vec3 from = a + f0 * (c - a), to = a + f1 * (c - a);
          const double dx = to.x - from.x, dy = to.y - from.y, run = std::hypot(dx, dy);
          json volume;
          const LatLonAlt middle = geo.to_wgs84(0.5 * (from + to));
          if (run < 1e-6) {
            // A climb or descent: a circle round it.
            volume["outline_circle"] = {{"center", point(middle)}, {"radius", {{"value", b.horizontal_m}, {"units", "M"}}}};
          } else {
            // The rectangle holding the segment grown by the buffer on every side (it holds the capsule).
            const double ux = dx / run, uy = dy / run;
            const Vec3 along{ux * b.horizontal_m, uy * b.horizontal_m, 0.0}, across{-uy * b.horizontal_m, ux * b.horizontal_m, 0.0};
            json vertices = json::array();
            for (const Vec3 corner : {from - along - across, to + along - across, to + along + across, from - along + across})
              vertices.push_back(point(geo.to_wgs84(corner)));
            volume["outline_polygon"] = {{"vertices", vertices}};
          }
          const double n = geoid.geoid_height_m(middle.lat, middle.lon);
          const double amsl_low = geo.origin().alt_m + std::min(from.z, to.z) - b.vertical_m;
          const double amsl_high = geo.origin().alt_m + std::max(from.z, to.z) + b.vertical_m;
          volume["altitude_lower"] = altitude(amsl_low + n);
          volume["altitude_upper"] = altitude(amsl_high + n);
          extents.push_back({{"volume", volume},
                             {"time_start", time_of(plan, t0 + f0 * (t1 - t0) - b.time_s)},
                             {"time_end", time_of(plan, t0 + f1 * (t1 - t0) + b.time_s)}});
        }
      }
    intents.push_back({{"mission", m.id},
                       {"state", "Accepted"},
                       {"priority", 0},
                       {"time_start", time_of(plan, m.legs.front().times_s.front() - b.time_s)},
                       {"time_end", time_of(plan, m.legs.back().times_s.back() + b.time_s)},
                       {"extents", extents}});
  }
  const json doc = {{"format", "hangarplan.f3548/1"},
                    {"standard", "ASTM F3548-21 operational intents: Volume4D extents (altitudes above the WGS 84 ellipsoid, W84)"},
                    {"epoch_utc", plan.epoch_utc},
                    {"buffers",
                     {{"horizontal_m", b.horizontal_m}, {"vertical_m", b.vertical_m}, {"time_s", b.time_s}, {"max_piece_s", b.max_piece_s}}},
                    {"geoid", "EGM96 (PROJ vgridshift, egm96_15.gtx): W84 = origin alt_m (AMSL) + z + N"},
                    {"operational_intents", intents}};
  return doc.dump(1) + "\n";
}

}  // namespace hp
