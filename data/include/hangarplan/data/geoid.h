#pragma once
// Heights above the WGS 84 ellipsoid from heights above mean sea level: h = H + N, with N the EGM96
// geoid height there (PROJ's vgridshift over egm96_15.gtx, the 15' grid in Debian's proj-data).
// F3548 volumes (and, per RFC 7946, GeoJSON) need h; the planning frame's origin gives H.

#include <memory>

namespace hp {

class Egm96Geoid {
 public:
  // Throws OutputError naming the grid when PROJ cannot open it (proj-data not installed).
  Egm96Geoid();
  ~Egm96Geoid();
  Egm96Geoid(const Egm96Geoid&) = delete;
  Egm96Geoid& operator=(const Egm96Geoid&) = delete;

  // N in metres (NYC: about -32.6 m; the Netherlands: about +43 m).
  double geoid_height_m(double lat_deg, double lon_deg) const;
  double ellipsoid_height_m(double lat_deg, double lon_deg, double amsl_m) const { return amsl_m + geoid_height_m(lat_deg, lon_deg); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hp
