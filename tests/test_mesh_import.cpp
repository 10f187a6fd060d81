#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_import.h"
#include "support/mesh_files.h"
#include "support/plan_check.h"

using namespace hp;

namespace {

TriangleMesh box_mesh(Vec2 centre, Vec2 half, double top, double rotation = 0.0) {
  TriangleMesh m;
  add_box(m, centre, half, rotation, 0.0, top);
  return m;
}

}  // namespace

TEST_CASE("import reads OBJ, PLY, STL, glTF, GLB and DAE, Z-up in metres and Y-up in millimetres", "[mesh][import]") {
  const TriangleMesh box = box_mesh({5, 10}, {5, 10}, 30);  // [0,10] x [0,20] x [0,30]
  for (const std::string format : {"obj", "ply", "stl", "gltf", "glb", "dae"})
    for (const bool y_up_mm : {false, true}) {
      INFO(format << (y_up_mm ? " y-up mm" : " z-up m"));
      const double scale = y_up_mm ? 0.001 : 1.0;
      const std::string path = test::write_mesh(test::as_source(box, scale, y_up_mm), "box-" + std::string(y_up_mm ? "y" : "z"), format);
      const ImportedMesh m = import_meshes({{path}, scale, y_up_mm ? UpAxis::y : UpAxis::z, {}});
      CHECK(m.report.triangles == 12);
      const Box3 b = m.report.bounds;
      CHECK(b.min.x == Approx(0).margin(1e-4));
      CHECK(b.min.y == Approx(0).margin(1e-4));
      CHECK(b.min.z == Approx(0).margin(1e-4));
      CHECK(b.max.x == Approx(10).margin(1e-4));
      CHECK(b.max.y == Approx(20).margin(1e-4));
      CHECK(b.max.z == Approx(30).margin(1e-4));
    }
}

TEST_CASE("import merges several files and applies the planning offset", "[mesh][import]") {
  const std::string a = test::write_mesh(box_mesh({5, 5}, {5, 5}, 10), "merge-a", "stl");
  const std::string b = test::write_mesh(box_mesh({105, 5}, {5, 5}, 50), "merge-b", "obj");
  const ImportedMesh m = import_meshes({{a, b}, 1.0, UpAxis::z, {100, 0, 0}});
  CHECK(m.report.files.size() == 2);
  CHECK(m.report.triangles == 24);
  CHECK(m.report.bounds.min.x == Approx(-100));
  CHECK(m.report.bounds.max.x == Approx(10));
  CHECK(m.report.bounds.max.z == Approx(50));
}

TEST_CASE("OBJ coordinates near 447 000 m keep their centimetres", "[mesh][import]") {
  const std::string path = test::temp_path("far.obj");
  std::ofstream(path) << "v 85123.456 447654.321 1.234\nv 85133.457 447654.322 1.234\nv 85123.456 447664.329 11.235\nf 1 2 3\n";
  const ImportedMesh m = import_meshes({{path}, 1.0, UpAxis::z, {85000, 447000, 0}});
  REQUIRE(m.mesh.vertices.size() == 3);
  CHECK(m.mesh.vertices[0].x == Approx(123.456).margin(1e-6));
  CHECK(m.mesh.vertices[0].y == Approx(654.321).margin(1e-6));
  CHECK(m.mesh.vertices[1].x == Approx(133.457).margin(1e-6));
  CHECK(m.mesh.vertices[2].y == Approx(664.329).margin(1e-6));
}

TEST_CASE("degenerate and non-triangle faces are dropped and counted", "[mesh][import]") {
  const std::string path = test::temp_path("dirty.obj");
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 0 0 5\nf 1 2 3\nf 1 2 4\nl 1 5\nf 1 2 3 5\n";
  const ImportedMesh m = import_meshes({{path}, 1.0, UpAxis::z, {}});
  CHECK(m.report.dropped_degenerate == 1);    // 1 2 4 are collinear
  CHECK(m.report.dropped_non_triangle == 1);  // the line
  CHECK(m.report.triangles == 3);             // the triangle and the quad's two halves
}

