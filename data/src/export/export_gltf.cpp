#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "hangarplan/data/exporters.h"
#include "hangarplan/planning/mesh_plan_world.h"
#include "hangarplan/geometry/city_generator.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"

namespace hp {
namespace {

aiMaterial* material(const std::string& name, double r, double g, double b) {
  auto* m = new aiMaterial();
  const aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D colour(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), 1.0f);
  m->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  return m;
}

// glTF is Y-up: the planning frame's (x, y, z) becomes (x, z, -y).
aiMesh* to_ai_mesh(const TriangleMesh& mesh, const std::string& name, unsigned material_index) {
  auto* m = new aiMesh();
  m->mName = aiString(name);
  m->mMaterialIndex = material_index;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned k = 0; k < m->mNumVertices; ++k) {
    const Vec3 v = mesh.vertices[k];
    m->mVertices[k] = aiVector3D(static_cast<float>(v.x), static_cast<float>(v.z), static_cast<float>(-v.y));
  }
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned k = 0; k < m->mNumFaces; ++k) {
    m->mFaces[k].mNumIndices = 3;
    m->mFaces[k].mIndices = new unsigned[3]{mesh.triangles[k][0], mesh.triangles[k][1], mesh.triangles[k][2]};
  }
  return m;
}

// A square tube of side w along a-b (a box oriented along the segment).
void add_tube(TriangleMesh& mesh, Vec3 a, Vec3 b, double w) {
  const Vec3 d = b - a;
  const double len = norm(d);
  if (len <= 0.0) return;
  const Vec3 e{d.x / len, d.y / len, d.z / len};
  Vec3 u = std::fabs(e.z) < 0.9 ? Vec3{-e.y, e.x, 0.0} : Vec3{1.0, 0.0, 0.0};
  const double un = norm(u);
  u = {u.x / un * w / 2, u.y / un * w / 2, u.z / un * w / 2};
  const Vec3 v{(e.y * u.z - e.z * u.y), (e.z * u.x - e.x * u.z), (e.x * u.y - e.y * u.x)};
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (Vec3 p : {a, b})
    for (int s : {0, 1, 2, 3}) {
      const double su = (s == 0 || s == 3) ? -1 : 1, sv = s < 2 ? -1 : 1;
      mesh.vertices.push_back({p.x + su * u.x + sv * v.x, p.y + su * u.y + sv * v.y, p.z + su * u.z + sv * v.z});
    }
  const std::uint32_t faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                      {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& f : faces) mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
}

// What assimp's glTF 2 writer leaves to us: open city meshes are double-sided (their roofs have no
// back), the extensions it declares whether used or not are dropped unless something uses them, and
// each route node says in its extras what its tube stands for.
void finish_gltf_json(nlohmann::json& doc, double drone_radius_m, double tube_width_m) {
  for (auto& m : doc["materials"]) m["doubleSided"] = true;
  const std::string text = doc.dump();
  if (doc.contains("extensionsUsed")) {
    nlohmann::json used = nlohmann::json::array();
    for (const auto& e : doc["extensionsUsed"]) {
      // Declared in extensionsUsed itself once; used if it also stands as a key somewhere else.
      const std::string key = "\"" + e.get<std::string>() + "\":";
      if (text.find(key) != std::string::npos) used.push_back(e);
    }
    if (used.empty()) doc.erase("extensionsUsed");
    else doc["extensionsUsed"] = used;
  }
  for (auto& n : doc["nodes"])
    if (n.contains("name") && n["name"].get<std::string>().rfind("route-", 0) == 0)
      n["extras"] = {{"drone_radius_m", drone_radius_m}, {"tube_width_m", tube_width_m}, {"note", "tubes are drawn wider than the drone to be seen"}};
}

std::uint32_t read_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void append_u32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

// A .glb is a header, a JSON chunk and a binary chunk: the JSON chunk rewritten, the rest kept.
void finish_glb(const std::string& path, double drone_radius_m, double tube_width_m) {
  std::string bytes;
  if (!read_file(path, bytes) || bytes.size() < 20 || read_u32(bytes, 0) != 0x46546C67u) throw OutputError(path, "assimp wrote no GLB");
  const std::uint32_t json_length = read_u32(bytes, 12);
  if (read_u32(bytes, 16) != 0x4E4F534Au || 20 + json_length > bytes.size()) throw OutputError(path, "assimp's GLB has no JSON chunk first");
  nlohmann::json doc = nlohmann::json::parse(bytes.substr(20, json_length));
  finish_gltf_json(doc, drone_radius_m, tube_width_m);
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json += ' ';
  const std::string rest = bytes.substr(20 + json_length);
  std::string out;
  append_u32(out, 0x46546C67u);
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size()));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  append_u32(out, 0x4E4F534Au);
  out += json;
  out += rest;
  write_file_atomically(path, out);
}

