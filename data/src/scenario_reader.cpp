#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/data/utc_time.h"
#include "hangarplan/geometry/tile_grid.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "hangarplan/charging/strategy.h"
#include "hangarplan/data/json_view.h"
#include "hangarplan/geometry/map_projection.h"
#include "hangarplan/planning/planner_registry.h"
#include "hangarplan/planning/random_missions.h"
#include "mesh_world_keys.h"

namespace hp {
namespace {

// The docked preset's reserve: a quarter of the battery left at every landing, for wind, a missed
// approach and the hover before the dock opens (our choice; FORMATS: "drone").
constexpr double kDockedReserveSoc = 0.25;

constexpr std::string_view kFormat = "hangarplan.scenario/1";

// The names of strategies and planners, parsed the same way from the scenario and the command line;
// fail reports at the key or the option.
template <class Fail>
StrategyChoice strategy_named(const std::string& name, Fail fail) {
  const auto choice = parse_strategy(name);
  if (!choice) fail("unknown strategy \"" + name + "\" (expected CC100, DCC, MCC100, DMCC or <cc|mcc>+<full|dynamic>)");
  return *choice;
}

template <class Fail>
PlannerKind planner_named(const std::string& name, Fail fail) {
  const auto kind = parse_planner(name);
  if (!kind) fail("unknown planner \"" + name + "\" (expected " + planner_list() + ")");
  return *kind;
}

int int_in(const JsonView& v, long long lo, long long hi, const std::string& what) {
  const long long x = v.integer();
  if (x < lo || x > hi) v.fail("expected " + what + " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
  return static_cast<int>(x);
}

// grid: nothing in a mesh world, where there are no cells.
Cell read_cell(const JsonView& v, const GridSpec* grid) {
  if (!grid) v.fail("cells exist only in grid worlds; give a point (xy_m, or x_m and y_m) in mesh worlds");
  if (v.size() != 2) v.fail("expected [row, col]");
  return {int_in(v[0], 1, grid->rows, "a row") - 1, int_in(v[1], 1, grid->cols, "a column") - 1};
}

Vec2 read_xy(const JsonView& v) {
  if (v.size() != 2) v.fail("expected [x, y] in metres");
  return {v[0].number(), v[1].number()};
}

// [lon, lat] in WGS 84 degrees.
Vec2 read_lonlat(const JsonView& v) {
  if (v.size() != 2) v.fail("expected [longitude, latitude] in degrees (WGS 84)");
  const double lon = v[0].number(), lat = v[1].number();
  if (lon < -180.0 || lon > 180.0) v[0].fail("expected a longitude in [-180, 180]");
  if (lat < -90.0 || lat > 90.0) v[1].fail("expected a latitude in [-90, 90] (the order is [lon, lat], as in GeoJSON)");
  return {lon, lat};
}

Endpoint read_endpoint(const JsonView& v, const GridSpec* grid) {
  v.only_keys({"cell", "xy_m", "lonlat", "hangar"});
  Endpoint e;
  e.path = v.path();
  const int given = v.has("cell") + v.has("xy_m") + v.has("lonlat") + v.has("hangar");
  if (given != 1) v.fail("expected exactly one of \"cell\", \"xy_m\", \"lonlat\", \"hangar\"");
  if (auto c = v.find("cell")) e.cell = read_cell(*c, grid);
  if (auto p = v.find("xy_m")) e.xy_m = read_xy(*p);
  if (auto p = v.find("lonlat")) e.lonlat = read_lonlat(*p);
  if (auto h = v.find("hangar")) e.hangar = h->string();
  return e;
}

std::vector<int> read_layers(const JsonView& v) {
  std::vector<int> layers;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const int h = int_in(v[k], 1, 120, "a layer height (m, at most the 120 m ceiling)");
    if (!layers.empty() && h <= layers.back()) v[k].fail("layers must be strictly increasing");
    layers.push_back(h);
  }
  if (layers.empty()) v.fail("expected at least one layer");
  return layers;
}

bool is_height(int h, const std::vector<int>& layers) {
  return h == 0 || std::find(layers.begin(), layers.end(), h) != layers.end();
}

std::string layer_list(const std::vector<int>& layers) {
  std::string s = "0";
  for (int h : layers) s += ", " + std::to_string(h);
  return s;
}

GridSpec read_grid(const JsonView& v, const std::vector<int>& layers) {
  v.only_keys({"kind", "rows", "cols", "cell_m", "buildings", "heights_m", "origin"});
  GridSpec g;
  g.rows = int_in(v.at("rows"), 1, 10000, "a row count");
  g.cols = int_in(v.at("cols"), 1, 10000, "a column count");
  g.cell_m = v.at("cell_m").positive();
  if (v.has("buildings") == v.has("heights_m")) v.fail("expected exactly one of \"buildings\" and \"heights_m\"");
  if (auto b = v.find("buildings")) {
    if (!b->is_object()) b->fail("expected an object mapping layer height to building count");
    long long total = 0;
    for (auto it = b->raw().begin(); it != b->raw().end(); ++it) {
      const JsonView count(*it, v.file(), b->path() + "." + it.key());
      int h = -1;
      try {
        std::size_t used = 0;
        h = std::stoi(it.key(), &used);
        if (used != it.key().size()) h = -1;
      } catch (const std::exception&) {
      }
      if (h <= 0 || !is_height(h, layers)) count.fail("key must be one of the layer heights (" + layer_list(layers).substr(3) + ")");
      g.building_counts[h] = int_in(count, 0, 100000000, "a building count");
      total += g.building_counts[h];
    }
    if (total > static_cast<long long>(g.rows) * g.cols)
      b->fail("asks for " + std::to_string(total) + " buildings but the grid has only " +
              std::to_string(static_cast<long long>(g.rows) * g.cols) + " cells");
  }
  if (auto hv = v.find("heights_m")) {
    if (hv->size() != static_cast<std::size_t>(g.rows))
      hv->fail("expected " + std::to_string(g.rows) + " rows, got " + std::to_string(hv->size()));
    for (int r = 0; r < g.rows; ++r) {
      const JsonView row = (*hv)[r];
      if (row.size() != static_cast<std::size_t>(g.cols))
        row.fail("expected " + std::to_string(g.cols) + " values, got " + std::to_string(row.size()));
      for (int c = 0; c < g.cols; ++c) {
        const long long h = row[c].integer();
        if (h < 0 || h > 100000 || !is_height(static_cast<int>(h), layers))
          row[c].fail("expected a building height in {" + layer_list(layers) + "}, got " + std::to_string(h));
        g.heights_m.push_back(static_cast<int>(h));
      }
    }
  }
  return g;
}

GeoOrigin read_origin(const JsonView& o) {
  o.only_keys({"lat", "lon", "alt_m"});
  GeoOrigin g{o.at("lat").number(), o.at("lon").number(), 0.0};
  if (std::fabs(g.lat) > 90.0) o.at("lat").fail("expected a latitude in [-90, 90]");
  if (std::fabs(g.lon) > 180.0) o.at("lon").fail("expected a longitude in [-180, 180]");
  g.alt_known = false;
  if (auto a = o.find("alt_m")) {
    g.alt_m = a->number();
    g.alt_known = true;
  }
  return g;
}

MeshSpec read_mesh(const JsonView& v) {
  v.only_keys({"kind", "sources", "scale", "up", "offset_m", "lod", "crs", "resolution_m", "lattice_m", "fill", "origin", "obstacles", "ground",
               "layers_reference", "ground_step_m", "tile_m"});
  MeshSpec m;
  const std::filesystem::path folder = std::filesystem::absolute(v.file()).parent_path();
  const JsonView sources = v.at("sources");
  if (sources.size() == 0) sources.fail("expected at least one mesh file");
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const std::filesystem::path p(sources[k].string());
    m.source.files.push_back((p.is_absolute() ? p : folder / p).lexically_normal().string());
    std::error_code ec;
    if (std::filesystem::is_directory(m.source.files.back(), ec))
      sources[k].fail(m.source.files.back() + " is a folder: name each mesh file in it (world.sources is a list of files)");
  }
  if (auto x = v.find("scale")) m.source.scale = x->positive();
  if (auto x = v.find("up")) {
    const std::string up = x->string();
    if (up != "z" && up != "y") x->fail("expected \"z\" or \"y\"");
    m.source.up = up == "y" ? UpAxis::y : UpAxis::z;
  }
  if (auto x = v.find("offset_m")) {
    if (x->size() != 3) x->fail("expected [x, y, z] in metres");
    m.source.offset_m = {(*x)[0].number(), (*x)[1].number(), (*x)[2].number()};
  }
  if (auto x = v.find("crs")) {
    try {
      const MapProjection projection(x->string());
    } catch (const SettingError& e) {
      x->fail(e.what());
    }
    m.source.crs = normalized_crs(x->string());
    // The CRS gives the units and the place: a scale or an offset beside it is a mistake.
    if (auto s = v.find("scale"); s && s->number() != 1.0) s->fail("with world.crs the units come from the CRS: remove scale");
    if (auto o = v.find("offset_m")) o->fail("with world.crs the planning frame is placed at world.origin (or the middle of the model): remove offset_m");
    if (m.source.up == UpAxis::y) v.at("up").fail("a model in a map projection is Z-up: remove up");
  }
  if (auto x = v.find("lod")) {
    if (x->is_string()) m.source.lod = x->string();
    else m.source.lod = x->raw().dump();  // 2, as CityJSON 1.0 wrote it
    if (m.source.lod->empty() || m.source.lod->find_first_not_of("0123456789.") != std::string::npos)
      x->fail("expected a level of detail such as \"2.2\" or \"1\"");
  }
  if (auto x = v.find("resolution_m")) m.resolution_m = x->positive();
  if (auto x = v.find("lattice_m")) m.lattice_m = x->positive();
  if (m.lattice_m < m.resolution_m) v.at("lattice_m").fail("the lattice must not be finer than the voxels");
  if (auto x = v.find("fill")) {
    const std::string fill = x->string();
    if (fill != "solid" && fill != "surface") x->fail("expected \"solid\" or \"surface\"");
    m.fill_interior = fill == "solid";
  }
  m.classes.obstacles = read_obstacle_classes(v);
  m.classes.ground = read_ground_classes(v);
  if (auto x = v.find("layers_reference")) m.layers_reference = read_layers_reference(*x);
  if (auto x = v.find("ground_step_m")) {
    m.ground_step_m = x->positive();
    if (m.ground_step_m < m.resolution_m) x->fail("the flight surface's grid must not be finer than the voxels (world.resolution_m)");
  }
  if (auto x = v.find("tile_m")) {
    m.tile_m = x->positive();
    try {
      TileGrid::check_tile_size(m.tile_m, m.resolution_m);
    } catch (const SettingError& e) {
      x->fail(e.what());
    }
  }
  return m;
}

DroneSpec read_drone(const JsonView& v) {
  v.only_keys({"preset", "speed_mps", "endurance_s", "charge_range_factor", "radius_m", "safety_margin_m"});
  DroneSpec d;
  if (auto x = v.find("preset")) {
    const std::string preset = x->string();
    if (preset == "city-tile") {  // a range of 600 m, so that a 1 km city tile needs hangar stops
      d.speed_mps = 5.0;
      d.endurance_s = 120.0;
    } else if (preset == "docked") {  // a docked DJI Matrice 30 (docs/FORMATS.md gives the sources)
      d.speed_mps = 15.0;
      d.endurance_s = 41.0 * 60.0;
    } else if (preset != "paper") {
      x->fail("unknown drone preset \"" + preset + "\" (expected paper, city-tile or docked)");
    }
  }
  if (auto x = v.find("speed_mps")) d.speed_mps = x->positive();
  if (auto x = v.find("endurance_s")) d.endurance_s = x->positive();
  if (auto x = v.find("charge_range_factor")) {
    d.charge_range_factor = x->positive();
    if (d.charge_range_factor > 1.0) x->fail("expected a factor in (0, 1], got " + x->raw().dump());
  }
  if (auto x = v.find("radius_m")) d.radius_m = x->non_negative();
  if (auto x = v.find("safety_margin_m")) d.safety_margin_m = x->non_negative();
  return d;
}

HangarSpec read_hangars(const JsonView& v, const GridSpec* grid) {
  HangarSpec h;
  if (v.is_object()) {
    v.only_keys({"spacing_m", "pads"});
    if (auto s = v.find("spacing_m")) h.spacing_m = s->positive();
    if (auto p = v.find("pads")) h.pads = int_in(*p, 1, 1000, "a number of pads");
    return h;
  }
  if (v.size() == 0) v.fail("expected a generator object or a non-empty list of hangars");
  std::set<std::string> ids;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const JsonView e = v[k];
    e.only_keys({"id", "cell", "x_m", "y_m", "lonlat", "z_m", "pads"});
    HangarEntry entry;
    entry.id = e.at("id").string();
    if (entry.id.empty()) e.at("id").fail("expected a non-empty id");
    if (!ids.insert(entry.id).second) e.at("id").fail("duplicate hangar id \"" + entry.id + "\"");
    entry.where.path = e.path();
    if (e.has("cell") + (e.has("x_m") || e.has("y_m")) + e.has("lonlat") != 1)
      e.fail("expected one of \"cell\", \"x_m\" and \"y_m\", or \"lonlat\"");
    if (auto c = e.find("cell")) entry.where.cell = read_cell(*c, grid);
    else if (auto l = e.find("lonlat")) entry.where.lonlat = read_lonlat(*l);
    else entry.where.xy_m = Vec2{e.at("x_m").number(), e.at("y_m").number()};
    if (auto z = e.find("z_m")) entry.z_m = z->number();
    if (auto p = e.find("pads")) entry.pads = int_in(*p, 1, 1000, "a number of pads");
    h.list.push_back(std::move(entry));
  }
  return h;
}

