#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <limits>

#include "hangarplan/charging/timeline.h"
#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/fleet_search.h"
#include "hangarplan/planning/fleet_timeline.h"
#include "hangarplan/planning/grid_layer_space.h"
#include "hangarplan/planning/mission_planner.h"
#include "hangarplan/planning/planner_registry.h"
#include "support/search_network.h"

// The fleet search against brute force on small hand-made networks: every hangar sequence without a
// repeat, and every wait on a pad in steps of a few seconds, checked stay by stay and segment by
// segment against the reservations. The search must find a route whenever brute force does, never
// a later one, and every route it finds must pass the same checks at its exact times.

using namespace hp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An empty 3 x 3 km grid; five hangars: A B C along the south, D E along the middle row. Hops of
// 1 km (and 1.4 km diagonals when the charging range reaches them).
struct Network : test::SearchNetwork {
  explicit Network(EnergyModel energy = {1500.0, 10.0, 0.0, 1.0}, double charge_range_m = 1275.0)
      : SearchNetwork(GridWorld(3, 3, 1000.0, std::vector<int>(9, 0)),
                      {{"A", {500, 500, 0}, 1}, {"B", {1500, 500, 0}, 1}, {"C", {2500, 500, 0}, 2}, {"D", {1500, 1500, 0}, 1}, {"E", {2500, 1500, 0}, 1}},
                      charge_range_m, energy),
        layer(net.graph) {}
  const HangarGraph& layer;
};

struct Reservations {
  Reservations(const Network& n) : pads(n.hangars, n.config.rules.pad_turnaround_s, n.config.rules.time_buffer_s), flights(n.config.rules) {}
  PadReservations pads;
  FlightIndex flights;
};

bool leg_clear(const PlannedLeg& leg, double depart_s, const Reservations& r, double speed) {
  const std::vector<double> t = waypoint_times_s(leg.waypoints_m, depart_s, speed);
  for (std::size_t i = 0; i + 1 < leg.waypoints_m.size(); ++i)
    if (r.flights.first_conflict({leg.waypoints_m[i], leg.waypoints_m[i + 1], t[i], t[i + 1]})) return false;
  return true;
}

// The earliest arrival over every sequence and every wait (multiples of step_s, at most max_wait_s a stay).
double brute_force(Network& n, const Reservations& r, int start, int goal, double release_s, double step_s, double max_wait_s) {
  double best = kInf;
  std::vector<int> seq{start};
  const double turn = n.config.rules.pad_turnaround_s;
  // At hangar seq.back(), landed at t with soc (at the start: released at t with a full battery).
  std::function<void(double, double)> go = [&](double t, double soc) {
    const int here = seq.back();
    const bool at_start = seq.size() == 1;
    for (const HangarGraph::Edge& e : n.layer.edges(here)) {
      if (e.removed || std::find(seq.begin(), seq.end(), e.to) != seq.end()) continue;
      const LegResult& leg = n.legs.leg(30, here, e.to);
      if (!leg.ok()) continue;
      const double len = leg.leg->length_m;
      const double depart_soc = at_start ? soc : std::max(soc, required_target_soc(n.config.strategy, n.config.energy, len));
      if (depart_soc - len / n.config.energy.range_m < n.config.energy.reserve_soc - 1e-12) continue;
      const double ready = t + (at_start ? 0.0 : std::max(n.config.min_stop_s, n.config.strategy.profile.charge_time_s(soc, depart_soc)));
      for (double w = 0.0; w <= max_wait_s; w += step_s) {
        const double d = ready + w;
        if (d >= best) break;
        if (!r.pads.free_pad(here, t, d, 0)) break;  // a longer stay does not fit either
        if (!leg_clear(*leg.leg, d, r, n.config.speed_mps)) continue;
        const double a = waypoint_times_s(leg.leg->waypoints_m, d, n.config.speed_mps).back();
        if (e.to == goal) {
          if (r.pads.free_pad(goal, a, a + *n.config.goal_dwell_s, 0)) best = std::min(best, a);
          continue;
        }
        if (!r.pads.free_pad(e.to, a, a, 0)) continue;
        seq.push_back(e.to);
        go(a, depart_soc - len / n.config.energy.range_m);
        seq.pop_back();
      }
    }
    (void)turn;
  };
  go(release_s, n.config.energy.start_soc);
  return best;
}