void finish_gltf(const std::string& path, double drone_radius_m, double tube_width_m) {
  std::string text;
  if (!read_file(path, text)) throw OutputError(path, "assimp wrote no glTF");
  nlohmann::json doc = nlohmann::json::parse(text);
  finish_gltf_json(doc, drone_radius_m, tube_width_m);
  write_file_atomically(path, doc.dump(1) + "\n");
}

}  // namespace

void export_gltf(const PlanDoc& plan, const std::string& path, bool binary) {
  TriangleMesh world;
  double extent = 1.0;
  if (const GridWorldDoc* g = plan.grid()) {
    for (int r = 0; r < g->rows; ++r)
      for (int c = 0; c < g->cols; ++c) {
        const int h = g->height_m(r, c);
        if (h > 0) add_box(world, {(c + 0.5) * g->cell_m, (r + 0.5) * g->cell_m}, {0.45 * g->cell_m, 0.45 * g->cell_m}, 0.0, 0.0, h);
      }
    extent = std::max(g->rows, g->cols) * g->cell_m;
  } else {
    world = plan_world_mesh(plan).solid;
    const Box3 b = world.bounds();
    extent = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  }
  // Tubes as wide as the drone, or 0.2 % of the scene if that is wider (a 1 m drone is a hairline in a
  // city), but no wider than half the layers' spacing, so that routes on neighbouring layers stay apart.
  const double radius = plan.drone.radius_m;
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < plan.layers_m.size(); ++k) spacing = std::min(spacing, static_cast<double>(plan.layers_m[k] - plan.layers_m[k - 1]));
  const double tube = std::max({2.0 * radius, std::min(0.002 * extent, 0.5 * spacing), 0.5});

  aiScene scene;
  const unsigned n_layers = static_cast<unsigned>(plan.layers_m.size());
  scene.mNumMaterials = 1 + n_layers;
  scene.mMaterials = new aiMaterial*[scene.mNumMaterials];
  scene.mMaterials[0] = material("buildings", 0.7, 0.7, 0.72);
  for (unsigned k = 0; k < n_layers; ++k) {
    const std::string c = layer_colour(plan, plan.layers_m[k]);
    scene.mMaterials[1 + k] = material("layer-" + std::to_string(plan.layers_m[k]), std::stoi(c.substr(1, 2), nullptr, 16) / 255.0,
                                       std::stoi(c.substr(3, 2), nullptr, 16) / 255.0, std::stoi(c.substr(5, 2), nullptr, 16) / 255.0);
  }
  std::vector<aiMesh*> meshes;
  if (!world.triangles.empty()) meshes.push_back(to_ai_mesh(world, "world", 0));
  for (const PlanMissionDoc& m : plan.missions) {
    TriangleMesh route;
    // A descent onto a stop and the climb out of it are one segment twice: drawn once (no flicker).
    std::vector<std::pair<Vec3, Vec3>> drawn;
    for (const PlanLegDoc& leg : m.legs)
      for (std::size_t k = 1; k < leg.waypoints_m.size(); ++k) {
        const Vec3 a = leg.waypoints_m[k - 1], b = leg.waypoints_m[k];
        if (std::find_if(drawn.begin(), drawn.end(), [&](const auto& s) { return (s.first == a && s.second == b) || (s.first == b && s.second == a); }) !=
            drawn.end())
          continue;
        drawn.push_back({a, b});
        add_tube(route, a, b, tube);
      }
    unsigned layer = 0;
    for (unsigned k = 0; k < n_layers; ++k)
      if (plan.layers_m[k] == m.layer_m) layer = k;
    if (!route.triangles.empty()) meshes.push_back(to_ai_mesh(route, "route-" + m.id, 1 + layer));
  }
  scene.mNumMeshes = static_cast<unsigned>(meshes.size());
  scene.mMeshes = new aiMesh*[meshes.size()];
  scene.mRootNode = new aiNode("hangarplan");
  scene.mRootNode->mNumChildren = scene.mNumMeshes;
  scene.mRootNode->mChildren = new aiNode*[meshes.size()];
  for (unsigned k = 0; k < scene.mNumMeshes; ++k) {
    scene.mMeshes[k] = meshes[k];
    auto* node = new aiNode(meshes[k]->mName.C_Str());
    node->mParent = scene.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{k};
    scene.mRootNode->mChildren[k] = node;
  }
  // Written into a fresh folder beside the target and moved out, so that nothing half-written is left
  // behind (a .gltf comes with a .bin buffer named after it).
  prepare_output_file(path);
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path() / (".hangarplan-export-" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
  std::filesystem::create_directories(folder, ec);
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, binary ? "glb2" : "gltf2", (folder / target.filename()).string()) != AI_SUCCESS) {
    std::filesystem::remove_all(folder, ec);
    throw OutputError(path, std::string("glTF export failed: ") + exporter.GetErrorString());
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    std::filesystem::rename(entry.path(), target.parent_path() / entry.path().filename(), ec);
  std::filesystem::remove_all(folder);
  if (ec) throw OutputError(path, "cannot write: " + ec.message());
  if (binary) finish_glb(path, radius, tube);
  else finish_gltf(path, radius, tube);
}

}  // namespace hp
