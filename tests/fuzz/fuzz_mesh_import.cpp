// libFuzzer target: the mesh import front-end (assimp behind it), for each format by the first byte.
#include "fuzz/fuzz_support.h"
#include "hangarplan/geometry/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* extensions[] = {".stl", ".obj", ".ply", ".glb", ".gltf", ".off"};
  const std::string path = hp::fuzz::write_input(data + 1, size - 1, extensions[data[0] % 6]);
  try {
    hp::MeshImportConfig config{{path}, 1.0, data[0] & 0x80 ? hp::UpAxis::y : hp::UpAxis::z, {}};
    config.timeout_s = 3.0;  // a hang is found as a time-out error, well inside libFuzzer's own limit
    hp::import_meshes(config);
  } catch (const hp::MeshImportError&) {
  }
  return 0;
}
