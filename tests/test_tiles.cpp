#include <catch2/catch.hpp>

#include <octomap/OcTree.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_distance.h"
#include "hangarplan/geometry/octree_collision.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/scene_tiles.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/geometry/voxel_columns.h"
#include "hangarplan/geometry/voxelizer.h"

using namespace hp;

namespace {

// A small city whose geometry crosses tile borders every way it can: blocks over the 16 m borders,
// walls exactly on a border and on voxel faces, a rotated tower, a roof sloping across a corner and
// an open mesh (a lone slope without a floor, whose rays cross it once).
TriangleMesh border_scene() {
  CityConfig city;
  city.blocks = 3;
  city.block_m = 20.0;
  city.street_m = 7.0;
  TriangleMesh m = generate_city(city);
  add_box(m, {32.0 + 4.0, 20.0}, {4.0, 3.0}, 0.0, 0.0, 14.0);  // its west wall on the border x = 32
  add_box(m, {47.7, 48.3}, {5.1, 6.2}, 0.61, 2.0, 37.0);       // rotated, over the corner (48, 48)
  const auto v = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{10.0, 60.0, 3.0}, {40.0, 62.0, 19.5}, {38.5, 90.0, 21.0}, {9.0, 88.0, 4.2}});
  const std::uint16_t roof = m.class_index("roof");
  m.add_triangle({v, v + 1, v + 2}, roof);
  m.add_triangle({v, v + 2, v + 3}, roof);
  return m;
}

// Global voxel column (i, j) -> its occupied global k ranges.
using Columns = std::map<std::pair<long long, long long>, std::vector<std::pair<long long, long long>>>;

void add_columns(const VoxelGrid& g, const VoxelWindow& w, Columns& out) {
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const auto& runs = g.columns[static_cast<std::size_t>(j) * g.nx + i];
      if (runs.empty()) continue;
      auto& col = out[{w.i0 + i, w.j0 + j}];
      REQUIRE(col.empty());  // no column in two tiles
      for (auto [lo, hi] : runs) col.push_back({w.k0 + lo, w.k0 + hi});
    }
}

Columns whole_scene(const TriangleMesh& m, const VoxelizeConfig& config) {
  Columns out;
  add_columns(voxelize(m, config), scene_window(m.bounds(), config.resolution_m), out);
  return out;
}

Columns tile_by_tile(const TriangleMesh& m, const VoxelizeConfig& config, double tile_m, std::size_t* tiles) {
  const TileGrid grid(m.bounds(), tile_m, config.resolution_m);
  Columns out;
  const auto bins = grid.bin(m);
  *tiles = bins.size();
  for (const auto& [id, triangles] : bins) add_columns(voxelize(submesh(m, triangles), grid.window(id), config), grid.window(id), out);
  return out;
}

std::map<std::string, std::string> files_in(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

}  // namespace

TEST_CASE("tile names round-trip, and only the names this program writes parse", "[tiles]") {
  for (TileId id : {TileId{0, 0}, TileId{3, -2}, TileId{-17, 40}}) CHECK(parse_tile_name(tile_name(id)) == id);
  CHECK(tile_name({3, -2}) == "x3y-2");
  for (const char* bad : {"", "x1", "x1y", "y1x2", "x1y2 ", "x+1y2", "x01y2", "3_-2", "x1y2z3"}) CHECK_FALSE(parse_tile_name(bad));
  CHECK_THROWS_AS(TileGrid(border_scene().bounds(), 16.5, 1.0), std::invalid_argument);
}

TEST_CASE("voxelized tile by tile, a scene has exactly the voxels of its whole-scene voxelization, at the borders too", "[tiles][voxels]") {
  const TriangleMesh m = border_scene();
  for (auto [resolution_m, tile_m] : {std::pair{1.0, 16.0}, std::pair{0.5, 8.0}, std::pair{1.0, 512.0}})
    for (bool fill : {true, false}) {
      CAPTURE(resolution_m, tile_m, fill);
      VoxelizeConfig config;
      config.resolution_m = resolution_m;
      config.fill_interior = fill;
      std::size_t tiles = 0;
      const Columns whole = whole_scene(m, config), tiled = tile_by_tile(m, config, tile_m, &tiles);
      if (tile_m == 512.0) CHECK(tiles == 1);
      else CHECK(tiles > 20);
      CHECK(whole.size() > 1000);
      CHECK(tiled == whole);
    }
}

