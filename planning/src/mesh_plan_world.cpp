#include "hangarplan/planning/mesh_plan_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include "hangarplan/geometry/text_format.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/layer_raster.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/geometry/parallel.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/lattice_moves.h"
#include "hangarplan/planning/lattice_planner.h"
#include "hangarplan/planning/setting_keys.h"

namespace hp {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The scene's footprint padded, with its corners on multiples of the lattice step (which is a multiple
// of nothing in particular, so lattice points get round coordinates).
Rect padded_xy(const Box3& b, double pad, double step) {
  return {{std::floor((b.min.x - pad) / step) * step, std::floor((b.min.y - pad) / step) * step},
          {std::ceil((b.max.x + pad) / step) * step, std::ceil((b.max.y + pad) / step) * step}};
}

// With layers over the datum, the ceiling still stands over the ground.
void check_datum_ceiling(const GroundModel& ground, const std::vector<int>& layers_m, const std::string& file, Diagnostics& diagnostics) {
  std::size_t lowest = 0;
  for (std::size_t k = 0; k < ground.height_m.size(); ++k)
    if (ground.cover[k] != GroundCover::none && (ground.cover[lowest] == GroundCover::none || ground.height_m[k] < ground.height_m[lowest]))
      lowest = k;
  const double above = layers_m.back() - ground.height_m[lowest];
  if (above <= kCeilingM) return;
  const double x = ground.origin.x + (lowest % ground.cols + 0.5) * ground.cell_m, y = ground.origin.y + (lowest / ground.cols + 0.5) * ground.cell_m;
  diagnostics.warning(formatted(
                "%s: world.layers_reference: over the datum the %d m layer is %.1f m above the ground at (%.0f, %.0f), over the %.0f m ceiling; "
                "measure the layers from the ground (\"ground\", the default) or lower them",
                file.c_str(), layers_m.back(), above, x, y, kCeilingM));
}

}  // namespace

// A point more than 50 m (or two lattice steps) off the model's footprint is off the map: nothing is
// known there. (Closer, it may be a street corner of a model without terrain.)
std::optional<Vec2> MeshPlanWorld::site_of(const Endpoint& where) const {
  const Box3& b = imported_.report.bounds;
  const double pad = std::max(50.0, 2.0 * config_.mesh.lattice_m);
  const Vec2 p = *where.xy_m;
  if (p.x < b.min.x - pad || p.x > b.max.x + pad || p.y < b.min.y - pad || p.y > b.max.y + pad) return std::nullopt;
  return p;
}

std::string MeshPlanWorld::extent() const {
  const Box3& b = imported_.report.bounds;
  return formatted("(the model covers x [%.1f, %.1f] m, y [%.1f, %.1f] m of the planning frame)", b.min.x, b.max.x, b.min.y, b.max.y);
}

MeshPlanWorld::MeshPlanWorld(const MeshWorldConfig& config, const HangarPlacer& place, Diagnostics& diagnostics) : config_(config) {
  // What the world keeps whole is counted as it comes, each part before it is made where its size is
  // known by then; the tiles get the rest (memory_budget.h).
  MemoryBudget budget(config_.max_memory_bytes);
  try {
    build(budget, place, diagnostics);
  } catch (const SettingError& e) {
    throw_input_error(config_.file, e);  // a tile's voxel grid over the voxelizer's limit, a scene too far out, the budget
  }
  stats_.memory = budget.parts();
  stats_.memory_budget_bytes = budget.total_bytes();
}

