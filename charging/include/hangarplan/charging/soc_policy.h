#pragma once
// Target-SOC policies: how full to charge before the next leg.

#include <vector>

namespace hp {

struct SocPolicy {
  enum class Kind { full, dynamic };
  Kind kind = Kind::dynamic;
  // dynamic: target[k] applies while d_next / d_max < thresholds[k]; the last target above them all.
  // The paper: 0.80 below 0.70, 0.95 below 0.90, 1.00 from 0.90.
  std::vector<double> thresholds{0.70, 0.90};
  std::vector<double> targets{0.80, 0.95, 1.00};

  static SocPolicy full() { return {Kind::full, {}, {1.0}}; }
  static SocPolicy dynamic() { return {}; }

  // Throws std::invalid_argument unless thresholds increase within (0, 1], targets do not decrease
  // within (0, 1], and there is one more target than thresholds.
  void validate() const;
  double target(double next_leg_fraction) const;  // d_next / d_max
};

}  // namespace hp
