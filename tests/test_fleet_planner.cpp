#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "hangarplan/planning/fleet_planner.h"
#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/grid_plan_world.h"
#include "support/grid_fleet.h"
#include "support/plan_text.h"

// The fleet planner on hand-made grids where the answer is known: a pad shared in turn, a stop that
// is full and a hangar round it, a layer that cannot be flown and one that can; every result clean
// under check_fleet.

using namespace hp;

namespace {

// An empty 3 x 3 grid of 1 km cells; drones with a 1500 m range (hops up to 1275 m).
Scenario small_fleet() {
  Scenario s;
  s.file = "fleet.json";
  GridSpec g;
  g.rows = 3;
  g.cols = 3;
  g.cell_m = 1000.0;
  g.heights_m.assign(9, 0);
  s.world = g;
  s.drone.speed_mps = 10.0;
  s.drone.endurance_s = 150.0;
  s.planner.kind = PlannerKind::optimal;
  s.fleet.goal_dwell_s = 0.0;
  return s;
}

Endpoint at_hangar(const std::string& id, const std::string& path) {
  Endpoint e;
  e.hangar = id;
  e.path = path;
  return e;
}

void add_hangar(Scenario& s, const std::string& id, double x, double y) {
  HangarEntry h;
  h.id = id;
  h.where.xy_m = Vec2{x, y};
  h.where.path = "hangars[" + std::to_string(s.hangars.list.size()) + "]";
  s.hangars.list.push_back(h);
}

void add_mission(Scenario& s, const std::string& id, const std::string& from, const std::string& to, double release_s,
                 std::optional<int> layer_m) {
  const std::string path = "missions[" + std::to_string(s.missions.size()) + "]";
  s.missions.push_back({id, at_hangar(from, path + ".start"), at_hangar(to, path + ".goal"), release_s, layer_m, path});
}

// A west of S, C south and D north of it, all 1 km from S, and one more hangar east of S at x.
Scenario crossroads(const std::string& east, double east_x) {
  Scenario s = small_fleet();
  add_hangar(s, "A", 500, 1500);
  add_hangar(s, "S", 1500, 1500);
  add_hangar(s, east, east_x, 1500);
  add_hangar(s, "C", 1500, 500);
  add_hangar(s, "D", 1500, 2500);
  return s;
}

struct Run {
  Run(const Scenario& s, const FleetPlanOptions& options = {})
      : built(build_grid_world(s, *s.grid())), plan(plan_fleet(s, *built.world, built.mission_ends, options)) {}
  GridBuild built;
  FleetPlan plan;
};

Run run(const Scenario& s, const FleetPlanOptions& options = {}) { return Run(s, options); }

std::vector<FleetViolation> violations(const Scenario& s, const std::vector<Hangar>& hangars, const MissionsPlan& plan,
                                       const FleetTimeline& timeline) {
  return check_fleet(fleet_input(s, hangars, plan, timeline));
}

std::vector<FleetViolation> violations(const Scenario& s, const Run& r) {
  return violations(s, r.built.world->hangars(), r.plan.plan, r.plan.timeline);
}

std::vector<std::string> sequence(const Run& r, std::size_t k) {
  std::vector<std::string> ids;
  for (int h : r.plan.plan.missions[k].outcome.plan->hangar_sequence) ids.push_back(r.built.world->hangars()[h].id);
  return ids;
}

}  // namespace

