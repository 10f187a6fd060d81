#include <cstdio>
#include <sstream>

#include "hangarplan/data/exporters.h"
#include "hangarplan/data/utc_time.h"
#include "hangarplan/geometry/text_format.h"

namespace hp {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// KML colours are aabbggrr.
std::string kml_colour(const std::string& rgb) { return "ff" + rgb.substr(5, 2) + rgb.substr(3, 2) + rgb.substr(1, 2); }

std::string coordinate(const Georef& geo, Vec3 p) {
  const LatLonAlt g = geo.to_wgs84(p);
  return formatted("%.10f,%.10f,%.3f", g.lon, g.lat, g.alt_m);
}

}  // namespace

std::string export_kml(const PlanDoc& plan, const Georef& geo) {
  // Absolute (above mean sea level) when the plan knows its frame's height; otherwise over the ground,
  // taking the frame's z = 0 as the ground (as the city models without heights put it).
  const std::string mode = std::string("<altitudeMode>") + (geo.origin().alt_known ? "absolute" : "relativeToGround") + "</altitudeMode>";
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n<Document>\n"
      << "<name>hangarplan</name>\n<description>" << escape(geo.origin().alt_known ? kAmslNote : kUnknownAltNote) << "</description>\n";
  for (int layer : plan.layers_m)
    out << "<Style id=\"layer-" << layer << "\"><LineStyle><color>" << kml_colour(layer_colour(plan, layer))
        << "</color><width>3</width></LineStyle></Style>\n";
  out << "<Folder><name>Hangars</name>\n";
  for (const PlanHangarDoc& h : plan.hangars)
    out << "<Placemark><name>" << escape(h.id) << "</name><Point>" << mode << "<coordinates>"
        << coordinate(geo, h.position_m) << "</coordinates></Point></Placemark>\n";
  out << "</Folder>\n";
  for (const PlanMissionDoc& m : plan.missions) {
    // The route is shown while the mission flies (Google Earth's time slider), from the first take-off to the landing at the goal.
    out << "<Placemark><name>Mission " << escape(m.id) << " (" << m.layer_m << " m)</name><TimeSpan><begin>"
        << utc_after(plan.epoch_utc, m.legs.front().times_s.front()) << "</begin><end>" << utc_after(plan.epoch_utc, m.legs.back().times_s.back())
        << "</end></TimeSpan><styleUrl>#layer-" << m.layer_m << "</styleUrl>\n<LineString>" << mode << "<coordinates>\n";
    for (std::size_t k = 0; k < m.legs.size(); ++k)
      for (std::size_t i = (k == 0 ? 0 : 1); i < m.legs[k].waypoints_m.size(); ++i)
        out << coordinate(geo, m.legs[k].waypoints_m[i]) << "\n";  // consecutive legs share their hangar's pad
    out << "</coordinates></LineString></Placemark>\n";
  }
  // The drones themselves: a time-stamped track per mission, every waypoint at its time (standing on
  // each stop's pad from landing to take-off), which the time slider plays.
  out << "<Folder><name>Drones in time</name>\n";
  for (const PlanMissionDoc& m : plan.missions) {
    out << "<Placemark><name>Drone of mission " << escape(m.id) << "</name><styleUrl>#layer-" << m.layer_m
        << "</styleUrl>\n<gx:Track>" << mode << "\n";
    for (const PlanLegDoc& leg : m.legs)
      for (double t : leg.times_s) out << "<when>" << utc_after(plan.epoch_utc, t) << "</when>\n";
    for (const PlanLegDoc& leg : m.legs)
      for (const Vec3& p : leg.waypoints_m) {
        std::string c = coordinate(geo, p);
        for (char& ch : c)
          if (ch == ',') ch = ' ';
        out << "<gx:coord>" << c << "</gx:coord>\n";
      }
    out << "</gx:Track></Placemark>\n";
  }
  out << "</Folder>\n</Document>\n</kml>\n";
  return out.str();
}

}  // namespace hp
