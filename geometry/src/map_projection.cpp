#include "hangarplan/geometry/map_projection.h"

#include <proj.h>

#include <cmath>
#include <regex>
#include <stdexcept>

#include "hangarplan/geometry/errors.h"

namespace hp {

std::string normalized_crs(const std::string& crs) {
  static const std::regex url(R"(^https?://www\.opengis\.net/def/crs/EPSG/[^/]+/(\d+)$)", std::regex::icase);
  static const std::regex urn(R"(^urn:ogc:def:crs:EPSG:[^:]*:(\d+)$)", std::regex::icase);
  std::smatch m;
  if (std::regex_match(crs, m, url) || std::regex_match(crs, m, urn)) return "EPSG:" + m[1].str();
  return crs;
}

struct MapProjection::Impl {
  PJ_CONTEXT* context = proj_context_create();
  PJ* to_lonlat = nullptr;
  ~Impl() {
    if (to_lonlat) proj_destroy(to_lonlat);
    proj_context_destroy(context);
  }
  std::string error() const { return proj_context_errno_string(context, proj_context_errno(context)); }
};

namespace {

// Metres per unit of the first axis of a CRS's coordinate system.
double axis_unit_m(PJ_CONTEXT* context, const PJ* crs) {
  PJ* cs = proj_crs_get_coordinate_system(context, crs);
  double factor = 1.0;
  if (cs) {
    proj_cs_get_axis_info(context, cs, 0, nullptr, nullptr, nullptr, &factor, nullptr, nullptr, nullptr);
    proj_destroy(cs);
  }
  return factor > 0.0 ? factor : 1.0;
}

}  // namespace

MapProjection::MapProjection(const std::string& crs_text) : impl_(std::make_unique<Impl>()) {
  proj_log_level(impl_->context, PJ_LOG_NONE);
  const std::string crs_name = normalized_crs(crs_text);
  PJ* crs = proj_create(impl_->context, crs_name.c_str());
  if (!crs) throw SettingError(Setting::map_projection, "PROJ does not know the CRS \"" + crs_text + "\" (" + impl_->error() + ")");
  const char* name = proj_get_name(crs);
  name_ = name ? name : crs_name;
  // Heights: in the vertical part of a compound CRS, else in the horizontal units (a 2-D CRS in feet
  // has its heights in feet, as the city models that use one do).
  if (proj_get_type(crs) == PJ_TYPE_COMPOUND_CRS) {
    PJ* vertical = proj_crs_get_sub_crs(impl_->context, crs, 1);
    vertical_unit_m_ = vertical ? axis_unit_m(impl_->context, vertical) : 1.0;
    has_heights_ = vertical != nullptr;
    if (vertical) proj_destroy(vertical);
  } else {
    vertical_unit_m_ = axis_unit_m(impl_->context, crs);
  }
  const PJ_TYPE type = proj_get_type(crs);
  proj_destroy(crs);
  if (type == PJ_TYPE_GEOGRAPHIC_2D_CRS || type == PJ_TYPE_GEOGRAPHIC_3D_CRS)
    throw SettingError(Setting::map_projection, "\"" + crs_text + "\" is a geographic CRS (degrees): a mesh needs a projected one (metres or feet)");
  PJ* op = proj_create_crs_to_crs(impl_->context, crs_name.c_str(), "EPSG:4326", nullptr);
  if (!op) throw SettingError(Setting::map_projection, "PROJ finds no way from \"" + crs_text + "\" to WGS 84 (" + impl_->error() + ")");
  // Easting, northing in; longitude, latitude out, whatever the CRSs' official axis order.
  impl_->to_lonlat = proj_normalize_for_visualization(impl_->context, op);
  proj_destroy(op);
  if (!impl_->to_lonlat) throw SettingError(Setting::map_projection, "PROJ cannot order the axes of \"" + crs_text + "\" (" + impl_->error() + ")");
}

MapProjection::~MapProjection() = default;

LatLonAlt MapProjection::to_wgs84(double x, double y) const {
  const PJ_COORD out = proj_trans(impl_->to_lonlat, PJ_FWD, proj_coord(x, y, 0.0, 0.0));
  return {out.lpzt.phi, out.lpzt.lam, 0.0};
}

GeoOrigin centre_origin(const Box3& b, const MapProjection& crs) {
  const LatLonAlt c = crs.to_wgs84(0.5 * (b.min.x + b.max.x), 0.5 * (b.min.y + b.max.y));
  return {c.lat, c.lon, 0.0, crs.has_heights()};
}

void to_planning_frame(TriangleMesh& mesh, const MapProjection& crs, const GeoOrigin& origin) {
  const Georef frame(origin);
  for (Vec3& v : mesh.vertices) {
    LatLonAlt g = crs.to_wgs84(v.x, v.y);
    if (!std::isfinite(g.lat) || !std::isfinite(g.lon))
      throw SettingError(Setting::map_projection, "a vertex at (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ") is outside the area of " + crs.name());
    g.alt_m = v.z * crs.vertical_unit_m();
    v = frame.to_local(g);
  }
}

}  // namespace hp
