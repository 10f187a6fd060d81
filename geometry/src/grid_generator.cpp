#include "hangarplan/geometry/grid_generator.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "hangarplan/geometry/errors.h"

namespace hp {

std::vector<int> generate_building_heights(int rows, int cols, const std::map<int, int>& counts,
                                           const std::vector<Cell>& reserved, Rng& rng) {
  std::vector<int> heights(static_cast<std::size_t>(rows) * cols, 0);
  std::vector<std::uint8_t> is_reserved(heights.size(), 0);
  for (Cell c : reserved)
    if (c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols)
      is_reserved[static_cast<std::size_t>(c.row) * cols + c.col] = 1;

  std::vector<std::size_t> free_cells;
  for (std::size_t i = 0; i < heights.size(); ++i)
    if (!is_reserved[i]) free_cells.push_back(i);

  std::size_t wanted = 0;
  for (auto [height, n] : counts) wanted += static_cast<std::size_t>(n);
  if (wanted > free_cells.size())
    throw SettingError(Setting::building_counts, "building counts need " + std::to_string(wanted) + " cells but only " +
                                std::to_string(free_cells.size()) + " are free of hangars");

  // Partial Fisher-Yates: the first `wanted` entries become a uniform random sample, in random order.
  for (std::size_t i = 0; i < wanted; ++i) {
    const std::size_t j = i + rng.below(free_cells.size() - i);
    std::swap(free_cells[i], free_cells[j]);
  }
  std::size_t next = 0;
  for (auto [height, n] : counts)
    for (int k = 0; k < n; ++k) heights[free_cells[next++]] = height;
  return heights;
}

}  // namespace hp
