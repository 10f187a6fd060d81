#pragma once
// The legs of a LegLibrary as a file in the cache folder, beside the voxel tiles, so that a warm run
// plans no leg twice. A store is named by a key of the world (World::content_key) and of the planner
// settings that decide a leg (leg_settings_key); each leg in it by its layer and its two hangars' ids
// and positions. Doubles are kept as their bytes, so a leg read back is the leg planned, to the bit.
// Format (docs/FORMATS.md, "The leg store"): "hangarplan.legs/2", the key, the count, then per leg
// its layer, ids, positions, verdict, planner, iterations, what stopped it and its waypoints, and last
// a sum of the bytes before it (a stored verdict is taken as it is, so a damaged byte must show).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hangarplan/planning/leg_library.h"

namespace hp {

// Part of every store's key: raise it with any change to how a leg is planned or checked for the same
// settings (a planner's code, leg_waypoints, the exact fallback), so that no store of older legs is read.
inline constexpr int kLegPlanningVersion = 4;  // 2: IRRT's paths pulled tight (path_shortcut.h); 3: detours handed to the exact planner; 4: not the lattice planner's

std::string encode_legs(std::uint64_t key, const std::vector<StoredLeg>& legs);
// Nothing if the bytes are not a whole store of that key (damaged, cut short, another key or format).
std::optional<std::vector<StoredLeg>> decode_legs(std::string_view bytes, std::uint64_t key);
// <cache_dir>/<key as 16 hex digits>.legs
std::string leg_store_file(const std::string& cache_dir, std::uint64_t key);

}  // namespace hp
