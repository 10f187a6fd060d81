#include "hangarplan/geometry/georef.h"

#include <GeographicLib/LocalCartesian.hpp>

namespace hp {

struct Georef::Impl {
  GeographicLib::LocalCartesian frame;
};


Georef::Georef(const GeoOrigin& origin) : origin_(origin), impl_(std::make_unique<Impl>()) {
  impl_->frame = GeographicLib::LocalCartesian(origin.lat, origin.lon, 0.0);
}

Georef::~Georef() = default;

LatLonAlt Georef::to_wgs84(Vec3 p) const {
  LatLonAlt g;
  double h = 0.0;
  impl_->frame.Reverse(p.x, p.y, 0.0, g.lat, g.lon, h);
  g.alt_m = origin_.alt_m + p.z;
  return g;
}

Vec3 to_local_impl(const GeographicLib::LocalCartesian& frame, const LatLonAlt& g, double origin_alt) {
  // The ground point's ellipsoidal height h is the one at which the tangent-plane z is 0 (Newton).
  double h = 0.0, x = 0.0, y = 0.0, z = 0.0;
  for (int k = 0; k < 4; ++k) {
    frame.Forward(g.lat, g.lon, h, x, y, z);
    h -= z;
  }
  frame.Forward(g.lat, g.lon, h, x, y, z);
  return {x, y, g.alt_m - origin_alt};
}

Vec3 Georef::to_local(const LatLonAlt& g) const { return to_local_impl(impl_->frame, g, origin_.alt_m); }

}  // namespace hp
