#pragma once
// --max-memory: what a whole process may take. A mesh world counts first what it keeps whole for the
// whole run (the process itself, the triangles, the ground model, the layer rasters, the tiles'
// triangle lists and voxel indexes) and checks the sum before it makes any of the large parts; its
// resident tiles (octrees and CGAL trees, the least recently used evicted first) get what is left.
// When the whole parts alone, with room for the tiles in use, exceed the budget, check() says so
// (SettingError memory_budget), naming every part and the budget the run needs.
//
// Not safe to call from several threads at once.

#include <cstdint>
#include <string>
#include <vector>

namespace hp {

// What the process takes besides its world, at most: code and libraries, the scenario, and the
// planner's own state (legs, reservations, searches). Measured on the NYC mosaic: a process that has
// read its scenario and built nothing holds some 60 MB; 20 missions at 100 km2 plan with some 120 MB
// of legs and searches.
inline constexpr std::uint64_t kProcessBytes = std::uint64_t{256} << 20;

struct MemoryPart {
  std::string name;  // "the ground model (101.0 M columns of 1 m)"
  std::uint64_t bytes = 0;
};

class MemoryBudget {
 public:
  // total_bytes: the whole process's budget; the process itself (kProcessBytes) is counted at once.
  explicit MemoryBudget(std::uint64_t total_bytes);

  std::uint64_t total_bytes() const { return total_; }
  // A part kept whole.
  void count(const std::string& name, std::uint64_t bytes);
  // The part counted as `name` (an estimate) counted again as new_name, its bytes now known.
  void recount(const std::string& name, const std::string& new_name, std::uint64_t bytes);
  // A part held only for a while, beside the parts counted so far (and not those counted after).
  void count_transient(const std::string& name, std::uint64_t bytes);
  // The least the resident tiles need: the tiles in use at once.
  void set_tile_room(std::uint64_t bytes) { tile_room_ = bytes; }
  // What the run needs: the parts and the tiles' room, or the parts at a transient's time and it,
  // whichever is more.
  std::uint64_t needed_bytes() const;
  // Throws SettingError (memory_budget), naming every part and the budget needed, if that exceeds
  // the total.
  void check() const;

  std::uint64_t whole_bytes() const;
  // What the resident tiles may take: the total less the whole parts (0 if none is left).
  std::uint64_t left_bytes() const;
  const std::vector<MemoryPart>& parts() const { return parts_; }

 private:
  std::uint64_t total_;
  std::uint64_t tile_room_ = 0;
  std::vector<MemoryPart> parts_;
  MemoryPart transient_;              // the transient that needed the most
  std::uint64_t transient_peak_ = 0;  // the parts at its time and it
};

// Bytes as people read them: "1.50 GiB", "12.0 MiB".
std::string memory_size_text(std::uint64_t bytes);
// "the triangles (2400) 202 kiB, the ground model (...) 3.5 MiB".
std::string memory_parts_text(const std::vector<MemoryPart>& parts);

}  // namespace hp