void MeshPlanWorld::build(MemoryBudget& budget, const HangarPlacer& place, Diagnostics& diagnostics) {
  const MeshSpec& m = config_.mesh;
  const double r = m.resolution_m;

  // Stage 1: the triangles, imported (or from the cache), their classes selected.
  auto t0 = std::chrono::steady_clock::now();
  MeshScene scene = load_mesh_scene(config_, diagnostics);
  imported_ = std::move(scene.imported);
  selected_ = std::move(scene.selected);
  imported_.mesh = TriangleMesh{};  // only what was selected of it is used from here on
  const Box3 bounds = imported_.report.bounds;
  budget.count(formatted("the triangles (%zu)", selected_.solid.triangles.size()), selected_.solid.bytes());

  // Stage 2: the ground, then the voxels tile by tile (built, or loaded from the cache), each tile
  // marked into the layer rasters as it comes. What they keep whole is counted and checked first.
  const double clearance = config_.clearance_m;
  const Rect area = padded_xy(bounds, std::max(2.0 * m.lattice_m, 2.0 * clearance + r), m.lattice_m);
  const GroundModel shape = ground_model_shape(area, r);
  const std::size_t columns = static_cast<std::size_t>(shape.cols) * shape.rows, raster_count = config_.layers_m.size() + 1;
  const std::string column_count = formatted("%.1f M columns of %g m", columns / 1e6, r);
  const unsigned threads = config_.workers ? config_.workers : std::max(1u, std::thread::hardware_concurrency());
  budget.count("the ground model (" + column_count + ")", columns * kGroundBytesPerColumn);
  // While the ground is built, it and what came before are all there is besides its scratch.
  budget.count_transient("the ground model's scratch while it is built", columns * kGroundBuildBytesPerColumn);
  if (m.layers_reference == LayersReference::ground)
    budget.count(formatted("the flight surfaces (%zu)", config_.layers_m.size()), config_.layers_m.size() * FlightSurface::bytes_over(shape, m.ground_step_m));
  budget.count(formatted("the layer rasters (%zu, a bit a column)", raster_count),
               raster_count * layer_raster_bytes(area, r) + std::min<std::size_t>(threads, raster_count) * layer_raster_grow_bytes(area, r));
  if (config_.lattice_planner) {
    const std::int64_t points = static_cast<std::int64_t>(std::floor(area.width() / m.lattice_m) + 2) * static_cast<std::int64_t>(std::floor(area.height() / m.lattice_m) + 2);
    budget.count(formatted("the lattice planner's move tables (%zu, a byte a lattice point) and searches (%u at once)", config_.layers_m.size(), threads),
                 config_.layers_m.size() * LatticeMoves::bytes(points) + threads * LatticePlanner::solve_bytes(points));
  }
  // The tiles' share is all that is left: their triangle lists and voxel indexes are held within it.
  tiles_ = make_scene_tiles(config_, selected_.solid, scene.cache_key, budget.left_bytes());
  diagnostics.timing(BuildStage::import, seconds_since(t0));  // with the triangles binned by tile
  budget.count("the triangles' lists by tile", tiles_->bin_bytes());
  const std::uint64_t index_room = tiles_->expected_index_bytes();
  tiles_->keep_index_room(index_room);
  budget.count("the voxel indexes (expected)", index_room);
  budget.check();

  t0 = std::chrono::steady_clock::now();
  ground_ = build_ground_model(selected_.solid, selected_.ground_class, selected_.water_class, area, r);
  diagnostics.timing(BuildStage::ground, seconds_since(t0));
  if (m.layers_reference == LayersReference::datum) check_datum_ceiling(ground_, config_.layers_m, config_.file, diagnostics);
  std::vector<ColumnBand> bands;
  std::vector<std::shared_ptr<const FlightSurface>> surfaces;
  for (int h : config_.layers_m) {
    if (m.layers_reference == LayersReference::datum) {
      surfaces.push_back(nullptr);
      bands.push_back([h, clearance](const Rect&) { return std::pair<double, double>{h - clearance, h + clearance}; });
      continue;
    }
    auto surface = std::make_shared<const FlightSurface>(ground_, m.ground_step_m, h, kCeilingM);
    surfaces.push_back(surface);
    bands.push_back([surface, clearance](const Rect& near) {
      const auto [lo, hi] = surface->range(near);
      return std::pair<double, double>{lo - clearance, hi + clearance};
    });
  }
  // For the priority's building share: footprints of anything over 2 m above the ground.
  bands.push_back([this](const Rect& near) { return std::pair<double, double>{ground_.range(near).first + 2.0, 1e6}; });
  std::vector<LayerRaster> rasters(bands.size(), empty_layer_raster(area, r));

  t0 = std::chrono::steady_clock::now();
  if (!scene.cache_key.empty()) {
    KeyHash key;
    key.add("mesh").add(scene.cache_key).add(config_.mesh.lattice_m).add(config_.clearance_m).add(config_.mesh.ground_step_m);
    key.add(config_.mesh.layers_reference == LayersReference::ground ? "ground" : "datum");
    for (int l : config_.layers_m) key.add(l);
    content_key_ = key.value();
  }
  std::mutex marking;
  tiles_->prepare(
      [&](TileId, const VoxelColumns& voxels, Vec3 offset) {
        std::vector<std::vector<CellBlock>> marks;
        for (std::size_t k = 0; k < bands.size(); ++k) marks.push_back(layer_raster_marks(rasters[k], voxels, offset, bands[k], clearance));
        const std::lock_guard<std::mutex> lock(marking);
        for (std::size_t k = 0; k < bands.size(); ++k) apply_layer_marks(rasters[k], marks[k]);
      },
      diagnostics);
  budget.recount("the voxel indexes (expected)", "the voxel indexes", tiles_->index_bytes());
  // Each thread that checks a leg may hold a tile while the others are evicted.
  budget.set_tile_room(threads * tiles_->largest_tile_bytes());
  budget.check();
  const SceneTilesStats& built = tiles_->stats();
  stats_.from_cache = built.built == 0;
  stats_.tiles = built.tiles;
  stats_.octree_nodes = built.octree_nodes;
  diagnostics.timing(stats_.from_cache ? BuildStage::voxel_cache_load : BuildStage::voxelize, seconds_since(t0));

  // Stage 3: the layer spaces (and last the footprints), each on its own, on every core.
  t0 = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<MeshLayerSpace>> spaces(rasters.size());
  parallel_for(rasters.size(), config_.workers, [&](std::size_t k) {
    grow_layer_raster(rasters[k], clearance);
    const bool layer = k < config_.layers_m.size();
    spaces[k] = std::make_unique<MeshLayerSpace>(std::move(rasters[k]), layer ? config_.layers_m[k] : 0.0, m.lattice_m, layer ? surfaces[k] : nullptr);
  });
  footprint_ = std::move(spaces.back());
  spaces.pop_back();
  spaces_ = std::move(spaces);
  diagnostics.timing(BuildStage::layers, seconds_since(t0));

  // Stage 4: the hangars.
  t0 = std::chrono::steady_clock::now();
  hangars_ = place(*this);
  diagnostics.timing(BuildStage::hangars, seconds_since(t0));
}