TEST_CASE("two missions share one pad in turn: the second waits on its start pad for the first to leave", "[fleet][planner]") {
  Scenario s = crossroads("B", 2500);
  add_mission(s, "m1", "A", "B", 0.0, 30);  // through S, east
  add_mission(s, "m2", "C", "D", 0.0, 60);  // through S, north
  const Run r = run(s);
  REQUIRE(r.plan.plan.all_planned());
  CHECK(sequence(r, 0) == std::vector<std::string>{"A", "S", "B"});
  CHECK(sequence(r, 1) == std::vector<std::string>{"C", "S", "D"});
  const Schedule& first = *r.plan.plan.missions[0].schedule;
  const Schedule& second = *r.plan.plan.missions[1].schedule;
  // m1 (first by priority: a tie, then by id) flies as if alone; m2 lands on S one turnaround after m1 left.
  CHECK(r.plan.timeline.missions[0]->start_wait_s == 0.0);
  CHECK(r.plan.delay_s[0] == 0.0);
  CHECK(second.stops[0].arrive_s == Approx(first.stops[0].depart_s + s.fleet.rules.pad_turnaround_s));
  const double alone_arrival = 1120.0 / 10.0;  // 1000 m at 60 m, climb and descent
  CHECK(r.plan.timeline.missions[1]->start_wait_s == Approx(second.stops[0].arrive_s - alone_arrival));
  CHECK(r.plan.delay_s[1] == Approx(r.plan.timeline.missions[1]->start_wait_s));
  CHECK(violations(s, r).empty());
  // Planned alone, the two hold S's pad at once.
  const MissionsPlan alone = plan_missions(s, *r.built.world, r.built.mission_ends);
  const auto found = violations(s, r.built.world->hangars(), alone, isolated_timeline(s, *r.built.world, alone));
  REQUIRE(found.size() == 1);
  CHECK(found[0].kind == FleetViolation::Kind::pad_double_booked);
  CHECK_THAT(found[0].description, Catch::Contains("pad 0 of S"));
}

TEST_CASE("a stop that stays full sends the mission round it through another hangar", "[fleet][planner]") {
  // m0 lands on S at 106 s and holds its one pad for an hour; m3 (inserted after it: release order)
  // would land on S at 113 s. Waiting for S costs an hour, the way round by S2 some two minutes.
  Scenario s = crossroads("S2", 2200);
  s.fleet.order = FleetOrder::release;
  s.fleet.goal_dwell_s = 3600.0;
  add_mission(s, "m0", "A", "S", 0.0, 30);
  add_mission(s, "m3", "C", "D", 1.0, 60);
  const Run r = run(s);
  REQUIRE(r.plan.plan.all_planned());
  CHECK(sequence(r, 1) == std::vector<std::string>{"C", "S2", "D"});
  CHECK(r.plan.delay_s[1] > 0.0);
  CHECK(r.plan.delay_s[1] < 300.0);
  CHECK(violations(s, r).empty());
  // When m0 leaves S soon (30 s of dwell), waiting for S is sooner than the way round.
  s.fleet.goal_dwell_s = 30.0;
  const Run patient = run(s);
  REQUIRE(patient.plan.plan.all_planned());
  CHECK(sequence(patient, 1) == std::vector<std::string>{"C", "S", "D"});
  // It lands on S one turnaround after m0's dwell ends, and no sooner.
  const double s_free = patient.plan.plan.missions[0].schedule->arrive_goal_s + 30.0 + s.fleet.rules.pad_turnaround_s;
  CHECK(patient.plan.plan.missions[1].schedule->stops[0].arrive_s == Approx(s_free).margin(1e-3));
  CHECK(violations(s, patient).empty());
  // With a delay limit shorter than either, it fits nowhere, and the reason names S and m0.
  FleetPlanOptions strict;
  strict.max_delay_s = 20.0;
  s.fleet.goal_dwell_s = 3600.0;
  const Run none = run(s, strict);
  REQUIRE_FALSE(none.plan.plan.missions[1].outcome.plan);
  CHECK(none.plan.failure[1] == FleetFailure::too_late);
  CHECK_THAT(none.plan.plan.missions[1].outcome.failure, Catch::Contains("S held by m0"));
}

