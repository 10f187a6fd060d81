#include <catch2/catch.hpp>

#include "hangarplan/planning/leg_path.h"

using namespace hp;

TEST_CASE("collinear interior points are dropped, turns are kept", "[leg_path]") {
  const std::vector<Vec2> path{{0, 0}, {1, 1}, {2, 2}, {3, 2}, {4, 2}, {4, 3}};
  CHECK(drop_collinear_points(path) == std::vector<Vec2>{{0, 0}, {2, 2}, {4, 2}, {4, 3}});
  // A point that doubles back is not inside its neighbours' segment: it stays.
  const std::vector<Vec2> back{{0, 0}, {2, 0}, {1, 0}};
  CHECK(drop_collinear_points(back) == back);
}

TEST_CASE("a leg climbs to the layer, flies and descends; its length is 3-D", "[leg_path]") {
  const auto w = leg_waypoints({{0, 0}, {3, 4}}, 0.0, 10.0, 30.0);
  CHECK(w == std::vector<Vec3>{{0, 0, 0}, {0, 0, 30}, {3, 4, 30}, {3, 4, 10}});
  CHECK(polyline_length(w) == Approx(30 + 5 + 20));
  // A hangar at the layer's altitude adds no vertical segment.
  CHECK(leg_waypoints({{0, 0}, {3, 4}}, 30.0, 30.0, 30.0).size() == 2);
}
