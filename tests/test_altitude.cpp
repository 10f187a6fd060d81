#include <catch2/catch.hpp>

#include "hangarplan/geometry/grid_world.h"
#include "hangarplan/planning/altitude_assignment.h"
#include "hangarplan/planning/grid_layer_space.h"

using namespace hp;

TEST_CASE("Table 4: L, C, T through the priority formula give the P column (M1, M2 swapped)", "[altitude][paper]") {
  const PriorityWeights w;  // alpha 0.7, omega 0.6
  const double table4[4][3] = {{0.2799, 0.1117, 0.1974}, {0.2910, 0.0825, 0.1844}, {0.2171, 0.0819, 0.1638},
                               {0.2120, 0.1203, 0.1760}};
  const double expected[4] = {0.2166, 0.2108, 0.1714, 0.1811};  // the paper prints 0.2108 for M1, 0.2166 for M2
  std::vector<Priority> p;
  for (int k = 0; k < 4; ++k) {
    p.push_back(combine_priority(table4[k][0], table4[k][1], table4[k][2], w));
    CHECK(p.back().P == Approx(expected[k]).margin(1e-4));
  }
  // Ranking M1 > M2 > M4 > M3: M1 gets 120 m, M2 90 m, M4 60 m, M3 30 m.
  CHECK(assign_layers(p, {30, 60, 90, 120}) == std::vector<int>{120, 90, 30, 60});
}

TEST_CASE("layers by priority quantile when there are more missions than layers", "[altitude]") {
  std::vector<Priority> p;
  for (double v : {0.1, 0.8, 0.5, 0.3, 0.9, 0.2, 0.7, 0.4}) p.push_back({0, 0, 0, 0, v});
  // Ranks: 0.9, 0.8 -> 120; 0.7, 0.5 -> 90; 0.4, 0.3 -> 60; 0.2, 0.1 -> 30.
  CHECK(assign_layers(p, {30, 60, 90, 120}) == std::vector<int>{30, 120, 90, 60, 120, 30, 90, 60});
  // Fewer missions than layers: the top ones, one per layer.
  CHECK(assign_layers({{0, 0, 0, 0, 0.2}, {0, 0, 0, 0, 0.5}}, {30, 60, 90, 120}) == std::vector<int>{90, 120});
  // Ties keep mission order.
  CHECK(assign_layers({{0, 0, 0, 0, 0.5}, {0, 0, 0, 0, 0.5}}, {30, 60}) == std::vector<int>{60, 30});
}

TEST_CASE("path features: length, wrapped turning and building share of the bounding box", "[altitude]") {
  std::vector<int> h(16, 0);
  h[0] = 30;   // cell (0,0)
  h[5] = 120;  // cell (1,1)
  const GridWorld w(4, 4, 1000.0, h);
  const GridLayerSpace lowest(w, 30);
  // Centre (0,0) -> centre (0,2) -> centre (1,2): length 3 km, one left turn of 90 degrees.
  const auto f = path_features({{500, 500}, {2500, 500}, {2500, 1500}}, lowest);
  CHECK(f.length_m == Approx(3000));
  CHECK(f.turning_rad == Approx(M_PI / 2));
  CHECK(f.building_share == Approx(2.0 / 6.0));
  // A heading change from +170 to -170 degrees is 20 degrees, not 340.
  const auto g = path_features({{0, 0}, {-1000, 176.3}, {-2000, 0}}, lowest);
  CHECK(g.turning_rad == Approx(2 * std::atan2(176.3, 1000)).epsilon(1e-6));

  const auto p = mission_priorities({f, {6000, M_PI, 0.5}}, PriorityWeights{});
  CHECK(p[0].L == Approx(1.0 / 3));
  CHECK(p[1].L == Approx(2.0 / 3));
  CHECK(p[0].C == Approx(0.5));
  CHECK(p[1].C == Approx(1.0));
  CHECK(p[1].T == Approx(0.5));
}
