#include "hangarplan/planning/random_missions.h"

#include <cmath>
#include <stdexcept>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/errors.h"

namespace hp {

std::vector<MissionSpec> random_missions(const GridSpec& grid, const RandomMissionsSpec& spec, std::uint64_t seed) {
  const double span_m = std::hypot(grid.rows - 1, grid.cols - 1) * grid.cell_m;
  if (spec.min_distance_m > span_m)
    throw SettingError(Setting::mission_distance, "no two cells of the grid are " + std::to_string(spec.min_distance_m) + " m apart (the diagonal is " +
                                std::to_string(span_m) + " m)");
  Rng rng(mix64(seed ^ hash_name("random missions")));
  auto cell = [&] { return Cell{static_cast<int>(rng.below(grid.rows)), static_cast<int>(rng.below(grid.cols))}; };
  std::vector<MissionSpec> out;
  for (int k = 0; k < spec.count; ++k) {
    MissionSpec m;
    m.id = spec.id_prefix + std::to_string(k);
    Cell a, b;
    // Rejection: far pairs are a large share of all pairs unless min_distance_m is near the diagonal.
    int tries = 0;
    do {
      if (++tries > 100000) throw SettingError(Setting::mission_distance, "min_distance_m is so near the grid's diagonal that hardly a pair of cells is that far apart");
      a = cell();
      b = cell();
    } while (std::hypot(a.row - b.row, a.col - b.col) * grid.cell_m < spec.min_distance_m);
    m.start.cell = a;
    m.goal.cell = b;
    m.release_s = std::round(rng.uniform() * spec.release_window_s);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace hp