TEST_CASE("a drone that parks at its goal to the end finds it free: no mission before it stops there once it could land", "[fleet][planner]") {
  // m3 goes first (release order) and would stop on S at 112 s; m0, parked at S to the end once it
  // lands, could land there from 101 s (1 km straight from its release at 1 s). S is held for m0 from
  // then, so m3 goes round by S2 and m0 lands as if alone. Without that hold m3 would stop on S and
  // m0 wait for it to leave.
  Scenario s = crossroads("S2", 2200);
  s.fleet.order = FleetOrder::release;
  s.fleet.goal_dwell_s.reset();
  add_mission(s, "m3", "C", "D", 0.0, 60);
  add_mission(s, "m0", "A", "S", 1.0, 30);
  const Run r = run(s);
  REQUIRE(r.plan.plan.all_planned());
  CHECK(sequence(r, 0) == std::vector<std::string>{"C", "S2", "D"});
  CHECK(r.plan.delay_s[1] == 0.0);
  CHECK(violations(s, r).empty());
  // With a dwell, S is m3's to stop on first, and m0 waits for it.
  s.fleet.goal_dwell_s = 600.0;
  const Run dwell = run(s);
  REQUIRE(dwell.plan.plan.all_planned());
  CHECK(sequence(dwell, 0) == std::vector<std::string>{"C", "S", "D"});
  CHECK(dwell.plan.delay_s[1] > 0.0);
  CHECK(violations(s, dwell).empty());
}

TEST_CASE("a mission that cannot be flown at its assigned layer is planned at another", "[fleet][planner]") {
  // 1300 m between the hangars: with the climb and descent, 1540 m at 120 m (over the 1500 m range),
  // 1480 m at 90 m.
  Scenario s = small_fleet();
  s.drone.charge_range_factor = 0.9;
  add_hangar(s, "A", 200, 1500);
  add_hangar(s, "B", 1500, 1500);
  add_mission(s, "m", "A", "B", 0.0, std::nullopt);
  const Run r = run(s);
  const auto built = build_grid_world(s, *s.grid());
  const MissionsPlan alone = plan_missions(s, *built.world, built.mission_ends);
  REQUIRE(alone.missions[0].assigned_layer_m == 120);
  // Alone (--isolated), too, it falls back to the nearest layer that flies.
  REQUIRE(alone.missions[0].outcome.plan);
  CHECK(alone.missions[0].outcome.plan->layer_m == 90);
  REQUIRE(r.plan.plan.all_planned());
  CHECK(r.plan.plan.missions[0].outcome.plan->layer_m == 90);
  CHECK(r.plan.plan.missions[0].outcome.plan->legs[0].length_m == Approx(1480.0));
}

TEST_CASE("a mission that fits nowhere is left unplanned with its reason, the others are planned", "[fleet][planner]") {
  Scenario s = small_fleet();
  add_hangar(s, "A", 500, 1500);
  add_hangar(s, "B", 1500, 1500);
  add_hangar(s, "C", 2500, 1500);
  add_mission(s, "first", "A", "B", 0.0, 30);
  add_mission(s, "second", "A", "C", 0.0, 60);  // the same start, at the same time, and A has one pad
  const Run r = run(s);
  const auto& missions = r.plan.plan.missions;
  CHECK(missions[0].outcome.plan.has_value() != missions[1].outcome.plan.has_value());
  const MissionResult& left = missions[0].outcome.plan ? missions[1] : missions[0];
  CHECK_THAT(left.outcome.failure, Catch::Contains("start hangar A") && Catch::Contains("held at its release"));
  CHECK(violations(s, r).empty());
  // Two pads at A: both fly.
  Scenario two_pads = s;
  for (HangarEntry& h : two_pads.hangars.list) h.pads = 2;
  CHECK(run(two_pads).plan.plan.all_planned());
  // Searched side by side, the one found nowhere against the reservations before both is not searched
  // again after the other is kept: they only took room away. One search each (one pass, each pinned).
  FleetPlanOptions one_pass;
  one_pass.repair_passes = 0;
  const Run once = run(s, one_pass);
  CHECK(once.plan.stats.searches == 2);
  CHECK(once.plan.plan.missions[0].outcome.failure == r.plan.plan.missions[0].outcome.failure);
  // Where drones park at their goal, what is reserved shrinks as one lands (its early hold gives way):
  // the one left out is searched again.
  s.fleet.goal_dwell_s.reset();
  CHECK(run(s, one_pass).plan.stats.searches == 3);
}

