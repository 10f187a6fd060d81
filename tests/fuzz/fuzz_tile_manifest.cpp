// libFuzzer target: the tile manifest reader (voxel_cache.h), in memory; whatever it accepts must
// write back to the same text (it is read only in the form it is written) with a hash for each tile.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "hangarplan/geometry/voxel_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto m = hp::deserialize_manifest(text)) {
    if (hp::serialize(*m) != text) std::abort();
    if (m->tile_hashes.size() != m->tiles.size()) std::abort();
  }
  return 0;
}
