#include "hangarplan/data/plan_reader.h"

#include <cmath>

#include "hangarplan/data/json_view.h"
#include "hangarplan/data/utc_time.h"
#include "mesh_world_keys.h"

namespace hp {
namespace {

// The plausible range of a plan's numbers (docs/FORMATS.md): a place within 10 000 km of the frame's
// origin, a time within 10^9 s (31 years) of the epoch, a length up to 10^8 m. Beyond them a plan is
// damaged or made by hand, and its distances and dates would overflow.
constexpr double kMaxCoordinate_m = 1e7, kMaxTime_s = 1e9, kMaxLength_m = 1e8;

double coordinate(const JsonView& v) {
  const double x = v.number();
  if (std::fabs(x) > kMaxCoordinate_m) v.fail("expected a coordinate within 1e7 m (10 000 km) of the frame's origin, got " + v.raw().dump());
  return x;
}

// A time after the epoch (signed: a delay, which may be early).
double time_s(const JsonView& v, bool signed_time = false) {
  const double t = signed_time ? v.number() : v.non_negative();
  if (std::fabs(t) > kMaxTime_s)
    v.fail(std::string("expected a time of at most 1e9 s (31 years) ") + (signed_time ? "in size" : "after the epoch") + ", got " + v.raw().dump());
  return t;
}

double length_m(const JsonView& v) {
  const double x = v.non_negative();
  if (x > kMaxLength_m) v.fail("expected a length of at most 1e8 m, got " + v.raw().dump());
  return x;
}

double bounded_positive(const JsonView& v, double max, const char* what) {
  const double x = v.positive();
  if (x > max) v.fail(std::string("expected ") + what + ", got " + v.raw().dump());
  return x;
}

Vec3 point3(const JsonView& v) {
  if (v.size() != 3) v.fail("expected [x, y, z] in metres");
  return {coordinate(v[0]), coordinate(v[1]), coordinate(v[2])};
}

std::size_t count(const JsonView& v) {
  const long long n = v.integer();
  if (n < 0) v.fail("expected a count >= 0");
  return static_cast<std::size_t>(n);
}

std::optional<double> optional_time(const JsonView& v) {
  if (v.raw().is_null()) return std::nullopt;
  return time_s(v);
}

int small_int(const JsonView& v) {
  const long long n = v.integer();
  if (n < -1000000000LL || n > 1000000000LL) v.fail("expected an integer of at most 1e9 in size");
  return static_cast<int>(n);
}

GridWorldDoc read_grid(const JsonView& world) {
  GridWorldDoc g;
  g.rows = small_int(world.at("rows"));
  g.cols = small_int(world.at("cols"));
  g.cell_m = world.at("cell_m").positive();
  if (g.rows <= 0 || g.cols <= 0 || g.rows > 10000 || g.cols > 10000) world.fail("rows and cols must be in [1, 10000]");
  const JsonView heights = world.at("heights_m");
  if (heights.size() != static_cast<std::size_t>(g.rows)) heights.fail("expected one row per grid row");
  for (int r = 0; r < g.rows; ++r) {
    if (heights[r].size() != static_cast<std::size_t>(g.cols)) heights[r].fail("expected one value per grid column");
    for (int c = 0; c < g.cols; ++c) g.heights_m.push_back(small_int(heights[r][c]));
  }
  return g;
}

MeshWorldDoc read_mesh(const JsonView& world) {
  MeshWorldDoc m;
  const JsonView sources = world.at("sources");
  for (std::size_t k = 0; k < sources.size(); ++k) m.source.files.push_back(sources[k].string());
  m.source.scale = world.at("scale").positive();
  const std::string up = world.at("up").string();
  if (up != "z" && up != "y") world.at("up").fail("expected \"z\" or \"y\"");
  m.source.up = up == "y" ? UpAxis::y : UpAxis::z;
  m.source.offset_m = point3(world.at("offset_m"));
  if (auto lod = world.find("lod")) m.source.lod = lod->string();
  if (auto crs = world.find("crs")) m.source.crs = crs->string();
  m.resolution_m = world.at("resolution_m").positive();
  m.lattice_m = world.at("lattice_m").positive();
  const std::string fill = world.at("fill").string();
  if (fill != "solid" && fill != "surface") world.at("fill").fail("expected \"solid\" or \"surface\"");
  m.fill_interior = fill == "solid";
  m.classes.obstacles = read_obstacle_classes(world);
  m.classes.ground = read_ground_classes(world);
  if (auto x = world.find("layers_reference")) m.layers_reference = read_layers_reference(*x);
  if (auto x = world.find("ground_step_m")) m.ground_step_m = x->positive();
  m.clearance_m = world.at("clearance_m").non_negative();
  const JsonView bounds = world.at("bounds_m");
  if (bounds.size() != 2) bounds.fail("expected [[x, y, z], [x, y, z]]");
  m.bounds_m = {point3(bounds[0]), point3(bounds[1])};
  m.triangles = count(world.at("triangles"));
  const JsonView files = world.at("import");
  for (std::size_t k = 0; k < files.size(); ++k) {
    const JsonView f = files[k];
    m.import.push_back({.path = f.at("path").string(),
                        .meshes = count(f.at("meshes")),
                        .triangles = count(f.at("triangles")),
                        .dropped_degenerate = count(f.at("dropped_degenerate")),
                        .dropped_non_triangle = count(f.at("dropped_non_triangle")),
                        .unused_vertices = count(f.at("unused_vertices"))});
  }
  return m;
}

PlanLegDoc read_leg(const JsonView& leg, const PlanDoc& p) {
  PlanLegDoc d;
  d.from = leg.at("from").string();
  d.to = leg.at("to").string();
  if (!p.hangar(d.from)) leg.at("from").fail("unknown hangar \"" + d.from + "\"");
  if (!p.hangar(d.to)) leg.at("to").fail("unknown hangar \"" + d.to + "\"");
  d.length_m = length_m(leg.at("length_m"));
  d.planner = leg.at("planner").string();
  d.stopped_by = leg.at("stopped_by").string();
  if (d.stopped_by != "completed" && d.stopped_by != "iterations" && d.stopped_by != "clock")
    leg.at("stopped_by").fail("expected \"completed\", \"iterations\" or \"clock\"");
  const JsonView verified = leg.at("verified");
  d.collision_free = verified.at("collision_free").boolean();
  if (!d.collision_free) verified.at("collision_free").fail("this leg is not verified collision-free; refusing to export it");
  d.within_range = verified.at("within_range").boolean();
  if (!d.within_range) verified.at("within_range").fail("this leg is longer than the drone's range; refusing to export it");
  d.checker = verified.at("checker").string();
  if (auto c = verified.find("min_clearance_m")) d.min_clearance_m = c->number();
  const JsonView w = leg.at("waypoints_m");
  if (w.size() < 2) w.fail("expected at least two waypoints");
  for (std::size_t i = 0; i < w.size(); ++i) d.waypoints_m.push_back(point3(w[i]));
  const JsonView t = leg.at("times_s");
  if (t.size() != w.size()) t.fail("expected one time per waypoint (" + std::to_string(w.size()) + "), got " + std::to_string(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    d.times_s.push_back(time_s(t[i]));
    if (i > 0 && d.times_s[i] < d.times_s[i - 1]) t[i].fail("times must not decrease along a leg");
  }
  return d;
}

PlanScheduleDoc read_schedule(const JsonView& s, std::size_t legs) {
  PlanScheduleDoc d;
  d.strategy = s.at("strategy").string();
  d.release_s = time_s(s.at("release_s"));
  d.start_wait_s = time_s(s.at("start_wait_s"));
  const JsonView stops = s.at("stops");
  if (stops.size() + 1 != legs && legs != 0) stops.fail("expected one stop between consecutive legs");
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const JsonView t = stops[i];
    d.stops.push_back({.hangar = t.at("hangar").string(),
                       .arrive_s = time_s(t.at("arrive_s")),
                       .soc_arrive = t.at("soc_arrive").number(),
                       .soc_target = t.at("soc_target").number(),
                       .charge_s = time_s(t.at("charge_s")),
                       .wait_s = time_s(t.at("wait_s")),
                       .depart_s = time_s(t.at("depart_s"))});
  }
  d.flight_s = time_s(s.at("flight_s"));
  d.charge_s = time_s(s.at("charge_s"));
  d.total_s = time_s(s.at("total_s"));
  d.arrive_s = time_s(s.at("arrive_s"));
  d.soc_at_goal = s.at("soc_at_goal").number();
  return d;
}

PlanMissionDoc read_mission(const JsonView& m, const PlanDoc& p) {
  PlanMissionDoc d;
  d.id = m.at("id").string();
  d.start = m.at("start").string();
  d.goal = m.at("goal").string();
  d.release_s = time_s(m.at("release_s"));
  d.layer_m = small_int(m.at("layer_m"));
  d.layer_pinned = m.at("layer_pinned").boolean();
  d.assigned_layer_m = m.find("assigned_layer_m") ? small_int(*m.find("assigned_layer_m")) : d.layer_m;
  if (auto a = m.find("alone"); a && !a->raw().is_null()) {
    d.alone = PlanAloneDoc{small_int(a->at("layer_m")), {}};
    const JsonView route = a->at("hangar_sequence");
    for (std::size_t k = 0; k < route.size(); ++k) d.alone->hangar_sequence.push_back(route[k].string());
  }
  const JsonView pr = m.at("priority");
  d.priority = {pr.at("L").number(), pr.at("C").number(), pr.at("T").number(), pr.at("G").number(), pr.at("P").number()};
  const JsonView sequence = m.at("hangar_sequence");
  for (std::size_t k = 0; k < sequence.size(); ++k) d.hangar_sequence.push_back(sequence[k].string());
  d.coarse_length_m = length_m(m.at("coarse_length_m"));
  d.length_m = length_m(m.at("length_m"));
  d.replans = small_int(m.at("replans"));
  d.delay_s = time_s(m.at("delay_s"), true);
  const JsonView legs = m.at("legs");
  for (std::size_t l = 0; l < legs.size(); ++l) d.legs.push_back(read_leg(legs[l], p));
  if (auto s = m.find("schedule")) d.schedule = read_schedule(*s, d.legs.size());
  return d;
}

}  // namespace

const PlanHangarDoc* PlanDoc::hangar(const std::string& id) const {
  for (const auto& h : hangars)
    if (h.id == id) return &h;
  return nullptr;
}

PlanDoc parse_plan(const std::string& text, const std::string& file) {
  const nlohmann::json doc = parse_json_text(text, file);
  const JsonView top(doc, file);
  PlanDoc p;
  p.file = file;
  if (top.at("format").string() != kPlanFormat) top.at("format").fail("expected \"" + std::string(kPlanFormat) + "\"");
  const JsonView seed = top.at("seed");
  if (!seed.raw().is_number_unsigned()) seed.fail("expected a seed >= 0");
  p.seed = seed.raw().get<std::uint64_t>();
  p.epoch_utc = top.at("epoch_utc").string();
  if (!is_rfc3339(p.epoch_utc)) top.at("epoch_utc").fail("expected an RFC 3339 time such as \"2026-01-01T08:00:00Z\", got \"" + p.epoch_utc + "\"");
  const JsonView world = top.at("world");
  const std::string kind = world.at("kind").string();
  if (kind == "grid") p.world = read_grid(world);
  else if (kind == "mesh") p.world = read_mesh(world);
  else world.at("kind").fail("expected \"grid\" or \"mesh\"");
  if (auto o = world.find("origin")) {
    const JsonView alt = o->at("alt_m");
    p.origin = GeoOrigin{o->at("lat").number(), o->at("lon").number(), alt.is_null() ? 0.0 : alt.number(), !alt.is_null()};
    if (std::abs(p.origin->lat) > 90 || std::abs(p.origin->lon) > 180) o->fail("latitude or longitude out of range");
  }
  const JsonView layers = top.at("layers_m");
  for (std::size_t k = 0; k < layers.size(); ++k) p.layers_m.push_back(small_int(layers[k]));
  const JsonView d = top.at("drone");
  p.drone = {bounded_positive(d.at("speed_mps"), 1000.0, "a speed of at most 1000 m/s"),
             bounded_positive(d.at("endurance_s"), kMaxTime_s, "an endurance of at most 1e9 s"),
             bounded_positive(d.at("range_m"), kMaxLength_m, "a range of at most 1e8 m"),
             bounded_positive(d.at("charge_range_m"), kMaxLength_m, "a range of at most 1e8 m"),
             length_m(d.at("radius_m")),
             length_m(d.at("safety_margin_m"))};
  const JsonView f = top.at("fleet");
  p.fleet = {.rules = {.separation_m = length_m(f.at("separation_m")),
                       .vertical_separation_m = length_m(f.at("vertical_separation_m")),
                       .pad_turnaround_s = time_s(f.at("pad_turnaround_s")),
                       .time_buffer_s = f.find("time_buffer_s") ? time_s(*f.find("time_buffer_s")) : 0.0},
             .pads = small_int(f.at("pads")),
             .goal_dwell_s = optional_time(f.at("goal_dwell_s")),
             .planner = f.at("planner").string(),
             .violations = count(f.at("violations")),
             .total_delay_s = f.at("total_delay_s").number()};
  if (p.fleet.planner != "fleet" && p.fleet.planner != "isolated") f.at("planner").fail("expected \"fleet\" or \"isolated\"");
  const JsonView hangars = top.at("hangars");
  for (std::size_t k = 0; k < hangars.size(); ++k) {
    const JsonView h = hangars[k];
    p.hangars.push_back({.id = h.at("id").string(),
                         .position_m = {coordinate(h.at("x_m")), coordinate(h.at("y_m")), coordinate(h.at("z_m"))},
                         .pads = small_int(h.at("pads"))});
    if (p.hangars.back().pads < 1) h.at("pads").fail("expected at least one pad");
  }
  const JsonView c = top.at("charging");
  p.charging = {c.at("preset").string(), c.at("strategy").string(), c.at("t_1c_s").positive(), c.at("reserve_soc").non_negative(),
                c.find("min_stop_s") ? time_s(*c.find("min_stop_s")) : 0.0};
  const JsonView missions = top.at("missions");
  for (std::size_t k = 0; k < missions.size(); ++k) p.missions.push_back(read_mission(missions[k], p));
  const JsonView unplanned = top.at("unplanned");
  for (std::size_t k = 0; k < unplanned.size(); ++k)
    p.unplanned.push_back({.id = unplanned[k].at("id").string(), .reason = unplanned[k].at("reason").string()});
  const JsonView bookings = top.at("pad_bookings");
  for (std::size_t k = 0; k < bookings.size(); ++k) {
    const JsonView b = bookings[k];
    p.pad_bookings.push_back({.hangar = b.at("hangar").string(),
                              .pad = small_int(b.at("pad")),
                              .mission = b.at("mission").string(),
                              .from_s = time_s(b.at("from_s")),
                              .to_s = optional_time(b.at("to_s"))});
  }
  return p;
}

PlanDoc read_plan(const std::string& file) { return parse_plan(read_json_text(file), file); }

}  // namespace hp
