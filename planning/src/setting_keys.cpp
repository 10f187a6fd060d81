#include "hangarplan/planning/setting_keys.h"

namespace hp {

const char* setting_key(Setting setting) {
  switch (setting) {
    case Setting::voxel_resolution: return "world.resolution_m";
    case Setting::voxel_memory: return "world.resolution_m";  // or --max-memory, as the message says
    case Setting::scene_position: return "world.offset_m";
    case Setting::scene_content: return "world.sources";
    case Setting::tile_size: return "world.tile_m";
    case Setting::map_projection: return "world.crs";
    case Setting::building_counts: return "world.buildings";
    case Setting::grid_shape: return "world";
    case Setting::mission_distance: return "missions.random.min_distance_m";
    case Setting::mosaic_blocks: return "--data";  // hangarplan mosaic's blocks
    case Setting::memory_budget: return "--max-memory";
  }
  return "";
}

void throw_input_error(const std::string& file, const SettingError& e) { throw InputError(file, setting_key(e.setting()), e.what()); }

}  // namespace hp