MeshPlanWorld::~MeshPlanWorld() = default;

std::map<int, const LayerSpace*> MeshPlanWorld::layers() const {
  std::map<int, const LayerSpace*> out;
  for (const auto& sp : spaces_) out[static_cast<int>(sp->altitude_m())] = sp.get();
  return out;
}

double MeshPlanWorld::pad_height(Vec2 xy) const { return tiles_->top_at(xy).value_or(ground_.height_at(xy)); }

double MeshPlanWorld::layer_height(int h, Vec2 xy) const {
  for (const auto& sp : spaces_)
    if (sp->altitude_m() == h) return sp->height_at(xy);
  throw std::logic_error("no layer " + std::to_string(h));
}

bool MeshPlanWorld::flat_at(Vec2 xy, double z) const {
  const double c = config_.clearance_m;
  for (Vec2 d : {Vec2{c, 0}, Vec2{-c, 0}, Vec2{0, c}, Vec2{0, -c}})
    if (std::fabs(pad_height(xy + d) - z) >= 0.25) return false;
  return true;
}

double MeshPlanWorld::pad_lift_m() const { return config_.clearance_m + 2.0 * config_.mesh.resolution_m; }

bool MeshPlanWorld::climb_free(Vec3 pad) const {
  const double start = pad.z + pad_lift_m();
  return !tiles_->capsule_hits({pad.x, pad.y, start}, {pad.x, pad.y, spaces_.back()->height_at({pad.x, pad.y})}, config_.clearance_m);
}

std::vector<Vec2> MeshPlanWorld::candidates() const {
  // A coarse lattice over the scene, on free ground or on flat roofs below the lowest layer; never on
  // water, nor where the model has no data.
  const double step = std::max(config_.mesh.lattice_m, config_.hangar_spacing_m / 6.0);
  const Rect area = spaces_.front()->bounds();
  std::vector<Vec2> out;
  for (double y = area.min.y + step; y < area.max.y - step * 0.5; y += step)
    for (double x = area.min.x + step; x < area.max.x - step * 0.5; x += step) {
      const Vec2 p{x, y};
      const GroundCover cover = ground_.cover_at(p);
      if (cover == GroundCover::none || cover == GroundCover::water) continue;
      const double z = pad_height(p);
      if (z < spaces_.front()->height_at(p) - config_.clearance_m - config_.mesh.resolution_m && flat_at(p, z) && climb_free({x, y, z}))
        out.push_back(p);
    }
  return out;
}

