#pragma once
// What every command that plans over a world takes besides its scenario: the cache folder and the
// memory budget (--cache-dir, --max-memory, --tile-memory), and their checks.

#include <optional>
#include <string>

#include "hangarplan/planning/pipeline.h"

namespace CLI {
class App;
}

namespace hp {

struct WorldOptions {
  std::optional<std::string> cache_dir;  // default: default_voxel_cache_dir()
  double max_memory_gib = static_cast<double>(kDefaultMemoryBytes) / (1 << 30);  // the whole process (memory_budget.h)
  double tile_memory_gib = 0.0;  // the resident tiles' own cap within it; 0: what the budget leaves them
  // Throws InputError naming the option on a size that is not a positive number of GiB.
  WorldBuildOptions build() const;
};

// --cache-dir (with its help), --max-memory and --tile-memory on a command.
void add_world_options(CLI::App& command, WorldOptions& options, const std::string& cache_help);

}  // namespace hp
