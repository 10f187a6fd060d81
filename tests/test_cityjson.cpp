#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "hangarplan/geometry/cityjson.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/polygon_triangulation.h"
#include "hangarplan/geometry/zip_archive.h"
#include "support/city_data.h"
#include "support/plan_check.h"

// CityJSON on hand-made files with known answers: each geometry type, holes, the transform, geometry
// templates, the level of detail, CityJSONSeq, the classes, and errors by key path; then the real
// files in ../shared/data/cities.

using namespace hp;

namespace {

using json = nlohmann::json;

double area(const CityJsonModel& m, const std::string& prefix = "") {
  double a = 0.0;
  for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k)
    if (m.mesh.class_names[m.mesh.triangle_class[k]].rfind(prefix, 0) == 0) {
      const auto t = m.mesh.triangle(k);
      a += 0.5 * doubled_area(t[0], t[1], t[2]);
    }
  return a;
}

std::map<std::string, int> classes(const CityJsonModel& m) {
  std::map<std::string, int> out;
  for (std::uint16_t c : m.mesh.triangle_class) ++out[m.mesh.class_names[c]];
  return out;
}

// A unit cube's six faces (vertices 0-7), as a Solid's shell.
json cube_shell() {
  return json::parse("[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]");
}

// Whole numbers as JSON integers (what a file with a transform must hold), others as they are.
json number(double x) { return x == std::floor(x) && std::fabs(x) < 1e15 ? json(static_cast<long long>(x)) : json(x); }

json cube_vertices(double s, double dx = 0.0) {
  json v = json::array();
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}})
    v.push_back({number(p[0] * s + dx), number(p[1] * s), number(p[2] * s)});
  return v;
}

json city(json objects, json vertices, const std::string& version = "2.0") {
  return {{"type", "CityJSON"}, {"version", version}, {"CityObjects", std::move(objects)}, {"vertices", std::move(vertices)}};
}

std::string error_of(const std::string& text) {
  try {
    read_cityjson(text, "bad.city.json");
  } catch (const MeshImportError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a Solid through the file's transform: 12 triangles, the cube's area, classes from the semantics", "[cityjson]") {
  const std::string text = test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/tests/fuzz/corpus/cityjson/box.city.json");
  const CityJsonModel m = read_cityjson(text, "box.city.json");
  CHECK(m.version == "2.0");
  CHECK(m.reference_system == "https://www.opengis.net/def/crs/EPSG/0/7415");
  CHECK(m.objects == 2);
  const Box3 b = m.mesh.bounds();
  CHECK(b.min.x == Approx(100.0));
  CHECK(b.min.y == Approx(200.0));
  CHECK(b.max.x == Approx(110.0));
  CHECK(b.max.z == Approx(10.0));
  CHECK(area(m, "Building") == Approx(600.0));
  CHECK(area(m, "TINRelief") == Approx(100.0));
  const auto c = classes(m);
  CHECK(c.at("Building/GroundSurface") == 2);
  CHECK(c.at("Building/RoofSurface") == 2);
  CHECK(c.at("Building/WallSurface") == 8);
  CHECK(c.at("TINRelief") == 2);
}

TEST_CASE("a polygon with a hole is triangulated around the hole", "[cityjson]") {
  const std::string text = test::read_text(std::string(HANGARPLAN_SOURCE_DIR) + "/tests/fuzz/corpus/cityjson/holes_templates.city.json");
  const CityJsonModel m = read_cityjson(text, "holes.city.json");
  CHECK(area(m, "LandUse") == Approx(100.0 - 36.0));
  for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k) {
    if (m.mesh.class_names[m.mesh.triangle_class[k]] != "LandUse") continue;
    const auto t = m.mesh.triangle(k);
    const double cx = (t[0].x + t[1].x + t[2].x) / 3.0, cy = (t[0].y + t[1].y + t[2].y) / 3.0;
    CHECK_FALSE((cx > 2.0 && cx < 8.0 && cy > 2.0 && cy < 8.0));  // nothing in the hole
  }
  // The tree: its template's triangle, scaled by 2, at the reference point (50, 50, 0).
  std::vector<Vec3> tree;
  for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k)
    if (m.mesh.class_names[m.mesh.triangle_class[k]] == "SolitaryVegetationObject")
      for (int i = 0; i < 3; ++i) tree.push_back(m.mesh.triangle(k)[i]);
  REQUIRE(tree.size() == 3);
  CHECK(std::count(tree.begin(), tree.end(), Vec3{50, 50, 0}) == 1);
  CHECK(std::count(tree.begin(), tree.end(), Vec3{52, 50, 0}) == 1);
  CHECK(std::count(tree.begin(), tree.end(), Vec3{50, 50, 2}) == 1);
  // Triangulation alone: a concave L with a notch.
  const auto l = triangulate_polygon({{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}});
  CHECK(l.size() == 4);
  CHECK(triangulate_polygon({{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}}).empty());  // no area
}