std::string MeshPlanWorld::roof_of(const Vec3& pad) const {
  const Vec2 xy{pad.x, pad.y};
  const double above = pad.z - ground_.height_at(xy);
  const std::uint16_t cls = ground_.top_class_at(xy);
  // On the top surface there, 2 m or more above the ground, and that surface an obstacle's.
  if (ground_.cover_at(xy) == GroundCover::none || above < 2.0 || std::fabs(pad.z - pad_height(xy)) > 1e-6 ||
      (cls < selected_.ground_class.size() && selected_.ground_class[cls]))
    return "";
  const std::string& name = selected_.solid.class_names.empty() ? "" : selected_.solid.class_names[cls];
  return "the roof of " + (name.empty() ? std::string("an obstacle") : "\"" + name + "\"") + formatted(" at z = %.1f m, %.1f m above the ground", pad.z, above);
}

std::string MeshPlanWorld::note(const Vec3& pad) const {
  const Vec2 xy{pad.x, pad.y};
  if (const std::string roof = roof_of(pad); !roof.empty())
    return "the point is inside a building (or another obstacle): its pad is on " + roof + " (give z_m to place it elsewhere, or move the point)";
  if (ground_.from_classes && ground_.cover_at(xy) == GroundCover::none)
    return "the model has no data at this point: its ground height is that of the nearest point with ground";
  return "";
}

std::string MeshPlanWorld::unusable(const Vec3& pad) const {
  const Vec2 xy{pad.x, pad.y};
  if (ground_.cover_at(xy) == GroundCover::water && std::fabs(pad.z - ground_.height_at(xy)) < 1.0) {
    const std::uint16_t cls = ground_.top_class_at(xy);
    return "the point is on water (\"" + selected_.solid.class_names[cls] + "\"): move it onto land, or list a hangar with z_m for a floating pad";
  }
  if (const std::string roof = roof_of(pad); !roof.empty() && !flat_at(xy, pad.z))
    return "the point is inside a building whose roof is not flat there (" + roof + "): move it to the open or onto a flat roof, or give z_m";
  if (climb_free(pad)) return "";
  return formatted(
                "no free climb from a pad at (%.1f, %.1f, %.1f) to the top layer: something is within the drone's %.1f m clearance of the "
                "climb (a wall or an overhang near the point? move it a few metres into the open)",
                pad.x, pad.y, pad.z, config_.clearance_m);
}

std::vector<Vec3> MeshPlanWorld::checked_path(const std::vector<Vec3>& w) const {
  std::vector<Vec3> path = w;
  const double lift = pad_lift_m();
  if (path.size() >= 2) {
    path.front().z = std::min(path.front().z + lift, std::max(path.front().z, path[1].z));
    path.back().z = std::min(path.back().z + lift, std::max(path.back().z, path[path.size() - 2].z));
  }
  return path;
}

LegCheck MeshPlanWorld::check_leg(const std::vector<Vec3>& waypoints_m) const {
  LegCheck check;
  check.checker = "fcl capsule vs octree + cgal distance to the triangles";
  const std::vector<Vec3> path = checked_path(waypoints_m);
  const double clearance_m = config_.clearance_m;
  double clearance = 1e9;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    // FCL's verdict on the octree, with the voxel index settling the pieces far from every voxel or
    // inside one (the same answer, tested against FCL alone): FCL loads a tile's octree only where
    // the leg passes near a wall. What is independent of our voxels is the second check, CGAL
    // against the original triangles.
    if (tiles_->capsule_hits(path[k], path[k + 1], clearance_m)) {
      check.problem = formatted("segment %zu from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f) touches the octree", k, path[k].x, path[k].y,
                                path[k].z, path[k + 1].x, path[k + 1].y, path[k + 1].z);
      check.min_clearance_m = tiles_->segment_distance(path[k], path[k + 1], 100.0);
      return check;
    }
    clearance = std::min(clearance, tiles_->segment_distance(path[k], path[k + 1], std::min(clearance, 100.0)));
  }
  check.min_clearance_m = clearance;
  check.collision_free = clearance >= clearance_m;
  if (!check.collision_free) check.problem = "comes within " + std::to_string(clearance) + " m of a triangle";
  return check;
}

}  // namespace hp
