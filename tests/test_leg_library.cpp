#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <thread>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/grid_route_check.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/vec.h"
#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "hangarplan/planning/leg_library.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/leg_store.h"
#include "hangarplan/planning/planner_registry.h"
#include "support/grid_fleet.h"
#include "support/plan_check.h"

// The leg library: a leg planned once and shared (counted), the exact planner behind a sampling
// planner that misses, and the leg store that makes a warm run plan no leg and give the same plan.

using namespace hp;

namespace {

// A wall across the middle of a 11 x 11 km grid with one gap at its east end: a leg from the
// south-west to the north-west corner must go round it.
GridWorld walled() {
  std::vector<int> h(121, 0);
  for (int c = 0; c < 10; ++c) h[static_cast<std::size_t>(5 * 11 + c)] = 120;
  return GridWorld(11, 11, 1000.0, h);
}

// Three hangars at the corners of walled(), 10 km apart.
std::vector<Hangar> corner_hangars() { return {{"SW", {500, 500, 0}, 1}, {"NW", {500, 10500, 0}, 1}, {"SE", {10500, 500, 0}, 1}}; }

// The grid's exact rule as a leg checker, counting its calls if asked.
LegChecker grid_checker(const GridRouteCheck& route_check, std::atomic<int>* calls = nullptr) {
  return [&route_check, calls](const std::vector<Vec3>& waypoints) {
    if (calls) ++*calls;
    const auto hit = route_check(waypoints);
    return LegCheck{!hit, "grid", hit ? hit->description : "", std::nullopt};
  };
}

LegLibraryConfig config(std::size_t iterations, bool fallback) {
  LegLibraryConfig c;
  c.max_leg_m = 100000.0;
  c.leg_iterations = iterations;
  c.exact_fallback = fallback;
  return c;
}

Scenario fleet_scenario() {
  Scenario s = test::grid_fleet("legs.json", 8, {{30, 6}, {60, 4}, {90, 2}}, 5, 6000.0);
  for (int k = 0; k < 6; ++k) test::add_cell_mission(s, Cell{k % 2, k}, Cell{7 - k % 2, 7 - k}, 60.0 * k);
  return s;
}

}  // namespace

TEST_CASE("a leg the sampling planner misses is flown by the exact planner, and the leg says so", "[legs]") {
  const GridWorld w = walled();
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars{{"SW", {500, 500, 0}, 1}, {"NW", {500, 10500, 0}, 1}};
  auto irrt = [](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, {}); };
  // Three iterations are not enough for IRRT to get round the wall.
  LegLibrary without(hangars, {{30, &space}}, irrt, config(3, false));
  CHECK(without.leg(30, 0, 1).verdict == LegVerdict::no_path);
  LegLibrary with(hangars, {{30, &space}}, irrt, config(3, true));
  const LegResult& leg = with.leg(30, 0, 1);
  REQUIRE(leg.ok());
  CHECK(leg.leg->planner == "optimal");
  CHECK(leg.leg->waypoints_m.size() > 4);  // round the wall's end
  CHECK_THAT(leg_problem(without.leg(30, 0, 1), "SW", "NW", 30, 1e5), Catch::Contains("no path exists at 30 m"));
  // A leg IRRT flies keeps IRRT's name.
  LegLibrary easy(hangars, {{30, &space}}, irrt, config(200000, true));
  REQUIRE(easy.leg(30, 0, 1).ok());
  CHECK(easy.leg(30, 0, 1).leg->planner == "irrt");
}

namespace {

// A planner that always goes round the east side of what is in its way: a valid path, not the shortest.
class EastAboutPlanner final : public LocalPlanner {
 public:
  explicit EastAboutPlanner(std::vector<Vec2> via) : via_(std::move(via)) {}
  std::string_view name() const override { return "east-about"; }
  LegSolution solve(const LegQuery& query, const Termination&) override {
    LegSolution out;
    out.solved = true;
    out.path.push_back(query.start);
    out.path.insert(out.path.end(), via_.begin(), via_.end());
    out.path.push_back(query.goal);
    out.length_m = polyline_length(out.path);
    return out;
  }
  void clear() override {}

