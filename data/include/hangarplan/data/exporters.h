#pragma once
// The route exports: each reads a PlanDoc (plan.json read back) and returns what to write.

#include <string>
#include <vector>

#include "hangarplan/geometry/text_format.h"  // formatted, for every exporter
#include "hangarplan/data/geoid.h"
#include "hangarplan/geometry/georef.h"
#include "hangarplan/data/plan_document.h"
#include "hangarplan/geometry/mesh_classes.h"

namespace hp {

struct ExportFile {
  std::string name;  // file name inside the output folder
  std::string content;
};

// RFC 7946 GeoJSON: [lon, lat, height above the WGS 84 ellipsoid]; a LineString per leg, a Point per hangar.
std::string export_geojson(const PlanDoc& plan, const Georef& geo, const Egm96Geoid& geoid);
// KML: a Placemark per mission (absolute altitudes), one style per layer, hangars as placemarks.
std::string export_kml(const PlanDoc& plan, const Georef& geo);
// QGroundControl .plan files, one per flight (hangar to hangar), altitudes relative to the start pad.
std::vector<ExportFile> export_qgc(const PlanDoc& plan, const Georef& geo);
// MAVLink plain-text missions (QGC WPL 110), one per flight.
std::vector<ExportFile> export_wpl(const PlanDoc& plan, const Georef& geo);
// ASTM F3548-21 operational intents, one per mission, as JSON: a Volume4D per flight segment (cut into
// pieces of at most max_piece_s), its outline the segment's rectangle grown by horizontal_m on every
// side (a circle of that radius round a climb or descent), its altitude band the segment's heights
// +- vertical_m above the WGS 84 ellipsoid (the geoid height added to the plan's AMSL heights), its
// time the piece's +- time_s, in UTC from the plan's epoch.
struct F3548Buffers {
  double horizontal_m;  // half the plan's separation_m: volumes of drones that keep it do not touch
  double vertical_m;    // half the plan's vertical_separation_m
  double time_s;        // before and after each piece: 5 s for clocks and the drone's own timing, and the plan's time_buffer_s
  double max_piece_s;
};
F3548Buffers f3548_buffers(const PlanDoc& plan);
std::string export_f3548(const PlanDoc& plan, const Georef& geo, const Egm96Geoid& geoid);
// One row per waypoint: mission, leg, index, x, y, z, lat, lon, alt, time.
std::string export_csv(const PlanDoc& plan, const Georef& geo);
// A top view (buildings, hangars, routes by layer, legend, scale bar, north arrow) and, when the plan
// has schedules, the SOC over time of each mission (second file; empty otherwise).
struct SvgPictures {
  std::string map;
  std::string soc;
};
SvgPictures export_svg(const PlanDoc& plan);
// A 3-D scene (the world and the routes as tubes coloured by layer) written by assimp's glTF 2
// exporter to path (binary: .glb).
void export_gltf(const PlanDoc& plan, const std::string& path, bool binary);
// One self-contained HTML page (data/src/export/viewer/viewer.html with the plan in it): the fleet in
// time over a top view and a 3-D view, pads, charging, separation, and each mission's details.
std::string export_html(const PlanDoc& plan);

// A mesh plan's world as the plan flew it: the meshes it names, imported, its classes selected.
SelectedMesh plan_world_mesh(const PlanDoc& plan);

// Altitude references, stated in every format.
inline constexpr const char* kAmslNote = "altitudes AMSL: origin alt_m + z of the planning frame";
inline constexpr const char* kEllipsoidNote = "heights above the WGS 84 ellipsoid: origin alt_m + z (AMSL) + the EGM96 geoid height";
inline constexpr const char* kRelativeNote = "altitudes relative to the flight's start pad (home)";
// When the plan's origin has no alt_m: heights are stated over the frame's z = 0, not above the sea.
inline constexpr const char* kUnknownAltNote =
    "the height of the planning frame above mean sea level is unknown (world.origin has no alt_m): heights are above the frame's z = 0";

// The colour of a layer (#rrggbb), from the lowest to the highest.
std::string layer_colour(const PlanDoc& plan, int layer_m);
// "mission-<id>-leg-<k>-<from>-<to>-at-<take-off, UTC, 20260101T002730Z>" with unsafe characters replaced.
std::string flight_name(const PlanDoc& plan, const PlanMissionDoc& m, std::size_t leg);

}  // namespace hp
