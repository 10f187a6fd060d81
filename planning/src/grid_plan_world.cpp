#include "hangarplan/planning/grid_plan_world.h"

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/grid_generator.h"
#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/setting_keys.h"

namespace hp {
namespace {

std::string cell_name(Cell c) { return "(" + std::to_string(c.row + 1) + ", " + std::to_string(c.col + 1) + ")"; }

// Hangars stand on cell centres or listed points of building-free cells. With a generated map every
// cell is free until the buildings are placed around the hangars.
class GridPadSites final : public PadSites {
 public:
  GridPadSites(const GridSpec& g, const std::optional<GeoOrigin>& origin)
      : shape_(g.rows, g.cols, g.cell_m,
               g.heights_m.empty() ? std::vector<int>(static_cast<std::size_t>(g.rows) * g.cols, 0) : g.heights_m),
        origin_(origin) {}
  std::optional<GeoOrigin> geo_origin() const override { return origin_; }

  std::vector<Vec2> candidates() const override {
    std::vector<Vec2> out;
    for (int r = 0; r < shape_.rows(); ++r)
      for (int c = 0; c < shape_.cols(); ++c)
        if (shape_.height_m({r, c}) == 0) out.push_back(shape_.cell_centre({r, c}));
    return out;
  }
  std::optional<Vec2> site_of(const Endpoint& e) const override {
    if (e.cell) return shape_.cell_centre(*e.cell);
    if (!shape_.cell_at(*e.xy_m)) return std::nullopt;
    return *e.xy_m;
  }
  std::string extent() const override {
    const Rect b = shape_.bounds();
    return "[0, " + std::to_string(b.max.x) + "] x [0, " + std::to_string(b.max.y) + "] m";
  }
  Vec3 pad_at(Vec2 xy, std::optional<double> z_m) const override { return {xy.x, xy.y, z_m.value_or(0.0)}; }
  std::string unusable(const Vec3& pad) const override {
    const Cell cell = *shape_.cell_at({pad.x, pad.y});
    if (shape_.height_m(cell) == 0) return "";
    return "cell " + cell_name(cell) + " holds a " + std::to_string(shape_.height_m(cell)) +
           " m building; a hangar needs a building-free cell";
  }
  const GridWorld& shape() const { return shape_; }

 private:
  GridWorld shape_;  // the map with its listed buildings, or with none yet
  std::optional<GeoOrigin> origin_;
};

}  // namespace

GridBuild build_grid_world(const Scenario& s, const GridSpec& spec) {
  const GridPadSites sites(spec, s.origin);
  HangarPlacement placement = place_hangars(sites, s);
  std::vector<int> heights = spec.heights_m;
  if (heights.empty()) {
    std::vector<Cell> hangar_cells;
    for (const Hangar& h : placement.hangars) hangar_cells.push_back(*sites.shape().cell_at(h.xy()));
    Rng rng(mix64(s.seed ^ hash_name("buildings")));
    try {
      heights = generate_building_heights(spec.rows, spec.cols, spec.building_counts, hangar_cells, rng);
    } catch (const SettingError& e) {
      throw_input_error(s.file, e);
    }
  }
  return {std::make_unique<GridPlanWorld>(GridWorld(spec.rows, spec.cols, spec.cell_m, heights), std::move(placement.hangars), s.layers_m),
          std::move(placement.mission_ends)};
}

GridPlanWorld::GridPlanWorld(GridWorld grid, std::vector<Hangar> hangars, const std::vector<int>& layers_m)
    : grid_(std::move(grid)), route_check_(grid_), hangars_(std::move(hangars)), layers_m_(layers_m) {
  for (int h : layers_m) spaces_.push_back(std::make_unique<GridLayerSpace>(grid_, h));
}

std::optional<std::uint64_t> GridPlanWorld::content_key() const {
  KeyHash key;
  key.add("grid").add(grid_.rows()).add(grid_.cols()).add(grid_.cell_m());
  for (int r = 0; r < grid_.rows(); ++r)
    for (int c = 0; c < grid_.cols(); ++c) key.add(grid_.height_m({r, c}));
  key.add("layers");
  for (int l : layers_m_) key.add(l);
  return key.value();
}

std::map<int, const LayerSpace*> GridPlanWorld::layers() const {
  std::map<int, const LayerSpace*> out;
  for (const auto& s : spaces_) out[static_cast<int>(s->altitude_m())] = s.get();
  return out;
}

LegCheck GridPlanWorld::check_leg(const std::vector<Vec3>& waypoints_m) const {
  LegCheck check;
  check.checker = "grid cell-interior rule (exact)";
  const auto hit = route_check_(waypoints_m);
  check.collision_free = !hit;
  if (hit) check.problem = hit->description;
  return check;
}

}  // namespace hp
