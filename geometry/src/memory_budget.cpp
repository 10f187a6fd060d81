#include "hangarplan/geometry/memory_budget.h"

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/text_format.h"

namespace hp {

MemoryBudget::MemoryBudget(std::uint64_t total_bytes) : total_(total_bytes) {
  count("the process itself (code, libraries, the planner's state)", kProcessBytes);
}

void MemoryBudget::count(const std::string& name, std::uint64_t bytes) { parts_.push_back({name, bytes}); }

void MemoryBudget::recount(const std::string& name, const std::string& new_name, std::uint64_t bytes) {
  for (MemoryPart& p : parts_)
    if (p.name == name) {
      p = {new_name, bytes};
      return;
    }
  count(new_name, bytes);
}

std::uint64_t MemoryBudget::whole_bytes() const {
  std::uint64_t sum = 0;
  for (const MemoryPart& p : parts_) sum += p.bytes;
  return sum;
}

std::uint64_t MemoryBudget::left_bytes() const {
  const std::uint64_t whole = whole_bytes();
  return whole < total_ ? total_ - whole : 0;
}

void MemoryBudget::count_transient(const std::string& name, std::uint64_t bytes) {
  const std::uint64_t peak = whole_bytes() + bytes;
  if (peak <= transient_peak_) return;
  transient_ = {name, bytes};
  transient_peak_ = peak;
}

std::uint64_t MemoryBudget::needed_bytes() const { return std::max(whole_bytes() + tile_room_, transient_peak_); }

void MemoryBudget::check() const {
  const std::uint64_t needed = needed_bytes();
  if (needed <= total_) return;
  std::string parts = memory_parts_text(parts_);
  if (tile_room_) parts += ", room for the tiles in use " + memory_size_text(tile_room_);
  if (transient_peak_) parts += "; and for a while " + transient_.name + " " + memory_size_text(transient_.bytes);
  // Rounded up to a tenth of a GiB, so that the figure given is enough.
  const double gib = std::ceil(static_cast<double>(needed) / (1 << 30) * 10.0) / 10.0;
  throw SettingError(Setting::memory_budget,
                     formatted("the budget of %s is less than what this world keeps in memory for the whole run: %s; give --max-memory %.1f (GiB) "
                               "or more, or plan a smaller area or at a coarser world.resolution_m",
                               memory_size_text(total_).c_str(), parts.c_str(), gib));
}

std::string memory_parts_text(const std::vector<MemoryPart>& parts) {
  std::string out;
  for (const MemoryPart& p : parts) out += (out.empty() ? "" : ", ") + p.name + " " + memory_size_text(p.bytes);
  return out;
}

std::string memory_size_text(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= static_cast<double>(1 << 30)) return formatted("%.2f GiB", b / (1 << 30));
  if (b >= static_cast<double>(1 << 20)) return formatted("%.1f MiB", b / (1 << 20));
  return formatted("%.0f kiB", std::ceil(b / 1024));
}

}  // namespace hp
