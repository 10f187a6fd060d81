#include "hangarplan/charging/soc_policy.h"

#include <stdexcept>

namespace hp {

void SocPolicy::validate() const {
  if (targets.size() != thresholds.size() + 1) throw std::invalid_argument("need one more target than thresholds");
  for (std::size_t k = 0; k < thresholds.size(); ++k)
    if (!(thresholds[k] > (k ? thresholds[k - 1] : 0.0)) || thresholds[k] > 1.0)
      throw std::invalid_argument("SOC thresholds must increase within (0, 1]");
  for (std::size_t k = 0; k < targets.size(); ++k)
    if (!(targets[k] > 0.0) || targets[k] > 1.0 || (k && targets[k] < targets[k - 1]))
      throw std::invalid_argument("SOC targets must not decrease and lie within (0, 1]");
}

double SocPolicy::target(double next_leg_fraction) const {
  if (kind == Kind::full) return 1.0;
  for (std::size_t k = 0; k < thresholds.size(); ++k)
    if (next_leg_fraction < thresholds[k]) return targets[k];
  return targets.back();
}

}  // namespace hp