 private:
  std::vector<Vec2> via_;
};

}  // namespace

TEST_CASE("a leg that goes the long way round a block is made shortest by the exact planner, one near the straight line is kept", "[legs]") {
  // A block one cell wide (x 5 to 6 km, y 4 to 7 km; cells meet only along edges across the way, so no
  // seam runs through it) between two hangars at x = 5.3 km: round its west side is 8 036 m, round
  // its east side 8 192 m, 2.4 % over the straight line.
  std::vector<int> h(121, 0);
  for (int r = 4; r < 7; ++r) h[static_cast<std::size_t>(r * 11 + 5)] = 120;
  const GridWorld w(11, 11, 1000.0, h);
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars{{"S", {5300, 1500, 0}, 1}, {"N", {5300, 9500, 0}, 1}, {"E", {9500, 1500, 0}, 1}};
  auto east_about = [](const LayerSpace&) { return std::make_unique<EastAboutPlanner>(std::vector<Vec2>{{6000, 4000}, {6000, 7000}}); };
  const double west_m = 2.0 * std::hypot(300.0, 2500.0) + 3000.0, east_m = 2.0 * std::hypot(700.0, 2500.0) + 3000.0;
  auto horizontal_m = [](const LegResult& r) {
    std::vector<Vec2> xy;
    for (const Vec3& p : r.leg->waypoints_m)
      if (xy.empty() || !(xy.back() == Vec2{p.x, p.y})) xy.push_back({p.x, p.y});
    return polyline_length(xy);
  };
  LegLibrary refined(hangars, {{30, &space}}, east_about, config(1000, true));
  const LegResult& leg = refined.leg(30, 0, 1);
  REQUIRE(leg.ok());
  CHECK(leg.leg->planner == "optimal");
  CHECK(horizontal_m(leg) == Approx(west_m).epsilon(1e-9));
  // Nothing refined without the rule, nor a leg the block is not in the way of (E to N: the straight line).
  LegLibraryConfig off = config(1000, true);
  off.refine_detour = 0.0;
  LegLibrary kept(hangars, {{30, &space}}, east_about, off);
  CHECK(kept.leg(30, 0, 1).leg->planner == "east-about");
  CHECK(horizontal_m(kept.leg(30, 0, 1)) == Approx(east_m).epsilon(1e-9));
  // An ellipse over the limit is not searched either.
  LegLibraryConfig small = config(1000, true);
  small.refine_max_points = 10.0;
  LegLibrary unrefined(hangars, {{30, &space}}, east_about, small);
  CHECK(unrefined.leg(30, 0, 1).leg->planner == "east-about");
  auto straight = [](const LayerSpace&) { return std::make_unique<EastAboutPlanner>(std::vector<Vec2>{}); };
  LegLibrary direct(hangars, {{30, &space}}, straight, config(1000, true));
  CHECK(direct.leg(30, 2, 1).leg->planner == "east-about");
}

TEST_CASE("a leg is planned once and shared, and asked again it is the same leg", "[legs]") {
  const GridWorld w = walled();
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars{{"SW", {500, 500, 0}, 1}, {"NW", {500, 10500, 0}, 1}};
  LegLibrary legs(hangars, {{30, &space}}, [](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, {}); }, config(200000, true));
  const LegResult& first = legs.leg(30, 0, 1);
  const LegResult& again = legs.leg(30, 0, 1);
  CHECK(&first == &again);
  CHECK(legs.planned() == 1);
  CHECK(legs.reused() == 1);
  // Planned on two threads, a batch gives the legs one thread gives.
  LegLibrary parallel(hangars, {{30, &space}}, [](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, {}); }, config(200000, true));
  parallel.plan_all({{30, 0, 1}, {30, 1, 0}}, 2);
  CHECK(parallel.planned() == 2);
  CHECK(parallel.leg(30, 0, 1).leg->waypoints_m == first.leg->waypoints_m);
}

