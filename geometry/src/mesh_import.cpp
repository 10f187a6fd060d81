#include "hangarplan/geometry/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "hangarplan/geometry/cityjson.h"
#include "hangarplan/geometry/map_projection.h"
#include "hangarplan/geometry/zip_archive.h"
#include "hangarplan/geometry/byte_codec.h"

namespace hp {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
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

// What a triangle is, as the format says it: OBJ's usemtl (else its group or object), a glTF node's
// name (else its mesh's: assimp names the primitives of a glTF mesh "name-0", "name-1"), an STL
// file's name; the file's name where the format says nothing.
std::string class_name(const aiScene& scene, const aiNode& node, const aiMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path), stem = std::filesystem::path(path).stem().string();
  if (ext == ".stl") return stem;
  if (ext == ".obj" && mesh.mMaterialIndex < scene.mNumMaterials) {
    aiString name;
    if (scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length > 0 &&
        std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME)
      return name.C_Str();
  }
  if (node.mName.length > 0 && &node != scene.mRootNode) return node.mName.C_Str();
  if (mesh.mName.length > 0) return mesh.mName.C_Str();
  return stem;
}

void collect(const aiScene& scene, const aiNode& node, const Transform& parent, const MeshImportConfig& config,
             Vec3 source_shift, const std::string& path, TriangleMesh& out, ImportedFile& report) {
  const Transform global = parent.then(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const std::uint16_t cls = out.class_index(class_name(scene, node, mesh, path));
    ++report.meshes;
    // Only the vertices that a kept triangle uses are transformed and kept: glTF files whose meshes
    // share one buffer hand every mesh all the scene's vertices (assimp copies them), and those must
    // not multiply here too.
    std::vector<std::uint32_t> index(mesh.mNumVertices, UINT32_MAX);
    auto vertex = [&](unsigned v) {
      if (index[v] == UINT32_MAX) {
        const aiVector3D& p = mesh.mVertices[v];
        const Vec3 source = global.apply({p.x + source_shift.x, p.y + source_shift.y, p.z + source_shift.z});
        const Vec3 up = to_z_up(source, config.up);
        index[v] = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back({up.x * config.scale - config.offset_m.x, up.y * config.scale - config.offset_m.y,
                                up.z * config.scale - config.offset_m.z});
      }
      return out.vertices[index[v]];
    };
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3 || face.mIndices[0] >= mesh.mNumVertices || face.mIndices[1] >= mesh.mNumVertices ||
          face.mIndices[2] >= mesh.mNumVertices) {
        ++report.dropped_non_triangle;
        continue;
      }
      const Vec3 a = vertex(face.mIndices[0]), b = vertex(face.mIndices[1]), c = vertex(face.mIndices[2]);
      const bool finite = std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z + c.x + c.y + c.z);
      if (!finite || !(doubled_area(a, b, c) > 1e-12)) {
        ++report.dropped_degenerate;
        continue;
      }
      out.add_triangle({index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]}, cls);
      ++report.triangles;
    }
    report.unused_vertices += mesh.mNumVertices - static_cast<std::size_t>(std::count_if(index.begin(), index.end(), [](std::uint32_t i) { return i != UINT32_MAX; }));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], global, config, source_shift, path, out, report);
}

// One file, in this process: assimp, then our own filtering in double precision.
std::pair<TriangleMesh, ImportedFile> import_file(const std::string& path, const MeshImportConfig& config) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  // Triangulate only: points and lines stay as they are, so that they can be counted and dropped.
  const unsigned flags = aiProcess_Triangulate;
  const aiScene* scene = nullptr;
  Vec3 shift{};
  if (lower_extension(path) == ".obj") {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string shifted = recentred_obj_text(text.str(), shift);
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
  collect(*scene, *scene->mRootNode, identity, config, shift, path, mesh, file);
  return {std::move(mesh), file};
}

// The child's answer on the pipe: an error message, or the mesh and the file's counts.
using bytes::get;
using bytes::put;

