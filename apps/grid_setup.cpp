#include "grid_setup.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "hangarplan/geometry/grid_generator.h"
#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/hangar_layout.h"
#include "input_error.h"

namespace hp {
namespace {

std::string cell_name(Cell c) { return "(" + std::to_string(c.row + 1) + ", " + std::to_string(c.col + 1) + ")"; }

// A site: a point where a hangar stands or must stand, with the cell that holds it.
struct Site {
  Vec2 xy;
  Cell cell;
};

class Resolver {
 public:
  explicit Resolver(const Scenario& s) : s_(s), shape_(s.world.rows, s.world.cols, s.world.cell_m, std::vector<int>(
                                                          static_cast<std::size_t>(s.world.rows) * s.world.cols, 0)) {}

  Site site_of(const Endpoint& e, const std::string& key) const {
    if (e.cell) return {shape_.cell_centre(*e.cell), *e.cell};
    const auto cell = shape_.cell_at(*e.xy_m);
    if (!cell) fail(e.path + (key.empty() ? "" : "." + key), "point outside the map " + map_extent());
    return {*e.xy_m, *cell};
  }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(s_.file, where, what); }

  std::string map_extent() const {
    const Rect b = shape_.bounds();
    return "[0, " + std::to_string(b.max.x) + "] x [0, " + std::to_string(b.max.y) + "] m";
  }

  const GridWorld& shape() const { return shape_; }

 private:
  const Scenario& s_;
  GridWorld shape_;  // the map's geometry without buildings, to place points
};

}  // namespace

GridSetup build_grid_setup(const Scenario& s) {
  const Resolver resolve(s);
  const GridSpec& spec = s.world;

  // Hangars given as a list.
  std::vector<Hangar> hangars;
  std::vector<Cell> hangar_cells;
  std::map<std::string, int> by_id;
  for (const HangarEntry& e : s.hangars.list) {
    const Site site = resolve.site_of(e.where, "");
    by_id[e.id] = static_cast<int>(hangars.size());
    hangars.push_back({e.id, {site.xy.x, site.xy.y, e.z_m.value_or(0.0)}});
    hangar_cells.push_back(site.cell);
  }

  auto hangar_at = [&](Vec2 xy) -> std::optional<int> {
    for (std::size_t k = 0; k < hangars.size(); ++k)
      if (hangars[k].xy() == xy) return static_cast<int>(k);
    return std::nullopt;
  };

  // Mission endpoints: an existing hangar, or a site that becomes one.
  struct PendingEnd {
    std::optional<int> hangar;
    Site site;
    std::string where;
  };
  std::vector<std::pair<PendingEnd, PendingEnd>> ends;
  auto pending = [&](const Endpoint& e) {
    PendingEnd p{std::nullopt, {}, e.path};
    if (e.hangar) {
      auto f = by_id.find(*e.hangar);
      if (f == by_id.end())
        resolve.fail(e.path + ".hangar", "unknown hangar \"" + *e.hangar + "\"" +
                                             (s.hangars.generated() ? " (hangars are generated; list them to refer to them by id)" : ""));
      p.hangar = f->second;
      p.site = {hangars[f->second].xy(), *resolve.shape().cell_at(hangars[f->second].xy())};
    } else {
      p.site = resolve.site_of(e, e.cell ? "cell" : "xy_m");
      p.hangar = hangar_at(p.site.xy);
    }
    return p;
  };
  for (const MissionSpec& m : s.missions) {
    auto a = pending(m.start);
    auto b = pending(m.goal);
    if (a.site.xy == b.site.xy) resolve.fail(m.path + ".goal", "the goal equals the start of mission " + m.id);
    ends.push_back({a, b});
  }

  std::optional<GridWorld> world;
  if (!spec.heights_m.empty()) world.emplace(spec.rows, spec.cols, spec.cell_m, spec.heights_m);

  // A hangar (listed or an endpoint) must stand on a cell without a building.
  auto check_free = [&](const Site& site, const std::string& where) {
    if (world && world->height_m(site.cell) > 0)
      resolve.fail(where, "cell " + cell_name(site.cell) + " holds a " + std::to_string(world->height_m(site.cell)) +
                              " m building; a hangar needs a building-free cell");
  };
  for (std::size_t k = 0; k < hangars.size(); ++k)
    check_free({hangars[k].xy(), hangar_cells[k]}, s.hangars.list[k].where.path);
  for (auto& [a, b] : ends) {
    check_free(a.site, a.where);
    check_free(b.site, b.where);
  }

  if (s.hangars.generated()) {
    // Candidates: every free cell centre plus every endpoint that is not a cell centre.
    std::vector<Vec2> candidates;
    std::vector<Cell> candidate_cells;
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c < spec.cols; ++c)
        if (!world || world->height_m({r, c}) == 0) {
          candidates.push_back(resolve.shape().cell_centre({r, c}));
          candidate_cells.push_back({r, c});
        }
    std::vector<std::size_t> required;
    auto require = [&](const Site& site) {
      auto f = std::find(candidates.begin(), candidates.end(), site.xy);
      if (f == candidates.end()) {
        candidates.push_back(site.xy);
        candidate_cells.push_back(site.cell);
        f = candidates.end() - 1;
      }
      required.push_back(static_cast<std::size_t>(f - candidates.begin()));
    };
    for (auto& [a, b] : ends) {
      require(a.site);
      require(b.site);
    }
    Rng rng(mix64(s.seed ^ hash_name("hangars")));
    const HangarLayoutResult layout =
        generate_hangar_layout(candidates, required, s.hangars.spacing_m, s.drone.charge_range_m(), rng);
    if (!layout.error.empty()) resolve.fail("hangars", layout.error);
    std::vector<std::size_t> sites = layout.sites;
    std::sort(sites.begin(), sites.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(candidates[a].y, candidates[a].x) < std::make_pair(candidates[b].y, candidates[b].x);
    });
    for (std::size_t k : sites) {
      hangars.push_back({"H" + std::to_string(hangars.size() + 1), {candidates[k].x, candidates[k].y, 0.0}});
      hangar_cells.push_back(candidate_cells[k]);
    }
    for (auto& [a, b] : ends)
      for (PendingEnd* p : {&a, &b}) p->hangar = hangar_at(p->site.xy);
  } else {
    for (auto& [a, b] : ends)
      for (PendingEnd* p : {&a, &b})
        if (!p->hangar) {
          p->hangar = hangar_at(p->site.xy);
          if (!p->hangar) {
            p->hangar = static_cast<int>(hangars.size());
            std::string id = "H" + std::to_string(hangars.size() + 1);
            while (by_id.count(id)) id += "'";
            by_id[id] = *p->hangar;
            hangars.push_back({id, {p->site.xy.x, p->site.xy.y, 0.0}});
            hangar_cells.push_back(p->site.cell);
          }
        }
  }

  if (!world) {
    Rng rng(mix64(s.seed ^ hash_name("buildings")));
    try {
      world.emplace(spec.rows, spec.cols, spec.cell_m,
                    generate_building_heights(spec.rows, spec.cols, spec.building_counts, hangar_cells, rng));
    } catch (const std::invalid_argument& e) {
      resolve.fail("world.buildings", e.what());
    }
  }

  GridSetup setup{std::move(*world), std::move(hangars), {}};
  for (auto& [a, b] : ends) setup.missions.push_back({*a.hangar, *b.hangar});
  return setup;
}