TEST_CASE("legs planned on four threads at once are the legs one thread plans, checked by one shared world", "[legs][threads]") {
  // Every leg between 12 hangars round the wall, both ways, at two layers: 264 legs, the world's check
  // (GridPlanWorld::check_leg, shared) and the layer spaces queried from every thread. The exact
  // planner behind IRRT and a budget tight enough to make it step in now and then.
  std::vector<Hangar> hangars;
  for (int k = 0; k < 12; ++k) hangars.push_back({"H" + std::to_string(k), {500.0 + 3000.0 * (k % 4), 500.0 + 4500.0 * (k / 4), 0.0}, 1});
  const GridPlanWorld world(walled(), hangars, {30, 90});
  auto library = [&] {
    LegLibraryConfig c = config(3000, true);
    c.seed = 17;
    c.check_leg = [&](const std::vector<Vec3>& w) { return world.check_leg(w); };
    return std::make_unique<LegLibrary>(world.hangars(), world.layers(), [](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, {}); }, c);
  };
  std::vector<std::tuple<int, int, int>> all;
  for (int layer : {30, 90})
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b)
        if (a != b) all.emplace_back(layer, a, b);
  const auto one = library();
  for (const auto& [layer, a, b] : all) one->leg(layer, a, b);
  const auto four = library();
  four->plan_all(all, 4);
  CHECK(four->planned() == all.size());
  std::size_t flown = 0;
  for (const auto& [layer, a, b] : all) {
    const LegResult& x = one->leg(layer, a, b);
    const LegResult& y = four->leg(layer, a, b);
    REQUIRE(x.verdict == y.verdict);
    if (!x.leg) continue;
    CHECK(x.leg->waypoints_m == y.leg->waypoints_m);
    CHECK(x.leg->planner == y.leg->planner);
    flown += x.ok();
  }
  CHECK(flown > all.size() / 2);
}