std::string encode(const TriangleMesh& mesh, const ImportedFile& f) {
  std::string out(1, 'M');
  for (std::uint64_t v : {std::uint64_t{f.meshes}, std::uint64_t{f.triangles}, std::uint64_t{f.dropped_degenerate},
                          std::uint64_t{f.dropped_non_triangle}, std::uint64_t{f.unused_vertices}, std::uint64_t{mesh.vertices.size()},
                          std::uint64_t{mesh.triangles.size()}, std::uint64_t{mesh.class_names.size()}})
    put(out, v);
  for (const Vec3& v : mesh.vertices) put(out, v);
  for (const auto& t : mesh.triangles) put(out, t);
  for (const std::string& name : mesh.class_names) {
    put(out, std::uint64_t{name.size()});
    out += name;
  }
  if (!mesh.class_names.empty())
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) put(out, mesh.triangle_class.empty() ? std::uint16_t{0} : mesh.triangle_class[k]);
  return out;
}

// Reads the record at `at` (moved past it); false if it is damaged.
bool decode(const std::string& in, std::size_t& at, TriangleMesh& mesh, ImportedFile& f) {
  if (at >= in.size() || in[at] != 'M') return false;
  ++at;
  std::uint64_t n[8];
  for (auto& x : n)
    if (!get(in, at, x)) return false;
  f.meshes = n[0];
  f.triangles = n[1];
  f.dropped_degenerate = n[2];
  f.dropped_non_triangle = n[3];
  f.unused_vertices = n[4];
  if (n[5] > in.size() || n[6] > in.size() || n[7] > 65535 || in.size() < at + n[5] * sizeof(Vec3) + n[6] * sizeof(std::array<std::uint32_t, 3>))
    return false;
  mesh.vertices.resize(n[5]);
  mesh.triangles.resize(n[6]);
  for (auto& v : mesh.vertices) get(in, at, v);
  for (auto& t : mesh.triangles) get(in, at, t);
  for (std::uint64_t k = 0; k < n[7]; ++k) {
    std::uint64_t length = 0;
    if (!get(in, at, length) || length > in.size() - at) return false;
    mesh.class_names.push_back(in.substr(at, length));
    at += length;
  }
  if (n[7] > 0) {
    mesh.triangle_class.resize(n[6]);
    for (auto& c : mesh.triangle_class)
      if (!get(in, at, c) || c >= n[7]) return false;
  }
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t)
      if (i >= mesh.vertices.size()) return false;
  return true;
}

// assimp crashes and hangs on some malformed files (fuzzing found both in 5.2.5), so each file is
// read in a child process: a crash or a time-out becomes an error naming the file, never ours.
std::pair<TriangleMesh, ImportedFile> import_file_isolated(const std::string& path, const MeshImportConfig& config) {
  int fds[2];
  if (::pipe(fds) != 0) return import_file(path, config);
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return import_file(path, config);
  }
  if (child == 0) {
    ::close(fds[0]);
    std::string answer;
    try {
      auto [mesh, file] = import_file(path, config);
      answer = encode(mesh, file);
    } catch (const MeshImportError& e) {
      answer = std::string("E") + e.what();
    } catch (const std::exception& e) {
      answer = std::string("E") + path + ": " + e.what();
    }
    for (std::size_t at = 0; at < answer.size();) {
      const ssize_t n = ::write(fds[1], answer.data() + at, answer.size() - at);
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string answer;
  char buffer[1 << 16];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(config.timeout_s);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000))) <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (timed_out) throw MeshImportError(path, "assimp did not finish reading it within " + std::to_string(static_cast<int>(config.timeout_s)) + " s");
  if (WIFSIGNALED(status)) throw MeshImportError(path, "assimp crashed reading it (signal " + std::to_string(WTERMSIG(status)) + "): the file is malformed");
  if (!answer.empty() && answer[0] == 'E') throw MeshImportError(path, answer.substr(1 + path.size() + 2));
  TriangleMesh mesh;
  ImportedFile file;
  std::size_t at = 0;
  if (!decode(answer, at, mesh, file) || at != answer.size())
    throw MeshImportError(path, "the import of this file ended without a result (exit status " + std::to_string(WEXITSTATUS(status)) + ")");
  file.path = path;
  return {std::move(mesh), file};
}

