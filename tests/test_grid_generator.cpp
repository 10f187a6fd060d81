#include <catch2/catch.hpp>

#include "hangarplan/geometry/grid_generator.h"
#include "hangarplan/geometry/grid_world.h"

using namespace hp;

TEST_CASE("the generator places exactly the requested buildings per height", "[generator]") {
  Rng rng(7);
  const std::vector<Cell> reserved{{0, 0}, {49, 49}, {10, 20}};
  const auto heights = generate_building_heights(50, 50, {{30, 275}, {60, 150}, {90, 50}, {120, 25}}, reserved, rng);
  const GridWorld w(50, 50, 2000.0, heights);
  std::map<int, int> counts;
  for (int h : heights) ++counts[h];
  CHECK(counts[30] == 275);
  CHECK(counts[60] == 150);
  CHECK(counts[90] == 50);
  CHECK(counts[120] == 25);
  CHECK(counts[0] == 2500 - 500);
  for (Cell c : reserved) CHECK(w.height_m(c) == 0);
  // The paper's blocked shares per layer: 20 %, 9 %, 3 %, 1 %.
  CHECK(w.blocked_at(30).count_blocked() == 500);
  CHECK(w.blocked_at(60).count_blocked() == 225);
  CHECK(w.blocked_at(90).count_blocked() == 75);
  CHECK(w.blocked_at(120).count_blocked() == 25);
}

TEST_CASE("the generator is reproducible from its seed", "[generator]") {
  Rng a(99), b(99), c(100);
  const std::map<int, int> counts{{30, 40}, {60, 10}};
  const auto ha = generate_building_heights(20, 20, counts, {}, a);
  CHECK(ha == generate_building_heights(20, 20, counts, {}, b));
  CHECK(ha != generate_building_heights(20, 20, counts, {}, c));
}

TEST_CASE("the generator refuses more buildings than free cells", "[generator]") {
  Rng rng(1);
  CHECK_THROWS_WITH(generate_building_heights(3, 3, {{30, 9}}, {{1, 1}}, rng), Catch::Contains("only 8 are free"));
}

TEST_CASE("grid world cells and centres follow DESIGN.md item 1", "[grid_world]") {
  const GridWorld w(50, 50, 2000.0, std::vector<int>(2500, 0));
  // Table 3's (row 2, col 40), 1-based, is 0-based (1, 39): centre x = 39.5 * 2 km, y = 1.5 * 2 km.
  CHECK(w.cell_centre({1, 39}) == Vec2{79000.0, 3000.0});
  CHECK(w.cell_at({79000.0, 3000.0}) == Cell{1, 39});
  CHECK(w.cell_at({100000.0, 100000.0}) == Cell{49, 49});
  CHECK_FALSE(w.cell_at({-1.0, 0.0}).has_value());
  CHECK(w.to_grid_units({2000.0, 1000.0}) == GridPoint{kGridUnitsPerCell, kGridUnitsPerCell / 2});
}