// The route's stays and legs checked as brute force checks them, at its exact times.
void check_route(Network& n, const Reservations& r, const TimedRoute& route, double release_s) {
  REQUIRE(route.legs.size() + 1 == route.hangars.size());
  double t = release_s;
  for (std::size_t k = 0; k < route.legs.size(); ++k) {
    CHECK(route.depart_s[k] >= t + (k == 0 ? 0.0 : n.config.min_stop_s));
    CHECK(r.pads.free_pad(route.hangars[k], t, route.depart_s[k], 0).has_value());
    CHECK(leg_clear(*route.legs[k], route.depart_s[k], r, n.config.speed_mps));
    t = route.arrive_s[k];
  }
  CHECK(r.pads.free_pad(route.hangars.back(), t, t + *n.config.goal_dwell_s, 0).has_value());
}

}  // namespace

TEST_CASE("the fleet search finds the earliest arrival that brute force finds, on random reservations", "[fleet][search]") {
  // Full batteries and no reserve on hops of 1 km; and drones starting at 75 % with a 10 % reserve,
  // on a range of 2 km with the diagonals in reach (legs on both sides of the policy's 70 % step, a
  // start that cannot fly far on what it has: every term of the search's bound in play).
  // And a least stop of 150 s on every pad of a stop (most charges are shorter), which must weigh
  // against a relay.
  // And the goal's pad held in pieces, most of them too short for the stay there from the earliest
  // landing (the search's floor must rise past them, never past a landing that fits).
  const bool reserve = GENERATE(false, true);
  const double min_stop_s = GENERATE(0.0, 600.0);
  const bool goal_held = GENERATE(false, true);
  Network n = reserve ? Network({2000.0, 10.0, 0.1, 0.75}, 1500.0) : Network();
  n.config.min_stop_s = min_stop_s;
  Rng rng(2026);
  int compared = 0, close = 0;
  for (int round = 0; round < 40; ++round) {
    Reservations r(n);
    // Holds of other missions (owner 1) on the pads of B, C and D, and two flights at the layer.
    for (int hangar : {1, 2, 3})
      for (int p = 0; p < r.pads.pads(hangar); ++p) {
        const double from = rng.uniform() * 1500.0;
        const double length = 100.0 + rng.uniform() * 1200.0;
        if (rng.uniform() < 0.7) r.pads.hold(hangar, p, from, from + length, 1);
      }
    if (goal_held)
      for (double from = rng.uniform() * 200.0; from < 2500.0; from += 60.0 + rng.uniform() * 150.0) {
        const double length = 5.0 + rng.uniform() * 40.0;
        r.pads.hold(4, 0, from, from + length, 1);
        from += length;
      }
    for (int f = 0; f < 2; ++f) {
      const Vec3 a{rng.uniform() * 3000.0, rng.uniform() * 3000.0, 30.0};
      const Vec3 b{rng.uniform() * 3000.0, rng.uniform() * 3000.0, 30.0};
      const double t0 = rng.uniform() * 1500.0;
      r.flights.add({a, b, t0, t0 + distance(a, b) / 10.0});
    }
    const RouteQuery q{0, 0, 4, 0.0, 1e9};
    const SearchResult found = earliest_route(q, n.net, n.net_legs, r.pads, r.flights, n.config);
    const double brute = brute_force(n, r, 0, 4, 0.0, 4.0, 1600.0);
    INFO((reserve ? "with a reserve, " : "") << (goal_held ? "the goal held in pieces, " : "") << "least stop " << min_stop_s << " s, round " << round
                                             << ": brute force " << brute);
    if (brute < kInf) {
      REQUIRE(found.route);
      ++compared;
      CHECK(found.route->arrive_s.back() <= brute + 1e-6);
      if (found.route->arrive_s.back() >= brute - 3 * 4.0) ++close;
    }
    if (found.route) {
      CHECK(found.proven_earliest);
      check_route(n, r, *found.route, 0.0);
    }
    // Past its exact bound (here at once), the search takes the first arrival it finds: a route
    // whenever there is one, never earlier than the earliest, and said to be unproven.
    FleetSearchConfig hasty = n.config;
    hasty.exact_expansions = 0;
    const SearchResult first = earliest_route(q, n.net, n.net_legs, r.pads, r.flights, hasty);
    CHECK(first.route.has_value() == found.route.has_value());
    if (first.route && found.route) {
      CHECK_FALSE(first.proven_earliest);
      CHECK(first.route->arrive_s.back() >= found.route->arrive_s.back() - 1e-9);
      check_route(n, r, *first.route, 0.0);
    }
  }
  // The comparison meant something: most rounds had a route, and brute force on its grid of waits
  // came within a step per stay of the search's exact answer.
  CHECK(compared >= 30);
  CHECK(close >= compared * 3 / 4);
}