// A CityJSON file's text, from inside its .zip if it is zipped.
std::string cityjson_text(const std::string& path) {
  if (lower_extension(path) == ".zip") return read_single_zip_entry(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// CityJSON by our own reader, in this process (it is ours, fuzzed in memory, and does not crash).
// declared: the CRS the file names in metadata.referenceSystem ("" if none).
std::pair<TriangleMesh, ImportedFile> import_cityjson(const std::string& path, const MeshImportConfig& config, Diagnostics& diagnostics,
                                                      std::string& declared) {
  const std::string text = cityjson_text(path);
  CityJsonOptions options;
  options.lod = config.lod;
  const std::string stage = "reading " + std::filesystem::path(path).filename().string();
  options.progress = [&](double fraction) { diagnostics.progress(stage, fraction); };
  CityJsonModel model = read_cityjson(text, path, options);
  declared = model.reference_system;
  ImportedFile file;
  file.path = path;
  file.meshes = model.objects;
  file.triangles = model.mesh.triangles.size();
  file.dropped_degenerate = model.degenerate_polygons;
  for (Vec3& v : model.mesh.vertices) {
    const Vec3 up = to_z_up(v, config.up);
    v = {up.x * config.scale - config.offset_m.x, up.y * config.scale - config.offset_m.y, up.z * config.scale - config.offset_m.z};
  }
  return {std::move(model.mesh), file};
}

}  // namespace

// OBJ text with every "v x y z" shifted by -centre (computed in double from the file's own bounds).
// Returns the shifted text and the centre; non-vertex lines are kept as they are.
std::string recentred_obj_text(const std::string& text, Vec3& centre) {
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

Vec3 to_z_up(Vec3 v, UpAxis up) { return up == UpAxis::y ? Vec3{v.x, -v.z, v.y} : v; }

namespace {

// One source as its format and the transform give it (before a map projection places it); declared:
// the CRS a CityJSON file names ("" if none). Throws MeshImportError naming the file.
struct SourceTriangles {
  TriangleMesh mesh;
  ImportedFile file;
  std::string declared;
};

SourceTriangles read_source(const std::string& path, const MeshImportConfig& config, Diagnostics& diagnostics) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshImportError(path, "no such file");
  if (std::filesystem::file_size(path, ec) == 0) throw MeshImportError(path, "the file is empty");
  SourceTriangles s;
  std::tie(s.mesh, s.file) = is_cityjson_name(path) ? import_cityjson(path, config, diagnostics, s.declared)
                             : config.isolate        ? import_file_isolated(path, config)
                                                     : import_file(path, config);
  if (s.file.triangles == 0)
    throw MeshImportError(path, "no triangles (after dropping " + std::to_string(s.file.dropped_degenerate + s.file.dropped_non_triangle) +
                                    " degenerate or non-triangle faces)");
  return s;
}

void count(ImportReport& report, const ImportedFile& file) {
  report.triangles += file.triangles;
  report.dropped_degenerate += file.dropped_degenerate;
  report.dropped_non_triangle += file.dropped_non_triangle;
  report.files.push_back(file);
}

// A CRS a CityJSON source names places the model only if the sources are taken as they are.
bool takes_declared_crs(const MeshImportConfig& config) {
  return !config.crs && config.scale == 1.0 && config.up == UpAxis::z && config.offset_m == Vec3{};
}

// The map projection the model is placed by: world.crs, else the first one a CityJSON source names.
std::optional<std::string> placing_crs(const MeshImportConfig& config, const std::optional<std::string>& declared) {
  return takes_declared_crs(config) ? declared : config.crs;
}

// A model in a map projection, into the local frame at its origin.
class Placement {
 public:
  // bounds_in_crs: of the whole model, for the middle of it when the config gives no origin.
  Placement(const MeshImportConfig& config, const std::string& crs, const std::function<Box3()>& bounds_in_crs) : source_(config.sources.front()) {
    guarded([&] {
      projection_.emplace(crs);
      origin_ = config.origin ? *config.origin : centre_origin(bounds_in_crs(), *projection_);
      crs_ = normalized_crs(crs);
    });
  }
  void place(TriangleMesh& mesh) const {
    guarded([&] { to_planning_frame(mesh, *projection_, origin_); });
  }
  void report(ImportReport& report) const {
    report.crs = crs_;
    report.origin = origin_;
  }

 private:
  template <class F>
  void guarded(F&& f) const {
    try {
      f();
    } catch (const SettingError& e) {  // Setting::map_projection: the only one a projection throws
      throw MeshImportError(source_, std::string("world.crs: ") + e.what());
    }
  }
  std::string source_, crs_;
  std::optional<MapProjection> projection_;
  GeoOrigin origin_;
};

}  // namespace

ImportedMesh import_meshes(const MeshImportConfig& config, Diagnostics& diagnostics) {
  ImportedMesh result;
  std::optional<std::string> declared;  // the first CRS a CityJSON source names
  if (config.sources.empty()) throw MeshImportError("(no file)", "no mesh sources given");
  for (const std::string& path : config.sources) {
    SourceTriangles s = read_source(path, config, diagnostics);
    if (!declared && !s.declared.empty()) declared = s.declared;
    result.mesh.append(s.mesh);
    count(result.report, s.file);
  }
  if (const auto crs = placing_crs(config, declared)) {
    const Placement placement(config, *crs, [&] { return result.mesh.bounds(); });
    placement.place(result.mesh);
    placement.report(result.report);
  }
  result.report.bounds = result.mesh.bounds();
  return result;
}

ImportReport import_meshes_by_file(const MeshImportConfig& config, Diagnostics& diagnostics, const FileVisitor& visit) {
  if (config.sources.empty()) throw MeshImportError("(no file)", "no mesh sources given");
  // Which CRS places the model, and the middle of it, may need every file first.
  std::optional<std::string> declared;
  Box3 in_crs;
  const bool may_declare =
      takes_declared_crs(config) && std::any_of(config.sources.begin(), config.sources.end(), [](const std::string& p) { return is_cityjson_name(p); });
  if (may_declare || (config.crs && !config.origin))
    for (const std::string& path : config.sources) {
      const SourceTriangles s = read_source(path, config, diagnostics);
      if (!declared && !s.declared.empty()) declared = s.declared;
      in_crs.merge(s.mesh.bounds());
    }
  std::optional<Placement> placement;
  if (const auto crs = placing_crs(config, declared)) placement.emplace(config, *crs, [&] { return in_crs; });
  ImportReport report;
  if (placement) placement->report(report);
  for (const std::string& path : config.sources) {
    SourceTriangles s = read_source(path, config, diagnostics);
    if (placement) placement->place(s.mesh);
    count(report, s.file);
    report.bounds.merge(s.mesh.bounds());
    visit(s.mesh, s.file);
  }
  return report;
}

std::string serialize(const ImportedMesh& m) {
  std::string out = "hangarplan-mesh/4";
  put(out, std::uint64_t{m.report.crs.size()});
  out += m.report.crs;
  const GeoOrigin o = m.report.origin.value_or(GeoOrigin{});
  put(out, std::uint8_t{m.report.origin.has_value()});
  put(out, o.lat);
  put(out, o.lon);
  put(out, o.alt_m);
  put(out, std::uint8_t{o.alt_known});
  put(out, std::uint64_t{m.report.files.size()});
  for (const ImportedFile& f : m.report.files) {
    put(out, std::uint64_t{f.path.size()});
    out += f.path;
    out += encode(TriangleMesh{}, f);
  }
  out += encode(m.mesh, ImportedFile{});
  return out;
}

std::optional<ImportedMesh> deserialize(const std::string& bytes) {
  const std::string magic = "hangarplan-mesh/4";
  if (bytes.compare(0, magic.size(), magic) != 0) return std::nullopt;
  std::size_t at = magic.size();
  ImportedMesh m;
  std::uint64_t crs_length = 0;
  if (!get(bytes, at, crs_length) || crs_length > 4096 || at + crs_length > bytes.size()) return std::nullopt;
  m.report.crs = bytes.substr(at, crs_length);
  at += crs_length;
  std::uint8_t has_origin = 0;
  GeoOrigin o;
  std::uint8_t alt_known = 1;
  if (!get(bytes, at, has_origin) || !get(bytes, at, o.lat) || !get(bytes, at, o.lon) || !get(bytes, at, o.alt_m) || !get(bytes, at, alt_known))
    return std::nullopt;
  o.alt_known = alt_known != 0;
  if (has_origin) m.report.origin = o;
  std::uint64_t files = 0;
  if (!get(bytes, at, files) || files > 100000) return std::nullopt;
  for (std::uint64_t k = 0; k < files; ++k) {
    std::uint64_t length = 0;
    if (!get(bytes, at, length) || length > bytes.size() - at) return std::nullopt;
    ImportedFile f;
    TriangleMesh none;
    const std::string path = bytes.substr(at, length);
    at += length;
    if (!decode(bytes, at, none, f)) return std::nullopt;
    f.path = path;
    m.report.files.push_back(f);
    m.report.triangles += f.triangles;
    m.report.dropped_degenerate += f.dropped_degenerate;
    m.report.dropped_non_triangle += f.dropped_non_triangle;
  }
  ImportedFile ignored;
  if (!decode(bytes, at, m.mesh, ignored) || at != bytes.size()) return std::nullopt;
  m.report.bounds = m.mesh.bounds();
  return m;
}

}  // namespace hp