TEST_CASE("the leg store: a warm run plans no leg and gives the same fleet plan, a damaged store is planned anew", "[legs][store]") {
  const Scenario s = fleet_scenario();
  const std::string dir = test::temp_path("leg-store");
  std::filesystem::remove_all(dir);
  const GridBuild built = build_grid_world(s, *s.grid());
  REQUIRE(built.world->content_key());
  FleetPlanOptions options;
  options.legs.cache_dir = dir;
  const FleetPlan cold = plan_fleet(s, *built.world, built.mission_ends, options);
  REQUIRE(cold.plan.all_planned());
  CHECK(cold.stats.legs_planned > 0);
  CHECK(cold.stats.legs_from_store == 0);
  CHECK(cold.stats.legs_reused > 0);
  const FleetPlan warm = plan_fleet(s, *built.world, built.mission_ends, options);
  CHECK(warm.stats.legs_planned == 0);
  CHECK(warm.stats.legs_from_store == cold.stats.legs_planned);
  auto same = [](const FleetPlan& a, const FleetPlan& b) {
    REQUIRE(a.plan.missions.size() == b.plan.missions.size());
    for (std::size_t k = 0; k < a.plan.missions.size(); ++k) {
      const MissionPlan& x = *a.plan.missions[k].outcome.plan;
      const MissionPlan& y = *b.plan.missions[k].outcome.plan;
      CHECK(x.hangar_sequence == y.hangar_sequence);
      for (std::size_t l = 0; l < x.legs.size(); ++l) CHECK(x.legs[l].waypoints_m == y.legs[l].waypoints_m);
      CHECK(a.timeline.missions[k]->leg_times_s == b.timeline.missions[k]->leg_times_s);
    }
  };
  same(cold, warm);
  // Cut the store short: it is read as none, the legs planned again, to the same plan.
  std::string file;
  for (const auto& e : std::filesystem::directory_iterator(dir)) file = e.path().string();
  REQUIRE_FALSE(file.empty());
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  const FleetPlan again = plan_fleet(s, *built.world, built.mission_ends, options);
  CHECK(again.stats.legs_planned == cold.stats.legs_planned);
  same(cold, again);
  // Another seed is another store.
  Scenario other = s;
  other.seed = 6;
  const FleetPlan reseeded = plan_fleet(other, *built.world, built.mission_ends, options);
  CHECK(reseeded.stats.legs_from_store == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a run that plans for long writes the leg store on the way, and a new library reads what it wrote", "[legs][store][threads]") {
  const GridWorld w = walled();
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars = corner_hangars();
  auto irrt = [](const LayerSpace& s) { return make_planner(PlannerKind::irrt, s, {}); };
  const std::string dir = test::temp_path("leg-checkpoint");
  std::filesystem::remove_all(dir);
  LegLibraryConfig c = config(200000, true);
  c.store_file = leg_store_file(dir, 7);
  c.store_key = 7;
  c.save_every_s = 1e-9;  // every leg planned is due
  LegLibrary first(hangars, {{30, &space}}, irrt, c);
  first.plan_all({{30, 0, 1}, {30, 1, 2}, {30, 2, 0}}, 2);
  first.leg(30, 0, 2);
  // No save(): what is on disk was written on the way, while the library was planning.
  LegLibrary second(hangars, {{30, &space}}, irrt, c);
  for (const auto& [from, to] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 0}, {0, 2}}) {
    REQUIRE(second.leg(30, from, to).ok());
    CHECK(second.leg(30, from, to).leg->waypoints_m == first.leg(30, from, to).leg->waypoints_m);
  }
  CHECK(second.planned() == 0);
  CHECK(second.from_store() == 4);
  // With no interval the store is written by save() alone.
  std::filesystem::remove_all(dir);
  c.save_every_s = 0.0;
  LegLibrary quiet(hangars, {{30, &space}}, irrt, c);
  quiet.leg(30, 0, 1);
  CHECK_FALSE(std::filesystem::exists(c.store_file));
  quiet.save();
  CHECK(std::filesystem::exists(c.store_file));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a stored leg is checked when a route flies it, and one the world rejects now is dropped from the store", "[legs][store]") {
  const GridWorld w = walled();
  const GridRouteCheck route_check(w);
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars{{"SW", {500, 500, 0}, 1}, {"NW", {500, 10500, 0}, 1}};
  auto lattice = [](const LayerSpace& s) { return make_planner(PlannerKind::lattice, s, {}); };
  const std::string dir = test::temp_path("leg-stale");
  std::filesystem::remove_all(dir);
  LegLibraryConfig c = config(200000, true);
  c.check_leg = grid_checker(route_check);
  c.store_file = leg_store_file(dir, 9);
  c.store_key = 9;
  LegLibrary first(hangars, {{30, &space}}, lattice, c);
  REQUIRE(first.leg(30, 0, 1).ok());
  const std::vector<Vec3> round_the_wall = first.leg(30, 0, 1).leg->waypoints_m;
  CHECK(first.flown_check(30, 0, 1).collision_free);  // checked when planned
  first.save();

  // A reader that flies nothing checks nothing; one that flies the leg checks it once.
  {
    LegLibrary reader(hangars, {{30, &space}}, lattice, c);
    REQUIRE(reader.leg(30, 0, 1).ok());
    CHECK(reader.from_store() == 1);
    CHECK(reader.store_checked() == 0);
    CHECK(reader.flown_check(30, 0, 1).collision_free);
    CHECK(reader.flown_check(30, 0, 1).collision_free);
    CHECK(reader.store_checked() == 1);
    CHECK(reader.store_rejected() == 0);
  }

  // The store edited: the leg straight through the wall, its sum made good.
  std::string bytes;
  REQUIRE(read_file(c.store_file, bytes));
  auto legs = decode_legs(bytes, 9);
  REQUIRE(legs);
  REQUIRE(legs->size() == 1);
  (*legs)[0].leg.waypoints_m = {{500, 500, 0}, {500, 500, 30}, {500, 10500, 30}, {500, 10500, 0}};
  (*legs)[0].leg.length_m = polyline_length((*legs)[0].leg.waypoints_m);
  write_file_atomically(c.store_file, encode_legs(9, *legs));
  {
    LegLibrary stale(hangars, {{30, &space}}, lattice, c);
    REQUIRE(stale.leg(30, 0, 1).ok());  // on its stored verdict
    const LegCheck check = stale.flown_check(30, 0, 1);
    CHECK_FALSE(check.collision_free);
    CHECK_THAT(check.problem, Catch::Contains(c.store_file) && Catch::Contains("out of date") && Catch::Contains("dropped"));
    CHECK(stale.store_rejected() == 1);
    stale.save();
  }
  // The next run plans it again, round the wall.
  LegLibrary next(hangars, {{30, &space}}, lattice, c);
  REQUIRE(next.leg(30, 0, 1).ok());
  CHECK(next.planned() == 1);
  CHECK(next.leg(30, 0, 1).leg->waypoints_m == round_the_wall);
  CHECK(next.flown_check(30, 0, 1).collision_free);
  std::filesystem::remove_all(dir);
}