FleetSpec read_fleet(const JsonView& v) {
  v.only_keys({"separation_m", "vertical_separation_m", "pad_turnaround_s", "time_buffer_s", "goal_dwell_s", "order"});
  FleetSpec f;
  if (auto x = v.find("separation_m")) f.rules.separation_m = x->non_negative();
  if (auto x = v.find("vertical_separation_m")) f.rules.vertical_separation_m = x->non_negative();
  if (auto x = v.find("pad_turnaround_s")) f.rules.pad_turnaround_s = x->non_negative();
  if (auto x = v.find("goal_dwell_s")) f.goal_dwell_s = x->non_negative();
  if (auto x = v.find("time_buffer_s")) {
    f.rules.time_buffer_s = x->non_negative();
    if (f.rules.time_buffer_s > 3600.0) x->fail("a buffer of more than an hour around every reservation is probably not seconds (expected at most 3600 s)");
  }
  if (auto x = v.find("order")) {
    const std::string order = x->string();
    if (order == "priority") f.order = FleetOrder::priority;
    else if (order == "release") f.order = FleetOrder::release;
    else x->fail("expected \"priority\" or \"release\", got " + x->raw().dump());
  }
  return f;
}

double fraction(const JsonView& v) {
  const double x = v.number();
  if (x < 0.0 || x > 1.0) v.fail("expected a value in [0, 1], got " + v.raw().dump());
  return x;
}

