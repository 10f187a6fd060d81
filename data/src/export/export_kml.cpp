#include <cstdio>
#include <sstream>

#include "hangarplan/data/exporters.h"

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
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.10f,%.10f,%.3f", g.lon, g.lat, g.alt_m);
  return buffer;
}

}  // namespace

std::string export_kml(const PlanDoc& plan, const Georef& geo) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
      << "<name>hangarplan</name>\n<description>" << escape(kAmslNote) << "</description>\n";
  for (int layer : plan.layers_m)
    out << "<Style id=\"layer-" << layer << "\"><LineStyle><color>" << kml_colour(layer_colour(plan, layer))
        << "</color><width>3</width></LineStyle></Style>\n";
  out << "<Folder><name>Hangars</name>\n";
  for (const PlanHangarDoc& h : plan.hangars)
    out << "<Placemark><name>" << escape(h.id) << "</name><Point><altitudeMode>absolute</altitudeMode><coordinates>"
        << coordinate(geo, h.position_m) << "</coordinates></Point></Placemark>\n";
  out << "</Folder>\n";
  for (const PlanMissionDoc& m : plan.missions) {
    out << "<Placemark><name>Mission " << escape(m.id) << " (" << m.layer_m << " m)</name><styleUrl>#layer-" << m.layer_m
        << "</styleUrl>\n<LineString><altitudeMode>absolute</altitudeMode><coordinates>\n";
    for (std::size_t k = 0; k < m.legs.size(); ++k)
      for (std::size_t i = (k == 0 ? 0 : 1); i < m.legs[k].waypoints_m.size(); ++i)
        out << coordinate(geo, m.legs[k].waypoints_m[i]) << "\n";  // consecutive legs share their hangar's pad
    out << "</coordinates></LineString></Placemark>\n";
  }
  out << "</Document>\n</kml>\n";
  return out.str();
}

}  // namespace hp
