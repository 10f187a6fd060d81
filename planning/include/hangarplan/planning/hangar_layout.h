#pragma once
// The seeded hangar layout generator (DESIGN.md item 3): a roughly even set of sites about
// spacing_m apart (random-order dart throwing over the candidate sites, so every candidate ends up
// within spacing_m of a hangar), always holding the required sites (mission endpoints), then bridged
// until every hangar reaches every other through hops of at most charge_range_m.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/geometry/rng.h"
#include "hangarplan/geometry/vec.h"

namespace hp {

struct HangarLayoutResult {
  std::vector<std::size_t> sites;  // indices into the candidate list, required ones first
  std::string error;               // non-empty if the network could not be connected
};

HangarLayoutResult generate_hangar_layout(const std::vector<Vec2>& candidates,
                                          const std::vector<std::size_t>& required, double spacing_m,
                                          double charge_range_m, Rng& rng);

}  // namespace hp