std::vector<double> fractions(const JsonView& v) {
  std::vector<double> out;
  for (std::size_t k = 0; k < v.size(); ++k) out.push_back(fraction(v[k]));
  return out;
}

// defaults: what the drone's preset brings (the docked drone keeps a reserve).
ChargingSpec read_charging(const JsonView& v, const ChargingSpec& defaults) {
  v.only_keys({"preset", "strategy", "reserve_soc", "thresholds", "targets", "min_stop_s"});
  ChargingSpec c = defaults;
  if (auto p = v.find("preset")) {
    const auto preset = parse_charging_preset(p->string());
    if (!preset) p->fail("unknown preset \"" + p->string() + "\" (expected paper or physical)");
    c.preset = *preset;
  }
  if (auto p = v.find("reserve_soc")) {
    c.reserve_soc = fraction(*p);
    if (c.reserve_soc >= 1.0) p->fail("a reserve must leave some charge to fly on (expected < 1)");
  }
  if (auto p = v.find("min_stop_s")) {
    c.min_stop_s = p->non_negative();
    if (c.min_stop_s > 86400.0) p->fail("a stop of more than a day on every pad is probably not seconds (expected at most 86400 s)");
  }
  if (auto p = v.find("thresholds")) c.dynamic.thresholds = fractions(*p);
  if (auto p = v.find("targets")) c.dynamic.targets = fractions(*p);
  try {
    c.dynamic.validate();
  } catch (const std::invalid_argument& e) {
    v.fail(std::string("thresholds/targets: ") + e.what());
  }
  if (auto p = v.find("strategy")) c.strategy = strategy_named(p->string(), [&](const std::string& what) { p->fail(what); });
  return c;
}