TEST_CASE("a mission whose start pad is taken before it can leave is inserted first in a repair pass", "[fleet][planner]") {
  // One pad each. m1 flies A -> S -> B at 30 m and lands on S at 106 s; x starts on S at 0 for C, pinned
  // to 30 m, and with 800 m of separation it cannot leave S before m1 has landed there. In the first
  // pass x loses S to m1 and fits nowhere; the repair pass inserts x first, and m1 fits round it.
  Scenario s = small_fleet();
  s.fleet.rules.separation_m = 800.0;
  add_hangar(s, "A", 500, 1500);
  add_hangar(s, "S", 1500, 1500);
  add_hangar(s, "B", 2500, 1500);
  add_hangar(s, "C", 1500, 500);
  add_hangar(s, "S2", 1500, 2200);
  add_mission(s, "m1", "A", "B", 0.0, 30);
  add_mission(s, "x", "S", "C", 0.0, 30);
  // Long after both, late flies where m1 flew: the repair pass takes its route over, unsearched.
  add_mission(s, "late", "A", "B", 3000.0, 30);
  const Run r = run(s);
  REQUIRE(r.plan.plan.all_planned());
  REQUIRE(r.plan.plan.missions[0].priority->P > r.plan.plan.missions[1].priority->P);  // m1 is fitted first
  CHECK(r.plan.stats.passes == 2);
  CHECK(r.plan.timeline.missions[1]->start_wait_s == 0.0);
  CHECK(r.plan.stats.routes_kept == 1);
  // Without the repair pass, x is left unplanned with its reason.
  FleetPlanOptions one_pass;
  one_pass.repair_passes = 0;
  const Run first = run(s, one_pass);
  REQUIRE_FALSE(first.plan.plan.missions[1].outcome.plan);
  CHECK(first.plan.failure[1] != FleetFailure::no_route);
  CHECK(first.plan.stats.routes_kept == 0);
  REQUIRE(first.plan.timeline.missions[2]);
  CHECK(r.plan.timeline.missions[2]->leg_times_s == first.plan.timeline.missions[2]->leg_times_s);
  CHECK(violations(s, r).empty());
}


TEST_CASE("the fleet plan is the same bytes with its searches on one thread or on four", "[fleet][planner][threads]") {
  // 40 missions over 20 minutes on a 12 x 12 grid of 2 km with buildings, one pad per hangar, 5 min at
  // the goal: routes that meet at stops and in the air, searched eight at a time.
  Scenario s = test::grid_fleet("threads.json", 12, {{30, 14}, {60, 8}, {90, 4}}, 9, 5000.0);
  s.fleet.rules.separation_m = 300.0;
  Rng rng(41);
  for (int k = 0; k < 40; ++k) {
    const Cell start{static_cast<int>(rng.uniform() * 3), static_cast<int>(rng.uniform() * 12)};
    const Cell goal{9 + static_cast<int>(rng.uniform() * 3), static_cast<int>(rng.uniform() * 12)};
    test::add_cell_mission(s, start, goal, 30.0 * k);
  }
  FleetPlanOptions one, four;
  one.workers = 1;
  four.workers = 4;
  const Run a = run(s, one);
  const Run b = run(s, four);
  const std::size_t planned = static_cast<std::size_t>(
      std::count_if(a.plan.plan.missions.begin(), a.plan.plan.missions.end(), [](const MissionResult& m) { return m.outcome.plan.has_value(); }));
  CHECK(planned >= 30);
  CHECK(test::plan_text(a.plan) == test::plan_text(b.plan));
  CHECK(violations(s, a).empty());
  // Missions waited for others: the searches ahead had something to get wrong.
  CHECK(std::count_if(a.plan.delay_s.begin(), a.plan.delay_s.end(), [](double d) { return d > 1.0; }) >= 5);
  // A repair pass ran, its routes of the first pass tested on every thread.
  CHECK(a.plan.stats.passes >= 2);
  CHECK(a.plan.stats.routes_kept > 0);
}