namespace {

// Random capsules over border_scene(): short and long, climbing and level, thin and thick.
struct CapsuleQuery {
  Vec3 a, b;
  double radius_m = 0.0;
};

std::vector<CapsuleQuery> random_capsules(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<CapsuleQuery> out;
  for (int k = 0; k < n; ++k) {
    const Vec3 a{-5.0 + 100.0 * rng.uniform(), -5.0 + 100.0 * rng.uniform(), 40.0 * rng.uniform()};
    const double length = k % 3 == 0 ? 5.0 : 40.0 * rng.uniform();
    const double angle = 2 * M_PI * rng.uniform(), climb = rng.uniform() - 0.5;
    const Vec3 b{a.x + length * std::cos(angle), a.y + length * std::sin(angle), a.z + length * climb};
    out.push_back({a, b, 0.25 + 2.0 * rng.uniform()});
  }
  return out;
}

// What the tiles answer of a query: FCL alone, through the index, the distance, the height at a.
struct TileAnswers {
  bool fcl = false, indexed = false;
  double distance_m = 0.0;
  std::optional<double> top_m;
  bool operator==(const TileAnswers&) const = default;
};

TileAnswers ask(const SceneTiles& tiles, const CapsuleQuery& q) {
  return {tiles.fcl_capsule_hits(q.a, q.b, q.radius_m), tiles.capsule_hits(q.a, q.b, q.radius_m), tiles.segment_distance(q.a, q.b, 30.0),
          tiles.top_at({q.a.x, q.a.y})};
}

}  // namespace

TEST_CASE("the tiles answer capsule, distance and height queries as the whole scene does, evicting under a tight budget", "[tiles][fcl][cgal]") {
  const TriangleMesh m = border_scene();
  // The whole scene as one octree (its frame the planning frame) and one CGAL tree.
  const auto whole_tree = build_octree(voxelize(m, VoxelizeConfig{}));
  whole_tree->toMaxLikelihood();
  whole_tree->prune();
  const OctreeCollision whole(whole_tree, {0.0, 0.0, 0.0});
  const MeshDistance whole_distance(m);

  SceneTilesConfig config;
  config.tile_m = 16.0;
  config.max_resident_bytes = 1;  // one tile at a time
  SceneTiles tiles(m, config);
  std::size_t hits = 0, near = 0;
  for (const CapsuleQuery& q : random_capsules(3000, 11)) {
    CAPTURE(q.a.x, q.a.y, q.a.z, q.b.x, q.b.y, q.b.z, q.radius_m);
    const bool hit = whole.fcl_capsule_hits(q.a, q.b, q.radius_m);
    const double d = whole_distance.segment_distance(q.a, q.b, 30.0);
    REQUIRE(ask(tiles, q) == TileAnswers{hit, hit, d, whole_distance.top_at(q.a.x, q.a.y)});
    hits += hit;
    near += d < 30.0;
  }
  CHECK(hits > 300);
  CHECK(hits < 2700);
  CHECK(near > 1000);
  CHECK(tiles.stats().evicted > 1000);
  CHECK(tiles.resident_bytes() > 0);
}

TEST_CASE("the tiles asked from four threads at once, loading and evicting under a tight budget, answer as one thread does", "[tiles][fcl][cgal][threads]") {
  // Each thread goes through the same queries from its own quarter on, so that they ask for the same
  // tiles at different times and for different tiles at once; with room for one tile the others are
  // evicted while a thread may still query them, and loaded by one thread while another waits.
  const TriangleMesh m = border_scene();
  const std::vector<CapsuleQuery> queries = random_capsules(800, 12);
  SceneTilesConfig config;
  config.tile_m = 16.0;
  config.max_resident_bytes = 1;
  std::vector<TileAnswers> expected;
  {
    const SceneTiles alone(m, config);
    for (const CapsuleQuery& q : queries) expected.push_back(ask(alone, q));
  }
  for (const bool cached : {false, true}) {
    CAPTURE(cached);
    SceneTilesConfig shared_config = config;
    const std::string root = (std::filesystem::temp_directory_path() / "hangarplan-tiles-threads").string();
    std::filesystem::remove_all(root);
    if (cached) {
      shared_config.cache_dir = root;
      shared_config.cache_key = "scene";
    }
    SceneTiles shared(m, shared_config);
    if (cached) shared.prepare([](TileId, const VoxelColumns&, Vec3) {}, silent_diagnostics());
    constexpr std::size_t kThreads = 4;
    std::vector<std::vector<TileAnswers>> answers(kThreads, std::vector<TileAnswers>(queries.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        for (std::size_t k = 0; k < queries.size(); ++k) {
          const std::size_t q = (k + t * queries.size() / kThreads) % queries.size();
          answers[t][q] = ask(shared, queries[q]);
        }
      });
    for (std::thread& th : threads) th.join();
    for (std::size_t t = 0; t < kThreads; ++t) CHECK(answers[t] == expected);
    const SceneTilesStats stats = shared.stats();
    CHECK(stats.evicted > 500);
    CHECK(shared.fcl_queries() > 0);
    std::filesystem::remove_all(root);
  }
}