PlannerSpec read_planner(const JsonView& v) {
  v.only_keys({"name", "paths", "iterations", "time_s", "max_replans", "goal_threshold_steps",
               "neighbourhood_steps", "padding_steps"});
  PlannerSpec p;
  if (auto x = v.find("name")) p.kind = planner_named(x->string(), [&](const std::string& what) { x->fail(what); });
  if (auto x = v.find("paths")) p.params.irrt.paths = int_in(*x, 1, 10000, "a path count");
  if (auto x = v.find("iterations")) p.leg_iterations = static_cast<std::size_t>(int_in(*x, 1, 2000000000, "an iteration budget"));
  if (auto x = v.find("time_s")) p.leg_time_s = x->positive();
  if (auto x = v.find("max_replans")) p.max_replans = int_in(*x, 0, 10000, "a re-plan count");
  if (auto x = v.find("goal_threshold_steps")) p.params.irrt.goal_threshold_steps = x->positive();
  if (auto x = v.find("neighbourhood_steps")) p.params.irrt.neighbourhood_steps = int_in(*x, 1, 16, "a radius");
  if (auto x = v.find("padding_steps")) p.params.irrt.padding_steps = int_in(*x, 0, 1000000, "a padding");
  return p;
}

std::vector<MissionSpec> read_missions(const JsonView& missions, const Scenario& s) {
  if (missions.size() == 0) missions.fail("expected at least one mission");
  std::vector<MissionSpec> out;
  std::set<std::string> ids;
  for (std::size_t k = 0; k < missions.size(); ++k) {
    const JsonView m = missions[k];
    m.only_keys({"id", "start", "goal", "release_s", "layer_m"});
    MissionSpec spec;
    spec.path = m.path();
    spec.id = m.at("id").string();
    if (spec.id.empty()) m.at("id").fail("expected a non-empty id");
    if (!ids.insert(spec.id).second) m.at("id").fail("duplicate mission id \"" + spec.id + "\"");
    spec.start = read_endpoint(m.at("start"), s.grid());
    spec.goal = read_endpoint(m.at("goal"), s.grid());
    if (auto r = m.find("release_s")) spec.release_s = r->non_negative();
    if (auto l = m.find("layer_m")) {
      const int layer = static_cast<int>(l->integer());
      if (std::find(s.layers_m.begin(), s.layers_m.end(), layer) == s.layers_m.end())
        l->fail("expected one of the scenario's layers_m, got " + l->raw().dump());
      spec.layer_m = layer;
    }
    out.push_back(std::move(spec));
  }
  return out;
}

