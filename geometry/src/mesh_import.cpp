#include "hangarplan/geometry/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hp {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// OBJ text with every "v x y z" shifted by -centre (computed in double from the file's own bounds).
// Returns the shifted text and the centre; non-vertex lines are kept as they are.
std::string recentred_obj(const std::string& text, Vec3& centre) {
  Box3 box;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    double x, y, z;
    if (std::sscanf(line.c_str() + 1, "%lf %lf %lf", &x, &y, &z) == 3) box.add({x, y, z});
  }
  if (box.empty()) return text;
  centre = {std::round(0.5 * (box.min.x + box.max.x)), std::round(0.5 * (box.min.y + box.max.y)),
            std::round(0.5 * (box.min.z + box.max.z))};
  std::ostringstream out;
  std::istringstream again(text);
  char buffer[160];
  while (std::getline(again, line)) {
    double x, y, z;
    if (line.size() >= 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t') &&
        std::sscanf(line.c_str() + 1, "%lf %lf %lf", &x, &y, &z) == 3) {
      std::snprintf(buffer, sizeof buffer, "v %.6f %.6f %.6f\n", x - centre.x, y - centre.y, z - centre.z);
      out << buffer;
    } else {
      out << line << '\n';
    }
  }
  return out.str();
}

// Double-precision 4x4 from assimp's float matrix.
struct Transform {
  double m[4][4];
  Vec3 apply(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z + m[0][3], m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z + m[1][3],
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z + m[2][3]};
  }
  Transform then(const aiMatrix4x4& local) const {  // this * local
    const double l[4][4] = {{local.a1, local.a2, local.a3, local.a4},
                            {local.b1, local.b2, local.b3, local.b4},
                            {local.c1, local.c2, local.c3, local.c4},
                            {local.d1, local.d2, local.d3, local.d4}};
    Transform t{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) t.m[i][j] += m[i][k] * l[k][j];
    return t;
  }
};

void collect(const aiScene& scene, const aiNode& node, const Transform& parent, const MeshImportConfig& config,
             Vec3 source_shift, TriangleMesh& out, ImportedFile& report) {
  const Transform global = parent.then(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    ++report.meshes;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Vec3 source = global.apply({p.x + source_shift.x, p.y + source_shift.y, p.z + source_shift.z});
      const Vec3 up = to_z_up(source, config.up);
      out.vertices.push_back({up.x * config.scale - config.offset_m.x, up.y * config.scale - config.offset_m.y,
                              up.z * config.scale - config.offset_m.z});
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        ++report.dropped_non_triangle;
        continue;
      }
      const std::array<std::uint32_t, 3> t{base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]};
      const Vec3 a = out.vertices[t[0]], b = out.vertices[t[1]], c = out.vertices[t[2]];
      const bool finite = std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z + c.x + c.y + c.z);
      if (!finite || !(doubled_area(a, b, c) > 1e-12)) {
        ++report.dropped_degenerate;
        continue;
      }
      out.triangles.push_back(t);
      ++report.triangles;
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], global, config, source_shift, out, report);
}

}  // namespace

Vec3 to_z_up(Vec3 v, UpAxis up) { return up == UpAxis::y ? Vec3{v.x, -v.z, v.y} : v; }

ImportedMesh import_meshes(const MeshImportConfig& config) {
  ImportedMesh result;
  if (config.sources.empty()) throw MeshImportError("(no file)", "no mesh sources given");
  for (const std::string& path : config.sources) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw MeshImportError(path, "no such file");
    if (std::filesystem::file_size(path, ec) == 0) throw MeshImportError(path, "the file is empty");

    Assimp::Importer importer;
    // Points and lines stay as they are so that they can be counted and dropped.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    const unsigned flags = aiProcess_Triangulate;
    const aiScene* scene = nullptr;
    Vec3 shift{};
    if (lower_extension(path) == ".obj") {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      const std::string shifted = recentred_obj(text.str(), shift);
      scene = importer.ReadFileFromMemory(shifted.data(), shifted.size(), flags, "obj");
    } else {
      scene = importer.ReadFile(path, flags);
    }
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
      throw MeshImportError(path, std::string("assimp cannot read it: ") + importer.GetErrorString());

    ImportedFile file;
    file.path = path;
    TriangleMesh mesh;
    Transform identity{};
    for (int i = 0; i < 4; ++i) identity.m[i][i] = 1.0;
    collect(*scene, *scene->mRootNode, identity, config, shift, mesh, file);
    if (file.triangles == 0) throw MeshImportError(path, "no triangles (after dropping " +
                                                             std::to_string(file.dropped_degenerate + file.dropped_non_triangle) +
                                                             " degenerate or non-triangle faces)");
    result.mesh.append(mesh);
    result.report.triangles += file.triangles;
    result.report.dropped_degenerate += file.dropped_degenerate;
    result.report.dropped_non_triangle += file.dropped_non_triangle;
    result.report.files.push_back(file);
  }
  result.report.bounds = result.mesh.bounds();
  return result;
}

}  // namespace hp
