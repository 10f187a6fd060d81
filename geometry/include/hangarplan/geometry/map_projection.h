#pragma once
// A map projection PROJ knows ("EPSG:7415" RD New + NAP, "EPSG:2263" New York Long Island in US feet,
// "EPSG:32618" UTM 18N, ...) to WGS 84, and the mesh stage that puts a model given in one into the
// planning frame: a local east-north-up frame (Georef) around an origin, heights kept as the CRS's
// heights above its datum (NAP, NAVD88: mean sea level to a few decimetres), in metres.

#include <memory>
#include <optional>
#include <string>

#include "hangarplan/geometry/georef.h"
#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

// "EPSG:7415" from the ways files write it: "EPSG:7415", "https://www.opengis.net/def/crs/EPSG/0/7415",
// "urn:ogc:def:crs:EPSG::7415" (and "urn:ogc:def:crs:EPSG:2.1:7415"); anything else as given.
std::string normalized_crs(const std::string& crs);

class MapProjection {
 public:
  // Throws SettingError (map_projection) with PROJ's reason when it does not know the CRS.
  explicit MapProjection(const std::string& crs);
  ~MapProjection();
  MapProjection(const MapProjection&) = delete;
  MapProjection& operator=(const MapProjection&) = delete;

  // Latitude and longitude (degrees; alt_m 0) of a point given in the CRS's horizontal units.
  LatLonAlt to_wgs84(double x, double y) const;
  double vertical_unit_m() const { return vertical_unit_m_; }  // metres per unit of the CRS's heights
  // Whether the CRS has a vertical datum (RD New + NAP does, RD New alone does not): only then are
  // the model's heights above mean sea level.
  bool has_heights() const { return has_heights_; }
  const std::string& name() const { return name_; }            // PROJ's, e.g. "Amersfoort / RD New + NAP height"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double vertical_unit_m_ = 1.0;
  bool has_heights_ = false;
  std::string name_;
};

// The origin a model in a CRS gets when the scenario gives none: the middle of its footprint, at the
// datum's zero (its height above mean sea level unknown if the CRS has no vertical datum).
GeoOrigin centre_origin(const Box3& bounds_in_crs, const MapProjection& crs);

// Every vertex from the CRS into the planning frame at the origin: (lat, lon) through PROJ, then the
// ground point's x, y in the local frame, and z = height * vertical unit - origin.alt_m.
void to_planning_frame(TriangleMesh& mesh, const MapProjection& crs, const GeoOrigin& origin);

}  // namespace hp