// {"random": {...}}: drawn over the grid's cells from the scenario's seed (planning/random_missions.h).
std::vector<MissionSpec> read_random_missions(const JsonView& missions, const Scenario& s) {
  missions.only_keys({"random"});
  const JsonView r = missions.at("random");
  r.only_keys({"count", "release_window_s", "min_distance_m", "id_prefix"});
  if (!s.grid()) r.fail("random missions are drawn over grid cells; list the missions of a mesh world");
  RandomMissionsSpec spec;
  spec.count = int_in(r.at("count"), 1, 1000000, "a mission count");
  if (auto x = r.find("release_window_s")) spec.release_window_s = x->non_negative();
  if (auto x = r.find("min_distance_m")) spec.min_distance_m = x->non_negative();
  if (auto x = r.find("id_prefix")) spec.id_prefix = x->string();
  try {
    std::vector<MissionSpec> out = random_missions(*s.grid(), spec, s.seed);
    for (MissionSpec& m : out) m.path = m.start.path = m.goal.path = r.path();
    return out;
  } catch (const SettingError& e) {
    r.fail(e.what());
  }
}

}  // namespace

Scenario load_scenario(const std::string& file) { return parse_scenario(read_json_text(file), file); }

Scenario parse_scenario(const std::string& text, const std::string& file) {
  const nlohmann::json doc = parse_json_text(text, file);
  const JsonView top(doc, file);
  top.only_keys({"format", "description", "seed", "epoch_utc", "fleet", "world", "layers_m", "drone", "charging", "priority", "hangars",
                 "missions", "planner"});
  Scenario s;
  s.file = file;
  const std::string format = top.at("format").string();
  if (format != kFormat) top.at("format").fail("expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  if (auto d = top.find("description")) d->string();
  if (auto x = top.find("seed")) {
    const long long seed = x->integer();
    if (seed < 0) x->fail("expected a seed >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto x = top.find("layers_m")) s.layers_m = read_layers(*x);
  if (auto x = top.find("epoch_utc")) {
    s.epoch_utc = x->string();
    if (!is_rfc3339(s.epoch_utc)) x->fail("expected an RFC 3339 time such as \"2026-01-01T08:00:00Z\", got \"" + s.epoch_utc + "\"");
  }
  if (auto x = top.find("fleet")) s.fleet = read_fleet(*x);
  const JsonView world = top.at("world");
  const std::string kind = world.at("kind").string();
  if (kind == "grid") s.world = read_grid(world, s.layers_m);
  else if (kind == "mesh") s.world = read_mesh(world);
  else world.at("kind").fail("expected \"grid\" or \"mesh\", got \"" + kind + "\"");
  if (auto o = world.find("origin")) s.origin = read_origin(*o);
  if (auto x = top.find("drone")) s.drone = read_drone(*x);
  if (s.mesh() && !(s.drone.clearance_m() > 0.0))
    top.at("drone").fail("radius_m + safety_margin_m must be positive in a mesh world (the drone is a capsule)");
  if (auto x = top.find("drone"); x && x->find("preset") && x->at("preset").string() == "docked") {
    s.charging.preset = ChargingPreset::physical;
    s.charging.reserve_soc = kDockedReserveSoc;
  }
  if (auto x = top.find("charging")) s.charging = read_charging(*x, s.charging);
  if (auto x = top.find("priority")) {
    x->only_keys({"alpha", "omega", "gamma"});
    if (auto w = x->find("alpha")) s.priority.alpha = fraction(*w);
    if (auto w = x->find("omega")) s.priority.omega = fraction(*w);
    if (auto w = x->find("gamma")) s.priority.gamma = w->non_negative();
  }
  if (auto x = top.find("hangars")) s.hangars = read_hangars(*x, s.grid());
  if (auto x = top.find("planner")) s.planner = read_planner(*x);

  const JsonView missions = top.at("missions");
  s.missions = missions.is_object() ? read_random_missions(missions, s) : read_missions(missions, s);
  return s;
}

void apply_overrides(Scenario& s, const ScenarioOverrides& o) {
  if (o.seed) s.seed = *o.seed;
  if (o.strategy) s.charging.strategy = strategy_named(*o.strategy, [&](const std::string& what) { throw InputError("--strategy", *o.strategy, what); });
  if (o.planner) s.planner.kind = planner_named(*o.planner, [&](const std::string& what) { throw InputError("--planner", *o.planner, what); });
}

}  // namespace hp
