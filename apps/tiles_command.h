#pragma once
// hangarplan tiles: a mesh scenario's voxel tiles as separate jobs, so that a batch system (xargs -P,
// GNU parallel, Slurm array jobs, Kubernetes Jobs) builds them in parallel into one cache folder that
// `plan` then loads. `list` prints one tile name per line and nothing else on standard output, after
// storing each tile's triangles and their manifest in the cache; a `build` job then reads the
// manifest and its own tile's triangles alone (the whole scene only if they are not there).

#include <optional>
#include <ostream>
#include <string>

#include "terminal_diagnostics.h"

namespace hp {

struct TilesOptions {
  std::string scenario;
  std::optional<std::string> cache_dir;  // default: default_voxel_cache_dir()
  std::string tile;                      // build: its name, as list prints it
};

int run_tiles_list(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out);
int run_tiles_build(const TilesOptions& options, TerminalDiagnostics& diagnostics, std::ostream& out);

}  // namespace hp