TEST_CASE("stored legs checked when flown from several threads at once are checked once each", "[legs][store][threads]") {
  const GridWorld w = walled();
  const GridRouteCheck route_check(w);
  const GridLayerSpace space(w, 30);
  const std::vector<Hangar> hangars = corner_hangars();
  auto lattice = [](const LayerSpace& s) { return make_planner(PlannerKind::lattice, s, {}); };
  const std::string dir = test::temp_path("leg-flown-threads");
  std::filesystem::remove_all(dir);
  LegLibraryConfig c = config(200000, true);
  std::atomic<int> checks{0};
  c.check_leg = grid_checker(route_check, &checks);
  c.store_file = leg_store_file(dir, 11);
  c.store_key = 11;
  std::vector<std::tuple<int, int, int>> all;
  for (int from = 0; from < 3; ++from)
    for (int to = 0; to < 3; ++to)
      if (from != to) all.emplace_back(30, from, to);
  {
    LegLibrary first(hangars, {{30, &space}}, lattice, c);
    first.plan_all(all, 2);
    first.save();
  }
  checks = 0;
  LegLibrary stored(hangars, {{30, &space}}, lattice, c);
  std::vector<std::thread> threads;
  std::atomic<int> clear{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (const auto& [layer, from, to] : all) clear += stored.flown_check(layer, from, to).collision_free;
    });
  for (std::thread& t : threads) t.join();
  CHECK(stored.planned() == 0);
  CHECK(clear == 4 * static_cast<int>(all.size()));
  CHECK(stored.store_checked() == all.size());  // each once, whoever asked first
  CHECK(checks >= static_cast<int>(all.size()));  // two threads may check one leg at once; one answer is kept
  std::filesystem::remove_all(dir);
}

TEST_CASE("the leg store's bytes round-trip, and anything but a whole store of its key is refused", "[legs][store]") {
  StoredLeg a;
  a.layer_m = 60;
  a.from_id = "H1";
  a.to_id = "H 2";
  a.from_m = {1.5, -2.25, 0.0};
  a.to_m = {1000.0 / 3.0, 7.0, 12.5};
  a.verdict = LegVerdict::flown;
  a.leg.planner = "irrt";
  a.leg.iterations = 1234;
  a.leg.stopped_by = StopReason::clock;
  a.leg.length_m = 1234.0 / 7.0;
  a.leg.waypoints_m = {{1.5, -2.25, 0.0}, {1.5, -2.25, 60.0}, {1000.0 / 3.0, 7.0, 60.0}, {1000.0 / 3.0, 7.0, 12.5}};
  StoredLeg b;
  b.from_id = "H3";
  b.to_id = "H4";
  const std::string bytes = encode_legs(42, {a, b});
  const auto back = decode_legs(bytes, 42);
  REQUIRE(back);
  REQUIRE(back->size() == 2);
  CHECK((*back)[0].leg.waypoints_m == a.leg.waypoints_m);
  CHECK((*back)[0].leg.length_m == a.leg.length_m);
  CHECK((*back)[0].to_id == "H 2");
  CHECK((*back)[0].leg.stopped_by == StopReason::clock);
  CHECK((*back)[1].verdict == LegVerdict::no_path);
  CHECK(encode_legs(42, *back) == bytes);
  CHECK_FALSE(decode_legs(bytes, 43));
  for (std::size_t cut = 0; cut < bytes.size(); cut += 7) CHECK_FALSE(decode_legs(bytes.substr(0, cut), 42));
  CHECK_FALSE(decode_legs(bytes + "x", 42));
  // Any byte changed fails the store's sum.
  for (std::size_t at = 0; at < bytes.size(); at += 5) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
    CHECK_FALSE(decode_legs(damaged, 42));
  }
}