TEST_CASE("tiles built by several workers, or one by one into the cache, are the bytes one worker builds", "[tiles][cache][threads]") {
  const TriangleMesh m = border_scene();
  const std::string root = (std::filesystem::temp_directory_path() / "hangarplan-tiles-test").string();
  std::filesystem::remove_all(root);
  std::map<std::string, std::map<std::string, std::string>> caches;
  for (const char* way : {"one", "two", "each"}) {
    SceneTilesConfig config;
    config.tile_m = 16.0;
    config.cache_dir = root + "/" + way;
    config.cache_key = "scene";
    config.workers = std::string(way) == "one" ? 1 : 2;
    SceneTiles tiles(m, config);
    std::atomic<std::size_t> visited{0};
    if (std::string(way) == "each") {
      for (TileId id : tiles.tiles()) CHECK(tiles.build_into_cache(id, silent_diagnostics()));
      CHECK_FALSE(tiles.build_into_cache(tiles.tiles().front(), silent_diagnostics()));  // there already
    } else {
      tiles.prepare([&](TileId, const VoxelColumns&, Vec3) { ++visited; }, silent_diagnostics());
      CHECK(visited == tiles.tiles().size());
      CHECK(tiles.stats().built == visited);
    }
    caches[way] = files_in(config.cache_dir);
    CHECK(caches[way].size() == 2 * tiles.tiles().size());  // an octree and an index each
    CHECK(caches[way].count("scene.t16.x2y3.bt") == 1);
    CHECK(caches[way].count("scene.t16.x2y3.idx") == 1);
  }
  CHECK(caches["two"] == caches["one"]);
  CHECK(caches["each"] == caches["one"]);

  // As tile jobs build them: each tile's triangles stored, then each tile built from its own
  // triangles read back and the grid of the scene's bounds, without the scene.
  SceneTilesConfig config;
  config.tile_m = 16.0;
  config.cache_dir = root + "/triangles";
  config.cache_key = "scene";
  std::vector<TileId> ids;
  {
    const SceneTiles tiles(m, config);
    ids = tiles.tiles();
    for (TileId id : ids) tile_cache(config, id).store_mesh({tiles.triangles(id), {}}, silent_diagnostics());
  }
  CHECK(files_in(config.cache_dir).size() == ids.size());
  const TileGrid grid(m.bounds(), config.tile_m, config.resolution_m);
  SceneTilesConfig jobs = config;
  jobs.cache_dir = root + "/jobs";
  for (TileId id : ids) {
    const auto triangles = tile_cache(config, id).load_mesh();
    REQUIRE(triangles);
    CHECK(build_tile_into_cache(triangles->mesh, grid, id, jobs, silent_diagnostics()));
  }
  CHECK(files_in(jobs.cache_dir) == caches["one"]);
  std::filesystem::remove_all(root);
}

TEST_CASE("a tile manifest reads back to itself, and a damaged one is refused", "[tiles][cache]") {
  TileManifest m{"0123456789abcdef", 0.5, 128.0, {{-12.25, 3.0000000000000004, -1.5}, {700.125, 1e5 / 3.0, 43.2}}, {{0, 0}, {-3, 2}, {12, -40}},
                 {0x0123456789abcdefULL, 7, 0xffffffffffffffffULL}};
  const std::string text = serialize(m);
  const auto back = deserialize_manifest(text);
  REQUIRE(back);
  CHECK(back->scene_key == m.scene_key);
  CHECK(back->resolution_m == 0.5);
  CHECK(back->tile_m == 128.0);
  CHECK(back->scene_bounds.min.y == m.scene_bounds.min.y);  // to the last bit
  CHECK(back->scene_bounds.max.y == m.scene_bounds.max.y);
  CHECK(back->tiles == m.tiles);
  CHECK(back->tile_hashes == m.tile_hashes);
  CHECK(back->hash_of({-3, 2}) == 7u);
  CHECK(back->has({-3, 2}));
  CHECK_FALSE(back->has({2, -3}));
  CHECK(serialize(*back) == text);
  CHECK_FALSE(deserialize_manifest(""));
  CHECK_FALSE(deserialize_manifest(text.substr(0, text.size() - 4)));  // its hash cut short
  CHECK_FALSE(deserialize_manifest(text + "x1y1 0000000000000000\n"));  // more than it says
  CHECK_FALSE(deserialize_manifest(text + " "));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"tile_m 128", "tile_m -128"},
                                 {"resolution_m 0.5", "resolution_m nan"},
                                 {"bounds -12.25", "bounds 800"},  // min over max
                                 {"tiles 3", "tiles 2"},
                                 {"x-3y2", "x-3y02"},
                                 {"manifest/2", "manifest/1"},
                                 // Edited by hand, its form kept: the content hash no longer matches.
                                 {"bounds -12.25", "bounds -12.5"},
                                 {"x-3y2 0000000000000007", "x-3y2 0000000000000008"},
                                 {"x0y0", "x1y0"}}) {
    std::string damaged = text;
    REQUIRE(damaged.find(from) != std::string::npos);
    damaged.replace(damaged.find(from), from.size(), to);
    INFO(damaged);
    CHECK_FALSE(deserialize_manifest(damaged));
  }
}