TEST_CASE("missing, empty and unreadable mesh files are errors naming the file", "[mesh][import][errors]") {
  CHECK_THROWS_WITH(import_meshes({{"/nonexistent/city.stl"}, 1.0, UpAxis::z, {}}), Catch::Contains("/nonexistent/city.stl"));
  const std::string empty = test::temp_path("empty.stl");
  std::ofstream(empty).close();
  CHECK_THROWS_WITH(import_meshes({{empty}, 1.0, UpAxis::z, {}}), Catch::Contains("empty.stl") && Catch::Contains("empty"));
  const std::string garbage = test::temp_path("garbage.glb");
  std::ofstream(garbage) << "this is not a mesh at all \x01\x02\x03";
  CHECK_THROWS_WITH(import_meshes({{garbage}, 1.0, UpAxis::z, {}}), Catch::Contains("garbage.glb"));
}

TEST_CASE("a file that crashes assimp is an error naming it, not a crash of ours", "[mesh][import][errors][fuzz]") {
  // Found by fuzz_mesh_import: a malformed PLY header on which assimp 5.2.5 segfaults. The import
  // runs each file in a child process, so whatever assimp does, the caller gets an error.
  const std::string path = std::string(HANGARPLAN_SOURCE_DIR) + "/tests/data/assimp-5.2-ply-crash.ply";
  CHECK_THROWS_AS(import_meshes({{path}, 1.0, UpAxis::z, {}}), MeshImportError);
  CHECK_THROWS_WITH(import_meshes({{path}, 1.0, UpAxis::z, {}}), Catch::Contains("assimp-5.2-ply-crash.ply"));
}

TEST_CASE("an import that does not finish in time is stopped with an error", "[mesh][import][errors]") {
  // No assimp hang on demand: a time-out far shorter than any import stands in for one.
  TriangleMesh box;
  add_box(box, {0, 0}, {1, 1}, 0.0, 0.0, 1.0);
  MeshImportConfig config{{test::write_mesh(box, "slow", "obj")}, 1.0, UpAxis::z, {}};
  config.timeout_s = 1e-6;
  CHECK_THROWS_WITH(import_meshes(config), Catch::Contains("slow.obj") && Catch::Contains("did not finish"));
  config.timeout_s = 60.0;
  CHECK(import_meshes(config).report.triangles == 12);
}

TEST_CASE("an imported mesh round-trips through its cache form", "[mesh][import][cache]") {
  const ImportedMesh m = import_meshes({{test::write_mesh(box_mesh({1, 2}, {3, 4}, 5, 0.3), "cached", "obj")}, 1.0, UpAxis::z, {}});
  const std::string bytes = serialize(m);
  const auto back = deserialize(bytes);
  REQUIRE(back);
  CHECK(back->mesh.vertices == m.mesh.vertices);
  CHECK(back->mesh.triangles == m.mesh.triangles);
  CHECK(back->report.triangles == m.report.triangles);
  REQUIRE(back->report.files.size() == 1);
  CHECK(back->report.files[0].path == m.report.files[0].path);
  CHECK_FALSE(deserialize(bytes.substr(0, bytes.size() - 3)).has_value());
  CHECK_FALSE(deserialize("not a mesh").has_value());
}

TEST_CASE("vertices that no triangle uses are skipped and counted", "[mesh][import]") {
  // As in glTF files whose meshes share one vertex buffer (assimp hands each mesh all of them).
  const std::string path = test::temp_path("unused.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n9 9 9\n1 0 0\n8 8 8\n0 1 0\n7 7 7\n3 0 2 4\n";
  const ImportedMesh m = import_meshes({{path}, 1.0, UpAxis::z, {}});
  CHECK(m.report.triangles == 1);
  CHECK(m.mesh.vertices.size() == 3);
  CHECK(m.report.files[0].unused_vertices == 3);
  CHECK(m.report.bounds.max.x == Approx(1.0));
}
