#include <catch2/catch.hpp>

#include "hangarplan/data/geoid.h"

// EGM96 geoid heights against published values: 17.16 m at (0, 0) (NGA's EGM96 test point), about
// -32.6 m over Midtown Manhattan and +43.5 m over Den Haag.

using namespace hp;

TEST_CASE("EGM96 geoid heights are the published ones", "[geoid]") {
  const Egm96Geoid geoid;
  CHECK(geoid.geoid_height_m(0.0, 0.0) == Approx(17.16).margin(0.01));
  CHECK(geoid.geoid_height_m(40.7579, -73.9690) == Approx(-32.6).margin(0.1));
  CHECK(geoid.geoid_height_m(52.0, 4.36) == Approx(43.5).margin(0.1));
  // A height above mean sea level becomes one above the ellipsoid: 100 m AMSL in NYC is 67.4 m.
  CHECK(geoid.ellipsoid_height_m(40.7579, -73.9690, 100.0) == Approx(67.4).margin(0.1));
}