TEST_CASE("the sources' stamp changes with a file's size or time, not with bytes rewritten behind them", "[tiles][cache]") {
  const std::string dir = (std::filesystem::temp_directory_path() / "hangarplan-stamp-test").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/city.stl";
  std::ofstream(file) << "solid a\nendsolid a\n";
  MeshImportConfig import;
  import.sources = {file};
  const ClassSelection classes;
  const auto stamp = voxel_source_stamp(import, classes, 1.0, true);
  const std::string key = voxel_cache_key(import, classes, 1.0, true);
  REQUIRE(stamp);
  CHECK(stamp->size() == 16);
  CHECK(*stamp != key);
  CHECK(voxel_source_stamp(import, classes, 0.5, true) != stamp);  // the parameters count as in the key
  CHECK(voxel_source_stamp(import, classes, 1.0, false) != stamp);
  const auto time = std::filesystem::last_write_time(file);
  std::ofstream(file) << "solid b\nendsolid b\n";  // the same size
  std::filesystem::last_write_time(file, time);
  CHECK(voxel_source_stamp(import, classes, 1.0, true) == stamp);
  CHECK(voxel_cache_key(import, classes, 1.0, true) != key);  // the key reads the bytes
  std::filesystem::last_write_time(file, time + std::chrono::seconds(1));
  CHECK(voxel_source_stamp(import, classes, 1.0, true) != stamp);
  std::filesystem::last_write_time(file, time);
  std::ofstream(file) << "solid bb\nendsolid bb\n";
  std::filesystem::last_write_time(file, time);
  CHECK(voxel_source_stamp(import, classes, 1.0, true) != stamp);
  import.sources.push_back(dir + "/missing.stl");
  CHECK_FALSE(voxel_source_stamp(import, classes, 1.0, true));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a warm start reads the tiles' indexes alone, loads an octree only when FCL must decide, and remakes a lost index", "[tiles][cache]") {
  const TriangleMesh m = border_scene();
  const std::string dir = (std::filesystem::temp_directory_path() / "hangarplan-tiles-warm").string();
  std::filesystem::remove_all(dir);
  SceneTilesConfig config;
  config.tile_m = 16.0;
  config.cache_dir = dir;
  config.cache_key = "scene";
  config.workers = 2;
  Rng rng(5);
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (int k = 0; k < 400; ++k) {
    const Vec3 a{100.0 * rng.uniform(), 100.0 * rng.uniform(), 40.0 * rng.uniform()};
    segments.push_back({a, a + Vec3{8.0 * rng.uniform() - 4.0, 8.0 * rng.uniform() - 4.0, 0.0}});
  }
  // A voxel index (serialized column by column) per tile, and the answers to the capsule checks.
  auto run = [&](std::size_t* built, std::size_t* loaded, std::uint64_t* resident_after_prepare) {
    SceneTiles tiles(m, config);
    std::map<std::string, std::string> indexes;
    std::mutex m;
    tiles.prepare(
        [&](TileId id, const VoxelColumns& v, Vec3) {
          const std::lock_guard<std::mutex> lock(m);
          indexes[tile_name(id)] = v.serialize();
        },
        silent_diagnostics());
    *built = tiles.stats().built;
    *loaded = tiles.stats().loaded;
    *resident_after_prepare = tiles.resident_bytes();
    std::vector<bool> hits;
    for (const auto& [a, b] : segments) hits.push_back(tiles.capsule_hits(a, b, 1.0));
    return std::pair{indexes, hits};
  };
  std::size_t built = 0, loaded = 0;
  std::uint64_t resident = 0;
  const auto cold = run(&built, &loaded, &resident);
  CHECK(built == cold.first.size());
  CHECK(resident > 0);
  const auto files = files_in(dir);

  const auto warm = run(&built, &loaded, &resident);
  CHECK(built == 0);
  CHECK(loaded == cold.first.size());
  CHECK(resident == 0);  // no octree read to start with
  CHECK(warm == cold);
  CHECK(files_in(dir) == files);

  // An older cache (octrees, no indexes), or indexes lost or damaged: made again from the octrees, to the same bytes.
  std::size_t removed = 0;
  for (const auto& [name, bytes] : files)
    if (name.size() > 4 && name.substr(name.size() - 4) == ".idx") {
      if (removed++ % 2) std::filesystem::remove(dir + "/" + name);
      else std::ofstream(dir + "/" + name, std::ios::binary) << bytes.substr(0, bytes.size() - 3);
    }
  REQUIRE(removed > 10);
  CHECK(run(&built, &loaded, &resident) == cold);
  CHECK(built == 0);
  CHECK(resident > 0);
  CHECK(files_in(dir) == files);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a voxel index entry reads back to itself, and a damaged one is refused", "[tiles][cache][voxels]") {
  const auto tree = build_octree(voxelize(border_scene(), VoxelizeConfig{}));
  tree->toMaxLikelihood();
  tree->prune();
  VoxelIndexEntry entry{VoxelColumns(*tree), tree->size(), 12345};
  REQUIRE(entry.columns.intervals() > 1000);
  const std::string bytes = serialize(entry);
  const auto back = deserialize_index(bytes);
  REQUIRE(back);
  CHECK(back->octree_nodes == tree->size());
  CHECK(back->octree_bytes == 12345);
  CHECK(serialize(*back) == bytes);
  Rng rng(3);
  for (int k = 0; k < 2000; ++k) {  // the answers of the index read back are the tree's
    const Vec3 p{-2.0 + 100.0 * rng.uniform(), -2.0 + 100.0 * rng.uniform(), 40.0 * rng.uniform()};
    REQUIRE(back->columns.occupied_at(p) == entry.columns.occupied_at(p));
    REQUIRE(back->columns.any_occupied(p, p + Vec3{1.5, 0.7, 2.0}) == entry.columns.any_occupied(p, p + Vec3{1.5, 0.7, 2.0}));
  }
  CHECK(deserialize_index(serialize(VoxelIndexEntry{})));  // an empty tile
  CHECK_FALSE(deserialize_index(""));
  CHECK_FALSE(deserialize_index(bytes.substr(0, bytes.size() - 1)));  // cut short
  CHECK_FALSE(deserialize_index(bytes + "x"));                        // trailing bytes
  std::string upside_down = bytes;  // the last run's low end over its high end
  upside_down[upside_down.size() - 4] = upside_down[upside_down.size() - 3] = '\xff';
  CHECK_FALSE(deserialize_index(upside_down));
  std::string other = bytes;
  other[3] = 'X';  // not our magic
  CHECK_FALSE(deserialize_index(other));
}

