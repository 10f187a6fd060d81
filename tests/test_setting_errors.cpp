#include <catch2/catch.hpp>

#include <functional>
#include <set>
#include <string>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/grid_generator.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/map_projection.h"
#include "hangarplan/geometry/memory_budget.h"
#include "hangarplan/geometry/mosaic.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/geometry/voxelizer.h"
#include "hangarplan/planning/random_missions.h"
#include "hangarplan/planning/setting_keys.h"
#include "support/plan_check.h"

// Every setting a library refuses, refused by the library that owns its check with the Setting that
// names it, and the one table mapping each Setting to the key path (or option) a user wrote it at,
// which docs/FORMATS.md or the command's help documents.

using namespace hp;

namespace {

// The Setting of the SettingError f throws (fails the test when it throws none).
Setting setting_thrown(const std::function<void()>& f) {
  try {
    f();
  } catch (const SettingError& e) {
    CHECK(std::string(e.what()).size() > 10);  // a reason, for people
    return e.setting();
  }
  FAIL("no SettingError thrown");
  return Setting::voxel_resolution;
}

TriangleMesh box_at(Vec2 centre, double half_m) {
  TriangleMesh m;
  add_box(m, centre, {half_m, half_m}, 0.0, 0.0, 20.0);
  return m;
}

}  // namespace

TEST_CASE("each setting the libraries refuse names itself, and its key path is documented", "[errors]") {
  std::set<Setting> seen;
  auto expect = [&](Setting s, const std::function<void()>& f) {
    INFO("setting " << static_cast<int>(s) << " (" << setting_key(s) << ")");
    CHECK(setting_thrown(f) == s);
    seen.insert(s);
  };
  VoxelizeConfig voxels;
  voxels.resolution_m = 0.0;
  expect(Setting::voxel_resolution, [&] { voxelize(box_at({0, 0}, 5), voxels); });
  voxels.resolution_m = 0.01;
  voxels.max_memory_bytes = 1 << 20;
  expect(Setting::voxel_memory, [&] { voxelize(box_at({0, 0}, 5), voxels); });
  expect(Setting::scene_content, [&] { voxelize(TriangleMesh{}, VoxelizeConfig{}); });
  // 10 000 km from the frame's origin at 1 m: past the octree's 16-bit keys.
  expect(Setting::scene_position, [&] { build_octree(voxelize(box_at({1e7, 0}, 5), VoxelizeConfig{})); });
  expect(Setting::tile_size, [] { TileGrid::check_tile_size(100.5, 1.0); });
  expect(Setting::tile_size, [] { TileGrid::check_tile_size(8.0, 1.0); });
  expect(Setting::map_projection, [] { MapProjection("EPSG:999999"); });
  expect(Setting::map_projection, [] { MapProjection("EPSG:4326"); });  // degrees
  Rng rng(1);
  expect(Setting::building_counts, [&] { generate_building_heights(2, 2, {{30, 5}}, {}, rng); });
  expect(Setting::grid_shape, [] { GridWorld(0, 3, 10.0, {}); });
  expect(Setting::grid_shape, [] { GridWorld(2, 2, 10.0, {0, 0, 0}); });
  GridSpec grid;
  grid.rows = grid.cols = 3;
  grid.cell_m = 100.0;
  RandomMissionsSpec far;
  far.min_distance_m = 1000.0;
  expect(Setting::mission_distance, [&] { random_missions(grid, far, 1); });
  MosaicConfig mosaic;
  mosaic.size_m = 2000.0;
  expect(Setting::mosaic_blocks, [&] { make_mosaic({box_at({0, 0}, 600)}, mosaic); });
  expect(Setting::memory_budget, [] { MemoryBudget(std::uint64_t{1} << 20).check(); });  // below what the process itself takes
  CHECK(seen.size() == static_cast<std::size_t>(kSettingCount));  // every Setting has a case above

  // Every key is one the user can find: a scenario key in docs/FORMATS.md, or a command's option.
  const std::string formats = test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/docs/FORMATS.md");
  for (int k = 0; k < kSettingCount; ++k) {
    const std::string key = setting_key(static_cast<Setting>(k));
    INFO("setting " << k << ": " << key);
    REQUIRE_FALSE(key.empty());
    if (key.rfind("--", 0) == 0) continue;
    const std::string last = key.substr(key.rfind('.') + 1);
    CHECK(formats.find("`" + last + "`") != std::string::npos);
  }
  // At the edge: the file, the key path and the reason.
  try {
    throw_input_error("city.json", SettingError(Setting::tile_size, "a tile must be a whole number of voxels"));
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "city.json: world.tile_m: a tile must be a whole number of voxels");
  }
}