TEST_CASE("MultiSolid and CompositeSolid, and the level of detail per object", "[cityjson]") {
  // A solid is a list of shells; MultiSolid and CompositeSolid list solids.
  const json solid = json::array({cube_shell()});
  json objects = {{"two", {{"type", "Building"},
                           {"geometry", {{{"type", "MultiSolid"}, {"lod", "1"}, {"boundaries", json::array({solid, solid})}},
                                         {{"type", "CompositeSolid"}, {"lod", "2.2"}, {"boundaries", json::array({solid})}}}}}}};
  const std::string text = city(objects, cube_vertices(10.0)).dump();
  CHECK(area(read_cityjson(text, "a")) == Approx(600.0));  // the highest: 2.2, one cube
  CityJsonOptions lod1;
  lod1.lod = "2";
  CHECK(area(read_cityjson(text, "a", lod1)) == Approx(1200.0));  // at most 2: LoD 1, two cubes
  lod1.lod = "0";
  CHECK(area(read_cityjson(text, "a", lod1)) == Approx(1200.0));  // nothing at 0 or below: the lowest
  CHECK(read_cityjson(text, "a").skipped_geometries == 1);
  // CityJSON 1.0 wrote the LoD as a number.
  objects["two"]["geometry"][1]["lod"] = 2.2;
  CHECK(area(read_cityjson(city(objects, cube_vertices(10.0), "1.0").dump(), "a")) == Approx(600.0));
}

TEST_CASE("CityJSONSeq: a header line, then features with vertices of their own, through the header's transform", "[cityjson]") {
  const json header = {{"type", "CityJSON"}, {"version", "2.0"}, {"transform", {{"scale", {0.5, 0.5, 0.5}}, {"translate", {10, 0, 0}}}},
                       {"CityObjects", json::object()}, {"vertices", json::array()}};
  auto feature = [&](const std::string& id, double dx) {
    return json{{"type", "CityJSONFeature"}, {"id", id},
                {"CityObjects", {{id, {{"type", "Building"}, {"geometry", {{{"type", "Solid"}, {"lod", "1"}, {"boundaries", {cube_shell()}}}}}}}}},
                {"vertices", cube_vertices(2.0, dx)}};
  };
  const std::string text = header.dump() + "\n" + feature("a", 0).dump() + "\n\n" + feature("b", 10).dump() + "\n";
  const CityJsonModel m = read_cityjson(text, "seq.city.jsonl");
  CHECK(m.objects == 2);
  CHECK(area(m) == Approx(2 * 6.0));
  CHECK(m.mesh.bounds().max.x == Approx(10 + 0.5 * 12));
  // An error names its line.
  CHECK_THAT(error_of(header.dump() + "\n" + feature("a", 0).dump() + "\n{\"type\": \"Nonsense\"}\n"),
             Catch::Contains("line 3") && Catch::Contains("CityJSONFeature"));
}