TEST_CASE("the tiles hold their triangle lists, indexes and resident trees within their budget, and expect their indexes' size before they are made", "[tiles][memory]") {
  const TriangleMesh m = border_scene();
  SceneTilesConfig config;
  config.tile_m = 16.0;
  std::uint64_t held_whole = 0, largest = 0;
  {
    SceneTiles roomy(m, config);
    const std::uint64_t expected = roomy.expected_index_bytes();
    roomy.prepare([](TileId, const VoxelColumns&, Vec3) {}, silent_diagnostics());
    CAPTURE(expected, roomy.index_bytes());
    CHECK(roomy.index_bytes() <= expected);
    CHECK(roomy.index_bytes() * 3 >= expected);
    held_whole = roomy.bin_bytes() + roomy.index_bytes();
    largest = roomy.largest_tile_bytes();
  }
  // Room for the lists, the indexes and three tiles: queries over the scene evict to stay within it.
  config.max_resident_bytes = held_whole + 3 * largest;
  SceneTiles tiles(m, config);
  tiles.prepare([](TileId, const VoxelColumns&, Vec3) {}, silent_diagnostics());
  for (const CapsuleQuery& q : random_capsules(1500, 13)) ask(tiles, q);
  CHECK(tiles.stats().evicted > 100);
  CHECK(tiles.stats().peak_held_bytes <= tiles.max_bytes());
  CHECK(tiles.stats().peak_resident_bytes >= largest);
}