GridPlanWorld::GridPlanWorld(GridSetup setup, const std::vector<int>& layers_m, std::optional<GeoOriginSpec> origin)
    : setup_(std::move(setup)), origin_(origin) {
  for (int h : layers_m) spaces_.push_back(std::make_unique<GridLayerSpace>(setup_.world, h));
}

std::map<int, const LayerSpace*> GridPlanWorld::layers() const {
  std::map<int, const LayerSpace*> out;
  for (const auto& s : spaces_) out[static_cast<int>(s->altitude_m())] = s.get();
  return out;
}

LegCheck GridPlanWorld::check_leg(const std::vector<Vec3>& waypoints_m) const {
  LegCheck check;
  check.checker = "grid cell-interior rule (exact)";
  const auto hit = find_grid_collision(setup_.world, waypoints_m);
  check.collision_free = !hit;
  if (hit) check.problem = hit->description;
  return check;
}

nlohmann::ordered_json GridPlanWorld::world_json() const {
  const GridWorld& w = setup_.world;
  nlohmann::ordered_json heights = nlohmann::ordered_json::array();
  for (int r = 0; r < w.rows(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int c = 0; c < w.cols(); ++c) row.push_back(w.height_m({r, c}));
    heights.push_back(std::move(row));
  }
  nlohmann::ordered_json out = {{"kind", "grid"}, {"rows", w.rows()}, {"cols", w.cols()}, {"cell_m", w.cell_m()}, {"heights_m", heights}};
  if (origin_) out["origin"] = {{"lat", origin_->lat}, {"lon", origin_->lon}, {"alt_m", origin_->alt_m}};
  return out;
}

std::string GridPlanWorld::summary() const {
  const GridWorld& w = setup_.world;
  return "grid world: " + std::to_string(w.rows()) + " x " + std::to_string(w.cols()) + " cells of " +
         std::to_string(static_cast<long long>(std::llround(w.cell_m()))) + " m, " + std::to_string(w.buildings().count_blocked()) +
         " buildings";
}

}  // namespace hp
