#include <cmath>

#include <nlohmann/json.hpp>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/utc_time.h"

namespace hp {

std::string export_geojson(const PlanDoc& plan, const Georef& geo, const Egm96Geoid& geoid) {
  using json = nlohmann::ordered_json;
  // RFC 7946: the third coordinate is the height above the WGS 84 ellipsoid; where that is unknown,
  // positions have two and the heights over the frame go in the properties.
  const bool heights = geo.origin().alt_known;
  auto position = [&](Vec3 p) {
    const LatLonAlt g = geo.to_wgs84(p);
    if (!heights) return json::array({g.lon, g.lat});
    return json::array({g.lon, g.lat, std::round(geoid.ellipsoid_height_m(g.lat, g.lon, g.alt_m) * 1000.0) / 1000.0});
  };
  const char* note = heights ? kEllipsoidNote : kUnknownAltNote;
  json features = json::array();
  for (const PlanHangarDoc& h : plan.hangars)
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(h.position_m)}}},
                        {"properties", {{"kind", "hangar"}, {"id", h.id}, {"z_m", h.position_m.z}, {"altitude", note}}}});
  for (const PlanMissionDoc& m : plan.missions)
    for (std::size_t k = 0; k < m.legs.size(); ++k) {
      const PlanLegDoc& leg = m.legs[k];
      json coordinates = json::array(), z = json::array();
      for (const Vec3& p : leg.waypoints_m) {
        coordinates.push_back(position(p));
        z.push_back(p.z);
      }
      const auto& times = m.legs[k].times_s;
      features.push_back({{"type", "Feature"},
                          {"geometry", {{"type", "LineString"}, {"coordinates", coordinates}}},
                          {"properties",
                           {{"kind", "leg"}, {"mission", m.id}, {"leg", k + 1}, {"from", leg.from}, {"to", leg.to},
                            {"layer_m", m.layer_m}, {"length_m", leg.length_m}, {"depart_s", times.front()},
                            {"arrive_s", times.back()}, {"depart_utc", utc_after(plan.epoch_utc, times.front())},
                            {"arrive_utc", utc_after(plan.epoch_utc, times.back())}, {"stroke", layer_colour(plan, m.layer_m)}, {"altitude", note}}}});
      if (!heights) features.back()["properties"]["z_m"] = z;
    }
  const json doc = {{"type", "FeatureCollection"}, {"features", features}};
  return doc.dump(1) + "\n";
}

}  // namespace hp