namespace {

// A ledger that books into memory, with what "another booker" committed meanwhile handed over at the
// first lock, and one id refused. Its lock reaches the hangars of the route it is given (all: none
// given), and it checks that every mission it books stands only where its lock reaches.
struct RecordingLedger final : FleetLedger {
  std::vector<BookedMission> meanwhile;
  std::string refuse_id;
  const Scenario* scenario = nullptr;
  const std::vector<Hangar>* hangars = nullptr;
  std::vector<std::string> committed, refused, order;
  int locks = 0, relocks = 0;
  bool locked = false;
  std::optional<std::set<int>> reach;  // none: everything
  LedgerLock lock(std::size_t index, const RouteFootprint* route) override {
    if (locked) ++relocks;
    else order.push_back(scenario->missions[index].id);
    locked = true;
    ++locks;
    if (route) {
      std::set<int> more(route->hangars.begin(), route->hangars.end());
      if (reach && relocks > 0) more.insert(reach->begin(), reach->end());
      reach = more;
    } else {
      reach.reset();
    }
    LedgerLock out;
    out.booked = std::move(meanwhile);
    meanwhile.clear();
    if (scenario->missions[index].id == refuse_id) out.refusal = "booked meanwhile";
    return out;
  }
  bool covers(const RouteFootprint& route) const override {
    return !reach || std::all_of(route.hangars.begin(), route.hangars.end(), [&](int h) { return reach->count(h) > 0; });
  }
  void commit(const KeptMission& kept) override {
    CHECK(locked);
    locked = false;
    for (const PadBooking& b : kept.bookings)
      CHECK((!reach || reach->count(static_cast<int>(std::find_if(hangars->begin(), hangars->end(), [&](const Hangar& h) { return h.id == b.hangar; }) -
                                                     hangars->begin())) > 0));
    committed.push_back(kept.result.outcome.plan->id);
  }
  void refuse(std::size_t index) override {
    CHECK(locked);
    locked = false;
    refused.push_back(scenario->missions[index].id);
  }
};

}  // namespace

TEST_CASE("a pass tells its progress: the share of missions inserted, window by window", "[fleet][planner]") {
  struct Recorder final : Diagnostics {
    std::vector<double> fractions;
    void progress(std::string_view stage, double fraction) override {
      if (stage == "fleet pass") fractions.push_back(fraction);
    }
  } recorder;
  Scenario s = crossroads("S2", 2200);
  for (int k = 0; k < 20; ++k) add_mission(s, "m" + std::to_string(k), k % 2 ? "C" : "A", k % 2 ? "D" : "S", 30.0 * k, 30);
  const GridBuild built = build_grid_world(s, *s.grid());
  FleetPlanOptions options;
  options.progress = &recorder;
  plan_fleet(s, *built.world, built.mission_ends, options);
  // 20 missions, 8 a window: 0, 0.4, 0.8 (and again for a repair pass, if one ran).
  REQUIRE(recorder.fractions.size() >= 3);
  CHECK(recorder.fractions[0] == 0.0);
  CHECK(recorder.fractions[1] == Approx(0.4));
  CHECK(recorder.fractions[2] == Approx(0.8));
}

