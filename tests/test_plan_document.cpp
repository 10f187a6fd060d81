#include <catch2/catch.hpp>

#include "hangarplan/data/plan_reader.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/geometry/errors.h"
#include "support/plan_check.h"

// plan.json's writer and reader share one set of types: what we write reads back to the same text.

using namespace hp;

namespace {

const std::string kExpected = std::string(HANGARPLAN_SOURCE_DIR) + "/tests/expected/";

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("plan.json round-trips byte for byte through the reader and the writer", "[plan][format]") {
  for (const char* name : {"paper.plan.json", "demo.plan.json", "nyc_midtown_east.plan.json"}) {
    INFO(name);
    const std::string text = test::read_text(kExpected + name);
    REQUIRE_FALSE(text.empty());
    const PlanDoc doc = parse_plan(text, name);
    CHECK(plan_json(doc) == text);
  }
  const PlanDoc paper = read_plan(kExpected + "paper.plan.json");
  REQUIRE(paper.grid());
  CHECK(paper.grid()->rows == 50);
  CHECK(paper.missions.size() == 4);
  CHECK(paper.missions[0].legs.front().stopped_by == "completed");
  const PlanDoc demo = read_plan(kExpected + "demo.plan.json");
  REQUIRE(demo.mesh());
  CHECK(demo.mesh()->source.files == std::vector<std::string>{"DEMO_DIR/demo_city.stl"});
  REQUIRE(demo.origin);
  CHECK(demo.origin->lat == 52.0116);
}

TEST_CASE("the plan reader refuses legs that were not verified, naming the key", "[plan][format][errors]") {
  const std::string text = test::read_text(kExpected + "paper.plan.json");
  const std::string colliding = replace_once(text, "\"collision_free\": true", "\"collision_free\": false");
  CHECK_THROWS_WITH(parse_plan(colliding, "p.json"), Catch::Contains("missions[0].legs[0].verified.collision_free"));
  const std::string too_long = replace_once(text, "\"within_range\": true", "\"within_range\": false");
  CHECK_THROWS_WITH(parse_plan(too_long, "p.json"),
                    Catch::Contains("missions[0].legs[0].verified.within_range") && Catch::Contains("range"));
  const std::string stopped = replace_once(text, "\"stopped_by\": \"completed\"", "\"stopped_by\": \"tired\"");
  CHECK_THROWS_WITH(parse_plan(stopped, "p.json"), Catch::Contains("stopped_by"));
  CHECK_THROWS_AS(parse_plan("{\"format\": \"hangarplan.plan/1\"", "p.json"), InputError);
}
