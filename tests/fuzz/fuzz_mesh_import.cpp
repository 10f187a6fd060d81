// libFuzzer target: our own code of the mesh import and the voxel cache, in this process at thousands
// of inputs a second: the cache form of an imported mesh (deserialize: the voxel cache reads it back
// from disk; whatever it accepts must be a consistent mesh whose cache form reads back to itself), a
// tile's voxel index entry (deserialize_index: the same, and its queries must stay in bounds), the
// tile names `hangarplan tiles build --tile` takes, the tile manifest those jobs read
// (deserialize_manifest: what it accepts reads back to itself), the leg store beside them
// (decode_legs: the same), and the OBJ text recentring done before assimp parses an OBJ. The first
// byte chooses (0 OBJ text, 1 mesh, 2 index, 3 tile name, 4 manifest, 5 leg store). assimp itself runs in a child
// process per file (mesh_import.h: it crashes and hangs on some malformed files, which is assimp's to
// fix, not ours); fuzzing it through that fork would fuzz the fork.
#include <cstdlib>
#include <cstring>
#include <string>

#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/tile_grid.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/leg_store.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int mode = data[0] % 6;
  if (mode == 5) {
    // The key a store names itself by follows the 17 bytes of its format name. The input is a store
    // without its sum (FNV-1a of the bytes before it), which is made good here so that what follows
    // the sum's test is fuzzed; the input as it is tests the sum.
    std::uint64_t key = 0;
    if (bytes.size() >= 25) std::memcpy(&key, bytes.data() + 17, sizeof key);
    const std::uint64_t sum = hp::hash_name(bytes);
    const std::string summed = bytes + std::string(reinterpret_cast<const char*>(&sum), sizeof sum);
    for (const std::string* store : {&summed, &bytes}) {
      const auto legs = hp::decode_legs(*store, key);
      if (legs && hp::encode_legs(key, *legs) != *store) std::abort();
    }
  } else if (mode == 2) {
    const auto entry = hp::deserialize_index(bytes);
    if (!entry) return 0;
    if (hp::serialize(*entry) != bytes) std::abort();
    // Queries anywhere near the keys' range read only the index's own columns (ASan watches).
    for (double x : {-40000.0, -1.0, 0.0, 0.5, 3.0, 40000.0})
      for (double z : {-1.0, 0.0, 2.0, 9.5}) {
        entry->columns.occupied_at({x, 0.5, z});
        entry->columns.any_occupied({x - 2.0, -3.0, z}, {x + 2.0, 3.0, z + 1.0});
      }
    std::size_t columns = 0;
    entry->columns.for_each_column_meeting(0.0, 10.0, [&](hp::Vec2, hp::Vec2) { ++columns; });
  } else if (mode == 4) {
    const auto manifest = hp::deserialize_manifest(bytes);
    if (!manifest) return 0;
    if (hp::serialize(*manifest) != bytes) std::abort();
    if (!manifest->tiles.empty() && !manifest->has(manifest->tiles.back())) std::abort();
  } else if (mode == 3) {
    const auto id = hp::parse_tile_name(bytes);
    if (id && hp::tile_name(*id) != bytes) std::abort();
  } else if (mode == 1) {
    const auto mesh = hp::deserialize(bytes);
    if (!mesh) return 0;
    for (const auto& t : mesh->mesh.triangles)
      for (std::uint32_t i : t)
        if (i >= mesh->mesh.vertices.size()) std::abort();
    if (!mesh->mesh.triangle_class.empty() && mesh->mesh.triangle_class.size() != mesh->mesh.triangles.size()) std::abort();
    for (std::uint16_t c : mesh->mesh.triangle_class)
      if (c >= mesh->mesh.class_names.size()) std::abort();
    const std::string again = hp::serialize(*mesh);
    const auto back = hp::deserialize(again);
    if (!back || hp::serialize(*back) != again) std::abort();
  } else {
    hp::Vec3 centre;
    hp::recentred_obj_text(bytes, centre);
  }
  return 0;
}
