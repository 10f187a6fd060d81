#include <catch2/catch.hpp>

#include "hangarplan/planning/hangar_graph.h"

using namespace hp;

namespace {

std::vector<Hangar> hangars(std::initializer_list<std::pair<const char*, Vec2>> list) {
  std::vector<Hangar> out;
  for (auto [id, p] : list) out.push_back({id, {p.x, p.y, 0.0}});
  return out;
}

}  // namespace

TEST_CASE("edges join hangars within the charge range", "[astar]") {
  const HangarGraph g(hangars({{"A", {0, 0}}, {"B", {10, 0}}, {"C", {25, 0}}}), 15.0);
  CHECK(g.edges(0).size() == 1);
  CHECK(g.edges(1).size() == 2);
  CHECK(g.edges(2).size() == 1);
}

TEST_CASE("A* finds the shortest hangar chain, not the greedy one", "[astar]") {
  // S to G is 20 apart with range 12, so one stop is needed: via Y 11 + 9 = 20 (on the straight
  // line) beats via X 10.4 + 10.4 = 20.9 and via Z.
  const HangarGraph g(hangars({{"S", {0, 0}},
                               {"X", {10, 3}},
                               {"Y", {11, 0}},
                               {"G", {20, 0}},
                               {"Z", {6, 9}}}),
                      12.0);
  const auto path = hangar_astar(g, 0, 3);
  REQUIRE(path);
  CHECK(*path == std::vector<int>{0, 2, 3});  // S, Y, G: 11 + 9 = 20, the straight line
}

TEST_CASE("A* respects measured costs and removed edges", "[astar]") {
  HangarGraph g(hangars({{"S", {0, 0}}, {"A", {5, 4}}, {"B", {5, -4}}, {"G", {10, 0}}}), 7.0);
  auto first = hangar_astar(g, 0, 3);
  REQUIRE(first);
  CHECK(first->size() == 3);
  // Make the route via A (index 1) expensive: B must be taken.
  g.set_cost(0, 1, 50.0);
  auto second = hangar_astar(g, 0, 3);
  REQUIRE(second);
  CHECK(*second == std::vector<int>{0, 2, 3});
  g.remove_edge(0, 2);
  auto third = hangar_astar(g, 0, 3);
  REQUIRE(third);
  CHECK(*third == std::vector<int>{0, 1, 3});  // expensive, but the only one left
  g.remove_edge(0, 1);
  CHECK_FALSE(hangar_astar(g, 0, 3).has_value());
  CHECK(g.reachable_from(0) == std::vector<bool>{true, false, false, false});
}

TEST_CASE("A* returns no chain when the goal is out of range of every hangar", "[astar]") {
  const HangarGraph g(hangars({{"S", {0, 0}}, {"A", {10, 0}}, {"G", {30, 0}}}), 12.0);
  CHECK_FALSE(hangar_astar(g, 0, 2).has_value());
  CHECK(hangar_astar(g, 0, 0) == std::vector<int>{0});
}
