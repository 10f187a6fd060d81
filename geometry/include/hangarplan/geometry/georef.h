#pragma once
// Local planning frame (x east, y north, z up, metres) <-> WGS84 through GeographicLib's LocalCartesian
// at the plan's origin. The frame is flat (a city, or the paper's grid, as the planner saw it), so a
// point's latitude and longitude are those of its ground point (x, y, 0) on the tangent plane, and its
// altitude is stated separately: AMSL = origin.alt_m + z, or relative to a hangar's pad.

#include <memory>

#include "hangarplan/geometry/vec.h"

namespace hp {

// Where the planning frame is on Earth: its (0, 0, 0) at lat, lon, and alt_m above mean sea level.
struct GeoOrigin {
  double lat = 0.0;
  double lon = 0.0;
  double alt_m = 0.0;  // height of the frame's z = 0 above mean sea level
  // false: nobody said how high the frame is (a scenario's origin without alt_m, a map projection
  // without heights): alt_m 0 stands in for it, and an export that needs heights above mean sea level
  // or the ellipsoid must not pretend to know them.
  bool alt_known = true;
};

struct LatLonAlt {
  double lat = 0.0;
  double lon = 0.0;
  double alt_m = 0.0;  // AMSL
};

class Georef {
 public:
  explicit Georef(const GeoOrigin& origin);
  ~Georef();
  LatLonAlt to_wgs84(Vec3 local) const;
  Vec3 to_local(const LatLonAlt& g) const;
  const GeoOrigin& origin() const { return origin_; }

 private:
  struct Impl;
  GeoOrigin origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hp