TEST_CASE("a pass booking through a ledger respects what was booked before and meanwhile, and names it", "[fleet][planner][ledger]") {
  // S's one pad is held by a booked mission "b0" from 50 s to the end; S2's by "b1" (committed by
  // another booker while m1 was searched) for an hour. m1 (C to D needs a stop at S or S2) waits
  // for S2; m2 is refused by the ledger; m3's goal is S, held to the end by b0.
  Scenario s = crossroads("S2", 2200);
  s.fleet.order = FleetOrder::release;
  add_mission(s, "m1", "C", "D", 0.0, 60);
  add_mission(s, "m2", "A", "S2", 10.0, 30);
  add_mission(s, "m3", "A", "S", 100.0, 30);
  const GridBuild built = build_grid_world(s, *s.grid());
  const auto& hangars = built.world->hangars();
  auto index = [&](const std::string& id) {
    return static_cast<int>(std::find_if(hangars.begin(), hangars.end(), [&](const Hangar& h) { return h.id == id; }) - hangars.begin());
  };
  FleetPlanOptions options;
  options.booked = {{"b0", {{index("S"), 0, 50.0, std::nullopt}}, {}}};
  RecordingLedger ledger;
  ledger.scenario = &s;
  ledger.hangars = &hangars;
  ledger.refuse_id = "m2";
  ledger.meanwhile = {{"b1", {{index("S2"), 0, 0.0, 3600.0}}, {}}};
  options.ledger = &ledger;
  const FleetPlan plan = plan_fleet(s, *built.world, built.mission_ends, options);
  CHECK(ledger.order == std::vector<std::string>{"m1", "m2", "m3"});
  CHECK(ledger.committed == std::vector<std::string>{"m1"});
  CHECK(ledger.refused == std::vector<std::string>{"m2", "m3"});
  CHECK_FALSE(ledger.locked);
  // m1 stops on S2 once b1 has left it (handed over at m1's lock, after m1 was searched).
  REQUIRE(plan.plan.missions[0].outcome.plan);
  std::vector<std::string> m1;
  for (int h : plan.plan.missions[0].outcome.plan->hangar_sequence) m1.push_back(hangars[static_cast<std::size_t>(h)].id);
  CHECK(m1 == std::vector<std::string>{"C", "S2", "D"});
  CHECK(plan.plan.missions[0].schedule->stops.at(0).arrive_s >= 3600.0 + s.fleet.rules.pad_turnaround_s);
  // m2 refused by the ledger, with its reason; m3's goal S is held by b0: the reason names it.
  CHECK(plan.failure[1] == FleetFailure::refused);
  CHECK_THAT(plan.plan.missions[1].outcome.failure, Catch::Contains("booked meanwhile"));
  CHECK_THAT(plan.plan.missions[2].outcome.failure, Catch::Contains("b0"));
}

TEST_CASE("a pass whose route found anew goes where its ledger lock does not reach locks there too before it books", "[fleet][planner][ledger]") {
  // m1 (C to D) needs a stop at S or S2. Planned alone it takes one of them, X; booked with X held
  // for an hour by another booker meanwhile (handed over at the lock, which reaches C, X and D), the
  // pass finds the route through the other and must lock there too.
  Scenario s = crossroads("S2", 2200);
  add_mission(s, "m1", "C", "D", 0.0, 60);
  const GridBuild built = build_grid_world(s, *s.grid());
  const auto& hangars = built.world->hangars();
  const FleetPlan alone = plan_fleet(s, *built.world, built.mission_ends, {});
  REQUIRE(alone.plan.missions[0].outcome.plan);
  const std::vector<int> first = alone.plan.missions[0].outcome.plan->hangar_sequence;
  REQUIRE(first.size() == 3);
  RecordingLedger ledger;
  ledger.scenario = &s;
  ledger.hangars = &hangars;
  ledger.meanwhile = {{"b1", {{first[1], 0, 0.0, 3600.0}}, {}}};
  FleetPlanOptions options;
  options.ledger = &ledger;
  const FleetPlan plan = plan_fleet(s, *built.world, built.mission_ends, options);
  REQUIRE(plan.plan.missions[0].outcome.plan);
  const std::vector<int> booked = plan.plan.missions[0].outcome.plan->hangar_sequence;
  REQUIRE(booked.size() == 3);
  CHECK(booked[1] != first[1]);
  CHECK(ledger.relocks == 1);
  CHECK(ledger.committed == std::vector<std::string>{"m1"});
  CHECK(ledger.reach->count(booked[1]) == 1);
}
