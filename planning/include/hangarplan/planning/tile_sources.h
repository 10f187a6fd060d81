#pragma once
// What the jobs that build one tile each (`hangarplan tiles build`) read instead of the sources: each
// tile's triangles and their manifest (voxel_cache.h), written by `hangarplan tiles list` file by
// file, so that neither the list nor a job ever holds more of the model than one source file and
// one tile. The manifest is found by the sources' stamp (path, size, time) and the tile size.

#include <optional>

#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/planning/mesh_scene.h"

namespace hp {

// Imports the sources one at a time (import_meshes_by_file), checks the scene as load_mesh_scene
// does, and stores each tile's triangles (those SceneTiles gives it, in the same order) and then the
// manifest in the cache; nothing but the key's reading of the sources if the manifest there is this
// scene's already. Throws InputError as load_mesh_scene does, and at --cache-dir without a cache,
// OutputError if a tile's triangles cannot be written.
TileManifest list_tile_sources(const MeshWorldConfig& config, Diagnostics& diagnostics);

// The manifest `list_tile_sources` stored for the sources as they are now, if any; one there that
// does not read back (damaged, or edited: its content hash) is not used, with a warning.
std::optional<TileManifest> load_tile_manifest(const MeshWorldConfig& config, Diagnostics& diagnostics);

}  // namespace hp
