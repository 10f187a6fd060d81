#include "hangarplan/data/geoid.h"

#include <cmath>
#include <string>

#include <proj.h>

#include "hangarplan/geometry/errors.h"

namespace hp {

namespace {
constexpr const char* kGrid = "egm96_15.gtx";
}

struct Egm96Geoid::Impl {
  PJ_CONTEXT* context = nullptr;
  PJ* shift = nullptr;
  ~Impl() {
    if (shift) proj_destroy(shift);
    if (context) proj_context_destroy(context);
  }
};

Egm96Geoid::Egm96Geoid() : impl_(std::make_unique<Impl>()) {
  impl_->context = proj_context_create();
  proj_log_level(impl_->context, PJ_LOG_NONE);
  // Degrees in and out; z_out = z_in + N.
  const std::string pipeline = std::string("+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad +step +proj=vgridshift +grids=") +
                               kGrid + " +multiplier=1 +step +proj=unitconvert +xy_in=rad +xy_out=deg";
  impl_->shift = proj_create(impl_->context, pipeline.c_str());
  if (!impl_->shift)
    throw OutputError(kGrid, std::string("PROJ cannot open the EGM96 geoid grid (") +
                                 proj_context_errno_string(impl_->context, proj_context_errno(impl_->context)) +
                                 "); install Debian's proj-data, or set PROJ_DATA to a folder holding it");
}

Egm96Geoid::~Egm96Geoid() = default;

double Egm96Geoid::geoid_height_m(double lat_deg, double lon_deg) const {
  const PJ_COORD out = proj_trans(impl_->shift, PJ_FWD, proj_coord(lon_deg, lat_deg, 0.0, 0.0));
  if (!std::isfinite(out.xyz.z))
    throw OutputError(kGrid, "no geoid height at lat " + std::to_string(lat_deg) + ", lon " + std::to_string(lon_deg));
  return out.xyz.z;
}

}  // namespace hp
