#include "world_options.h"

#include <CLI/CLI.hpp>

#include <cmath>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/voxel_cache.h"

namespace hp {
namespace {

std::uint64_t bytes_of_gib(const char* option, double gib) {
  if (!(gib > 0.0) || !std::isfinite(gib) || gib > 1e6) throw InputError(option, "", "expected a positive size in GiB (at most 1e6)");
  return static_cast<std::uint64_t>(gib * (1 << 30));
}

}  // namespace

WorldBuildOptions WorldOptions::build() const {
  WorldBuildOptions b;
  b.cache_dir = cache_dir.value_or(default_voxel_cache_dir());
  b.max_memory_bytes = bytes_of_gib("--max-memory", max_memory_gib);
  if (tile_memory_gib != 0.0) b.tile_memory_bytes = std::max<std::uint64_t>(1, bytes_of_gib("--tile-memory", tile_memory_gib));
  return b;
}

void add_world_options(CLI::App& command, WorldOptions& options, const std::string& cache_help) {
  command.add_option("--cache-dir", options.cache_dir, cache_help);
  command
      .add_option("--max-memory", options.max_memory_gib,
                  "GiB: mesh worlds keep the whole process under this; what the world keeps whole is counted first, and its voxel tiles get the "
                  "rest (the least recently used evicted)")
      ->capture_default_str();
  command.add_option("--tile-memory", options.tile_memory_gib, "GiB: a smaller cap for the voxel tiles alone, within --max-memory (default: all it leaves)");
}

}  // namespace hp
