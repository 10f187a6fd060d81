#pragma once
// Mesh import: several files into one triangle soup in the planning frame; CityJSON (.json, .jsonl,
// also zipped) by our own reader (cityjson.h), every other format by assimp. A source vertex v
// lands at to_z_up(v) * scale - offset_m, computed in double precision. OBJ text is recentred before
// assimp parses it (assimp stores float32, which at 447 000 m keeps only 3 cm), so OBJ coordinates
// keep their full precision; binary formats (STL, glTF) are float32 in the file already.

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/georef.h"
#include "hangarplan/geometry/triangle_mesh.h"

namespace hp {

enum class UpAxis { z, y };

struct MeshImportConfig {
  std::vector<std::string> sources;
  double scale = 1.0;  // source units to metres
  UpAxis up = UpAxis::z;
  Vec3 offset_m;       // subtracted after scaling: defines the planning frame
  std::optional<std::string> lod{};  // CityJSON: the level of detail (cityjson.h); none: each object's highest
  // The map projection the sources are in (map_projection.h); none: the one a CityJSON source
  // declares, when scale is 1, up z and offset_m zero; else the coordinates are taken as they are.
  std::optional<std::string> crs{};
  std::optional<GeoOrigin> origin{};  // of the planning frame, with a CRS; none: the middle of the model
  bool isolate = true;     // read each file in a child process (assimp can crash or hang on bad files)
  double timeout_s = 120.0;  // per file, when isolated
};

struct ImportedFile {
  std::string path;
  std::size_t meshes = 0;
  std::size_t triangles = 0;       // kept
  std::size_t dropped_degenerate = 0;
  std::size_t dropped_non_triangle = 0;  // points and lines
  std::size_t unused_vertices = 0;       // vertices no triangle uses (meshes sharing one buffer)
};

struct ImportReport {
  std::vector<ImportedFile> files;
  std::string crs;                  // the map projection the model was placed by ("" if none)
  std::optional<GeoOrigin> origin;  // with a CRS: the planning frame's origin
  Box3 bounds;
  std::size_t triangles = 0;
  std::size_t dropped_degenerate = 0;
  std::size_t dropped_non_triangle = 0;
};

struct ImportedMesh {
  TriangleMesh mesh;
  ImportReport report;
};

// Throws MeshImportError naming the file on a missing, unreadable or empty file, or a format that
// assimp cannot read.
// Progress (of the CityJSON reader, per file) goes to diagnostics.
ImportedMesh import_meshes(const MeshImportConfig& config, Diagnostics& diagnostics = silent_diagnostics());

// The same import one file at a time, for a model too large to hold (`hangarplan tiles list`): each
// file's triangles, in the planning frame, to visit in the order of the sources (the triangles
// import_meshes gives whole, file by file); the report of them all. A map projection whose origin is
// the middle of the model, or a CRS a CityJSON file may declare, costs a first pass over the files.
using FileVisitor = std::function<void(TriangleMesh& mesh, const ImportedFile& file)>;
ImportReport import_meshes_by_file(const MeshImportConfig& config, Diagnostics& diagnostics, const FileVisitor& visit);

// A compact binary form of an imported mesh and its report (the voxel cache keeps one beside the
// octree, so that a cached scene is not parsed again); deserialize returns nothing if it is damaged.
std::string serialize(const ImportedMesh& mesh);
std::optional<ImportedMesh> deserialize(const std::string& bytes);

// OBJ text with every "v x y z" line shifted by -centre (the middle of the file's own bounds, rounded
// to whole units, computed in double precision); other lines kept. The import does this before assimp
// parses an OBJ, so that its float32 keeps the coordinates' precision.
std::string recentred_obj_text(const std::string& text, Vec3& centre);

// to_z_up of DESIGN.md: a Y-up (x, y, z) becomes (x, -z, y); Z-up stays.
Vec3 to_z_up(Vec3 v, UpAxis up);

// A mesh file that cannot be read: an input error naming the file.
class MeshImportError : public InputError {
 public:
  MeshImportError(const std::string& file, const std::string& what) : InputError(file, "", what), file_(file) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace hp
