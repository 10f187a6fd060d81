#include <catch2/catch.hpp>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/planning/hangar_placement.h"

// The one hangar placement of every world, over a hand-made PadSites: ids, endpoints that become
// hangars, and errors under the key path of what is wrong.

using namespace hp;

namespace {

// Sites every 100 m along y = 0 and y = 100 but at x = 300, where nothing may stand; pads stand 5 m up.
class LineSites final : public PadSites {
 public:
  std::vector<Vec2> candidates() const override {
    std::vector<Vec2> out;
    for (double y : {100.0, 0.0})
      for (double x = 0.0; x <= 600.0; x += 100.0)
        if (x != 300.0) out.push_back({x, y});
    return out;
  }
  std::optional<Vec2> site_of(const Endpoint& e) const override {
    if (e.xy_m->x < 0.0 || e.xy_m->x > 600.0) return std::nullopt;
    return *e.xy_m;
  }
  std::string extent() const override { return "[0, 600] m"; }
  Vec3 pad_at(Vec2 xy, std::optional<double> z_m) const override { return {xy.x, xy.y, z_m.value_or(5.0)}; }
  std::string unusable(const Vec3& pad) const override { return pad.x == 300.0 ? "x = 300 is taken" : ""; }
};

Endpoint at(double x, double y, const std::string& path) {
  Endpoint e;
  e.xy_m = Vec2{x, y};
  e.path = path;
  return e;
}

Scenario scenario_with(std::vector<std::pair<Endpoint, Endpoint>> ends) {
  Scenario s;
  s.file = "s.json";
  s.drone.speed_mps = 10.0;
  s.drone.endurance_s = 100.0;  // hops up to 850 m
  s.hangars.spacing_m = 250.0;
  for (std::size_t k = 0; k < ends.size(); ++k)
    s.missions.push_back({"m" + std::to_string(k), ends[k].first, ends[k].second, 0.0, std::nullopt, "missions[" + std::to_string(k) + "]"});
  return s;
}

}  // namespace

TEST_CASE("a generated layout holds the endpoints and numbers its hangars south to north, west to east", "[hangars][placement]") {
  const LineSites sites;
  const Scenario s = scenario_with({{at(0, 0, "missions[0].start"), at(600, 100, "missions[0].goal")}});
  const HangarPlacement p = place_hangars(sites, s);
  REQUIRE(p.hangars.size() >= 2);
  for (std::size_t k = 0; k < p.hangars.size(); ++k) {
    CHECK(p.hangars[k].id == "H" + std::to_string(k + 1));
    CHECK(p.hangars[k].position_m.z == 5.0);
    CHECK(p.hangars[k].position_m.x != 300.0);
    if (k > 0) {
      const Vec3 a = p.hangars[k - 1].position_m, b = p.hangars[k].position_m;
      CHECK((a.y < b.y || (a.y == b.y && a.x < b.x)));
    }
  }
  REQUIRE(p.mission_ends.size() == 1);
  CHECK(p.hangars[p.mission_ends[0].start].xy() == Vec2{0, 0});
  CHECK(p.hangars[p.mission_ends[0].goal].xy() == Vec2{600, 100});
  // The same seed, the same layout.
  const HangarPlacement again = place_hangars(sites, s);
  REQUIRE(again.hangars.size() == p.hangars.size());
  for (std::size_t k = 0; k < p.hangars.size(); ++k) CHECK(again.hangars[k].position_m == p.hangars[k].position_m);
}

TEST_CASE("a listed network keeps its ids and gives a new endpoint the next free id", "[hangars][placement]") {
  const LineSites sites;
  Scenario s = scenario_with({{Endpoint{}, at(500, 0, "missions[0].goal")}});
  s.missions[0].start.hangar = "H2";
  s.missions[0].start.path = "missions[0].start";
  s.hangars.list = {{"H2", at(0, 0, "hangars[0]"), 2.0}};
  const HangarPlacement p = place_hangars(sites, s);
  REQUIRE(p.hangars.size() == 2);
  CHECK(p.hangars[0].id == "H2");
  CHECK(p.hangars[0].position_m.z == 2.0);
  CHECK(p.hangars[1].id == "H2'");  // "H2" is taken
  CHECK(p.hangars[1].xy() == Vec2{500, 0});
}

TEST_CASE("placement errors name the key path of what is wrong", "[hangars][placement][errors]") {
  const LineSites sites;
  CHECK_THROWS_WITH(place_hangars(sites, scenario_with({{at(0, 0, "missions[0].start"), at(300, 0, "missions[0].goal")}})),
                    Catch::Contains("s.json: missions[0].goal") && Catch::Contains("x = 300 is taken"));
  CHECK_THROWS_WITH(place_hangars(sites, scenario_with({{at(0, 0, "missions[0].start"), at(900, 0, "missions[0].goal")}})),
                    Catch::Contains("missions[0].goal.xy_m") && Catch::Contains("outside the map [0, 600] m"));
  CHECK_THROWS_WITH(place_hangars(sites, scenario_with({{at(0, 0, "missions[0].start"), at(0, 0, "missions[0].goal")}})),
                    Catch::Contains("missions[0].goal") && Catch::Contains("equals the start"));
  Scenario unknown = scenario_with({{at(0, 0, "missions[0].start"), Endpoint{}}});
  unknown.missions[0].goal.hangar = "Z";
  unknown.missions[0].goal.path = "missions[0].goal";
  CHECK_THROWS_WITH(place_hangars(sites, unknown), Catch::Contains("missions[0].goal.hangar") && Catch::Contains("unknown hangar \"Z\""));
  Scenario far = scenario_with({{at(0, 0, "missions[0].start"), at(600, 0, "missions[0].goal")}});
  far.drone.endurance_s = 10.0;  // hops of 85 m cannot join sites 100 m apart
  CHECK_THROWS_WITH(place_hangars(sites, far), Catch::Contains("s.json: hangars"));
}
