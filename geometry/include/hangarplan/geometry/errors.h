#pragma once
// The errors of every library, by kind; only apps/ maps them to exit codes (README: "Errors").
//   InputError       something read from outside is wrong: names the file and, where there is one,
//                    the key path or line, so that a user can find it;
//   InfeasibleError  the input is well-formed but asks for what cannot be done (no hangar chain);
//   OutputError      a result cannot be written (a full disk, a missing folder), not the input's fault.
//   SettingError     inside the libraries: a setting they were given that they cannot work with,
//                    named by what it is to them (Setting); the edge that knows where the user wrote
//                    it turns it into an InputError with that key path (planning/setting_keys.h).
// Anything else that escapes (std::logic_error, std::bad_alloc, ...) is an internal error.

#include <stdexcept>
#include <string>

namespace hp {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& where, const std::string& what)
      : std::runtime_error(file + (where.empty() ? "" : ": " + where) + ": " + what) {}
};

class InfeasibleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a library was given, by what it is to the library (not by where a user wrote it).
enum class Setting {
  voxel_resolution,  // the voxels' side
  voxel_memory,      // a voxel grid over the memory limit at that resolution
  scene_position,    // a scene too far from the frame's origin for the octree's keys
  scene_content,     // a scene with nothing to voxelize
  tile_size,         // the side of a voxel tile
  map_projection,    // a CRS PROJ cannot use for a mesh
  building_counts,   // generated buildings that do not fit the grid
  grid_shape,        // a grid's rows, columns, cell side and heights
  mission_distance,  // random missions' least distance
  mosaic_blocks,     // blocks too wide for a mosaic's cells
  memory_budget,     // a memory budget below what a world keeps whole
};
inline constexpr int kSettingCount = static_cast<int>(Setting::memory_budget) + 1;

class SettingError : public std::invalid_argument {
 public:
  SettingError(Setting setting, const std::string& what) : std::invalid_argument(what), setting_(setting) {}
  Setting setting() const { return setting_; }

 private:
  Setting setting_;
};

class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& what) : std::runtime_error(path + ": " + what) {}
};

}  // namespace hp