TEST_CASE("CityJSON errors name the key path and what was expected", "[cityjson][errors]") {
  json objects = {{"b", {{"type", "Building"}, {"geometry", {{{"type", "Solid"}, {"lod", "1"}, {"boundaries", {cube_shell()}}}}}}}};
  json bad = city(objects, cube_vertices(1.0));
  bad["CityObjects"]["b"]["geometry"][0]["boundaries"][0][1][0][2] = 99;
  CHECK_THAT(error_of(bad.dump()), Catch::Contains("CityObjects.b.geometry[0].boundaries[0][1][0][2]") && Catch::Contains("below 8"));
  // Versions the specification does not have, or not read here.
  for (const char* version : {"0.6", "2.1", "1.5", "2", "v2.0", "2.0.0"})
    CHECK_THAT(error_of(city(objects, cube_vertices(1.0), version).dump()), Catch::Contains("version") && Catch::Contains("0.8, 0.9, 1.0, 1.1 and 2.0"));
  // With a transform: a vertex that is not integers, a scale of 0.
  bad = city(objects, cube_vertices(1.0));
  bad["transform"] = {{"scale", {0.001, 0.001, 0.001}}, {"translate", {0, 0, 0}}};
  CHECK(error_of(bad.dump()).empty());
  bad["vertices"][2] = {1000.5, 1000, 0};
  CHECK_THAT(error_of(bad.dump()), Catch::Contains("vertices[2]") && Catch::Contains("integers"));
  bad["vertices"][2] = {1000, 1000, 0};
  bad["transform"]["scale"] = {0.001, 0.001, 0};
  CHECK_THAT(error_of(bad.dump()), Catch::Contains("transform.scale[2]") && Catch::Contains("flattens"));
  // A hole outside its outer ring: a floor with a "hole" beside it.
  json floor = city({{"f", {{"type", "LandUse"}, {"geometry", {{{"type", "MultiSurface"}, {"lod", "1"},
                                                                 {"boundaries", {{{0, 1, 2, 3}, {4, 5, 6, 7}}}}}}}}}},
                    json::parse("[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[2,2,0],[8,2,0],[8,8,0],[2,8,0]]"));
  CHECK(error_of(floor.dump()).empty());
  floor["vertices"][5] = {18, 2, 0};
  CHECK_THAT(error_of(floor.dump()), Catch::Contains("CityObjects.f.geometry[0].boundaries[0][1]") && Catch::Contains("outside its surface's outer ring"));
  CHECK_THAT(error_of("{\"type\": \"FeatureCollection\"}"), Catch::Contains("not a CityJSON file"));
  CHECK_THAT(error_of("{\"type\": \"CityJSON\", "), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of("{\"type\": \"CityJSON\", \"version\": \"2.0\", \"vertices\": [[1e999, 0, 0]]}"), Catch::Contains("not valid JSON"));  // found by the fuzzer
  bad = city(objects, cube_vertices(1.0));
  bad["transform"] = {{"scale", {1e300, 1, 1}}, {"translate", {0, 0, 0}}};
  bad["vertices"][1] = {1e300, 0, 0};
  CHECK_THAT(error_of(bad.dump()), Catch::Contains("vertices[1]") && Catch::Contains("transform"));
  json no_template = city({{"t", {{"type", "SolitaryVegetationObject"},
                                  {"geometry", {{{"type", "GeometryInstance"}, {"template", 0}, {"boundaries", {0}},
                                                 {"transformationMatrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}}}}}},
                          cube_vertices(1.0));
  CHECK_THAT(error_of(no_template.dump()), Catch::Contains("geometry-templates"));
  bad = city(objects, cube_vertices(1.0));
  bad["vertices"][3] = {1, "two", 3};
  CHECK_THAT(error_of(bad.dump()), Catch::Contains("vertices[3]"));
}

TEST_CASE("the CityJSON files of the real cities: Delft (2.0), Den Haag (2.0, zipped), Rotterdam (0.8)", "[cityjson][city]") {
  const auto delft = test::city_or_skip("delft");
  const auto den_haag = test::city_or_skip("den_haag");
  const auto rotterdam = test::city_or_skip("rotterdam_delfshaven");
  if (!delft || !den_haag || !rotterdam) return;
  MeshImportConfig config;
  config.sources = {*delft + "/delft.city.json"};
  // PROVENANCE: 36 271 triangles, of which one has no area.
  CHECK(import_meshes(config).report.triangles == 36270);
  config.sources = {*den_haag + "/DenHaag_01.city.json.zip"};
  const ImportedMesh dh = import_meshes(config);
  CHECK(dh.report.triangles == 41179);  // 41 183 in the glTF of the same tile, 4 without area
  CHECK(dh.report.files[0].meshes == 1990 + 1);  // the buildings and parts with a solid, and the terrain
  const CityJsonModel m = read_cityjson(test::read_text(*delft + "/delft.city.json"), "delft.city.json");
  const auto c = classes(m);
  CHECK(c.count("Building") == 1);  // Delft's file has no semantic surfaces
  CHECK(c.count("WaterBody") == 1);
  CHECK(c.count("Road") == 1);
  const CityJsonModel h = read_cityjson(read_single_zip_entry(*den_haag + "/DenHaag_01.city.json.zip"), "DenHaag_01.city.json");
  CHECK(classes(h).count("BuildingPart/RoofSurface") == 1);
  CHECK(classes(h).count("TINRelief") == 1);
  config.sources = {*rotterdam + "/3-20-DELFSHAVEN.v0.8.city.json"};
  CHECK(import_meshes(config).report.triangles > 37000);
}

TEST_CASE("a large CityJSON file reports its progress as its objects are read", "[cityjson]") {
  json objects = json::object();
  json vertices = json::array();
  for (int k = 0; k < 10000; ++k) {
    objects["o" + std::to_string(k)] = {{"type", "Building"},
                                         {"geometry", {{{"type", "MultiSurface"}, {"lod", "1"}, {"boundaries", {{{3 * k, 3 * k + 1, 3 * k + 2}}}}}}}};
    for (const auto& v : {json{k, 0, 0}, json{k + 1, 0, 0}, json{k, 1, 1}}) vertices.push_back(v);
  }
  std::vector<double> seen;
  CityJsonOptions options;
  options.progress = [&](double f) { seen.push_back(f); };
  const CityJsonModel m = read_cityjson(city(objects, vertices).dump(), "many.city.json", options);
  CHECK(m.mesh.triangles.size() == 10000);
  REQUIRE(seen.size() == 2);  // every 4096 objects
  CHECK(seen[0] < seen[1]);
  CHECK(seen[1] <= 1.0);
}
