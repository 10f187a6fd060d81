#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <limits>

#include "support/search_network.h"

// The fleet search's bound (TimeToGoal) against every flight a drone can make: on a 3 x 4 network of
// hangars 2 km apart, every simple route from a start, flown with the exact charging rules, must take
// at least the bound from each of its take-offs (and from each hangar it stands at) to the goal. A
// block between two hangars makes one leg 20 % longer than its bound, past a step of the SOC policy.

using namespace hp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1 km cells, a 60 m building in x 3..4 km, y 0..1 km: between H1 and H2.
GridWorld with_block() {
  std::vector<int> h(6 * 8, 0);
  h[3] = 60;
  return GridWorld(6, 8, 1000.0, h);
}

std::vector<Hangar> grid12() {
  std::vector<Hangar> out;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) out.push_back({"H" + std::to_string(out.size()), {500.0 + 2000.0 * x, 500.0 + 2000.0 * y, 0.0}, 1});
  return out;
}

using Grid12 = test::SearchNetwork;

// Every simple route from start to goal, flown without waits: per route, the take-offs (edge, time)
// and the landings (hangar, time), and the arrival.
struct Flight {
  std::vector<std::pair<std::size_t, double>> takeoffs;
  std::vector<std::pair<int, double>> stands;
  double arrive_s = 0.0;
};

std::vector<Flight> every_flight(Grid12& g, int start, int goal) {
  std::vector<Flight> out;
  Flight now;
  std::vector<int> seq{start};
  const EnergyModel& e = g.config.energy;
  std::function<void(double, double)> go = [&](double t, double soc) {
    const int here = seq.back();
    now.stands.push_back({here, t});
    for (std::size_t id = g.net.first[static_cast<std::size_t>(here)]; id < g.net.first[static_cast<std::size_t>(here) + 1]; ++id) {
      const int to = g.net.to[id];
      if (!g.net.usable[id] || std::find(seq.begin(), seq.end(), to) != seq.end()) continue;
      const LegResult& leg = g.legs.leg(30, here, to);
      if (!leg.ok()) continue;
      const double len = leg.leg->length_m;
      const bool at_start = seq.size() == 1;
      const double depart_soc = at_start ? soc : std::max(soc, required_target_soc(g.config.strategy, e, len));
      if (depart_soc - len / e.range_m < e.reserve_soc - 1e-12) continue;
      const double depart = t + (at_start ? 0.0 : std::max(g.config.min_stop_s, g.config.strategy.profile.charge_time_s(soc, depart_soc)));
      const double arrive = depart + len / g.config.speed_mps;
      now.takeoffs.push_back({id, depart});
      if (to == goal) {
        Flight done = now;
        done.arrive_s = arrive;
        out.push_back(std::move(done));
      } else {
        seq.push_back(to);
        go(arrive, depart_soc - len / e.range_m);
        seq.pop_back();
      }
      now.takeoffs.pop_back();
    }
    now.stands.pop_back();
  };
  go(0.0, e.start_soc);
  return out;
}

}  // namespace

TEST_CASE("the fleet search's bound never exceeds the time any route takes to the goal, and is the same whatever is asked first",
          "[fleet][search]") {
  // A full battery without reserve; a part-charged start with a reserve (legs on both sides of the
  // policy's 70 % step, so landings fuller than a target matter).
  // Each with no least stop and with one longer than some of the charges.
  const EnergyModel energy = GENERATE(EnergyModel{4000.0, 10.0, 0.0, 1.0}, EnergyModel{4000.0, 10.0, 0.1, 0.75}, EnergyModel{3200.0, 10.0, 0.0, 1.0});
  const double min_stop_s = GENERATE(0.0, 500.0);
  Grid12 g(with_block(), grid12(), 3000.0, energy);
  g.config.min_stop_s = min_stop_s;
  std::size_t flights = 0, tight = 0;
  for (const auto& [start, goal] : {std::pair{0, 11}, std::pair{3, 8}, std::pair{4, 7}, std::pair{9, 2}, std::pair{1, 3}}) {
    TimeToGoal bound(g.net, start, goal, g.config);
    const std::vector<Flight> all = every_flight(g, start, goal);
    double fastest = kInf;
    for (const Flight& f : all) {
      ++flights;
      fastest = std::min(fastest, f.arrive_s);
      for (const auto& [edge, depart] : f.takeoffs) CHECK(bound.edge(edge) <= f.arrive_s - depart + 1e-9);
      for (const auto& [hangar, at] : f.stands) CHECK(bound.node(hangar) <= f.arrive_s - at + 1e-9);
    }
    REQUIRE(fastest < kInf);
    // Not a bound of nothing: from the start it reaches most of the fastest route's time.
    if (bound.node(start) >= 0.8 * fastest) ++tight;
    // Asked in the opposite order, a fresh bound gives the same values bit for bit.
    TimeToGoal reversed(g.net, start, goal, g.config);
    for (std::size_t e = g.net.to.size(); e-- > 0;) CHECK(reversed.edge(e) == bound.edge(e));
  }
  CHECK(flights > 1000);
  CHECK(tight >= 3);
  // The wall is there: the leg H1->H2 is the detour.
  const LegResult& detour = g.legs.leg(30, 1, 2);
  REQUIRE(detour.ok());
  std::string path;
  for (const Vec3& w : detour.leg->waypoints_m) path += " (" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
  INFO(path);
  CHECK(detour.leg->length_m > 1.15 * 2060.0);
}