TEST_CASE("the fleet search waits on a pad for a stop to free up, and names who holds a full start or goal", "[fleet][search]") {
  Network n;
  {
    Reservations r(n);
    const SearchResult alone = earliest_route({0, 0, 1, 0.0, 1e9}, n.net, n.net_legs, r.pads, r.flights, n.config);
    REQUIRE(alone.route);
    const double flight = alone.route->arrive_s.back();
    // B held from just before the landing to 500 s: the drone waits at A and lands one turnaround after.
    r.pads.hold(1, 0, flight - 10.0, 500.0, 1);
    const SearchResult waited = earliest_route({0, 0, 1, 0.0, 1e9}, n.net, n.net_legs, r.pads, r.flights, n.config);
    REQUIRE(waited.route);
    CHECK(waited.route->arrive_s.back() == Approx(560.0));
    CHECK(waited.route->depart_s.front() == Approx(560.0 - flight));
  }
  {
    Reservations r(n);
    r.pads.hold(0, 0, 0.0, std::nullopt, 7);  // A's one pad held to the end by mission 7
    const SearchResult start = earliest_route({0, 0, 4, 10.0, 1e9}, n.net, n.net_legs, r.pads, r.flights, n.config);
    CHECK(start.failure == SearchFailure::start_pads_held);
    CHECK(start.holders == std::vector<std::size_t>{7});
    const SearchResult goal = earliest_route({1, 4, 0, 10.0, 1e9}, n.net, n.net_legs, r.pads, r.flights, n.config);
    CHECK(goal.failure == SearchFailure::goal_pads_held);
    CHECK(goal.holders == std::vector<std::size_t>{7});
  }
}

TEST_CASE("past its exact bound the fleet search takes the first arrival it found, not proven the earliest", "[fleet][search]") {
  // B to E by C or by D, 2 km either way, charging some 770 s at either. A drone hovers on C -> E at
  // (2500, 1000) until 1 000 s: the landing by C, looked at first, must wait for it; by D the drone
  // lands some 70 s sooner.
  Network n;
  Reservations r(n);
  const Vec3 hover{2500.0, 1000.0, 30.0};
  r.flights.add({hover, hover, 0.0, 1000.0});
  const RouteQuery q{0, 1, 4, 0.0, 1e9};
  const SearchResult exact = earliest_route(q, n.net, n.net_legs, r.pads, r.flights, n.config);
  REQUIRE(exact.route);
  CHECK(exact.proven_earliest);
  CHECK(exact.route->hangars == std::vector<int>{1, 3, 4});
  FleetSearchConfig hasty = n.config;
  hasty.exact_expansions = 0;
  const SearchResult first = earliest_route(q, n.net, n.net_legs, r.pads, r.flights, hasty);
  REQUIRE(first.route);
  CHECK_FALSE(first.proven_earliest);
  CHECK(first.route->hangars == std::vector<int>{1, 2, 4});
  CHECK(exact.route->arrive_s.back() == Approx(brute_force(n, r, 1, 4, 0.0, 4.0, 1600.0)));
  CHECK(first.route->arrive_s.back() > exact.route->arrive_s.back() + 50.0);
  check_route(n, r, *first.route, 0.0);
}
