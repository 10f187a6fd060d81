#include <catch2/catch.hpp>

#include "hangarplan/data/utc_time.h"

using namespace hp;

TEST_CASE("plan times as UTC: offsets, fractions, day, month and leap-year rollovers", "[time]") {
  CHECK(utc_after("2026-01-01T00:00:00Z", 0.0) == "2026-01-01T00:00:00.000Z");
  CHECK(utc_after("2026-01-01T00:00:00Z", 5413.2505) == "2026-01-01T01:30:13.251Z");
  CHECK(utc_after("2026-06-01T08:30:00+02:00", 0.0) == "2026-06-01T06:30:00.000Z");
  CHECK(utc_after("2026-06-01T00:30:00+02:00", 0.0) == "2026-05-31T22:30:00.000Z");
  CHECK(utc_after("2026-06-01T23:00:00-05:30", 0.0) == "2026-06-02T04:30:00.000Z");
  CHECK(utc_after("2028-02-28T23:59:59.5Z", 1.0) == "2028-02-29T00:00:00.500Z");  // 2028 is a leap year
  CHECK(utc_after("2026-12-31T23:00:00Z", 7200.0) == "2027-01-01T01:00:00.000Z");
  CHECK(utc_compact_after("2026-01-01T00:00:00Z", 3913.9996) == "20260101T010514Z");
  CHECK_THROWS_AS(utc_after("soon", 0.0), std::invalid_argument);
}
