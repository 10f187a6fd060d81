#pragma once
// A charge profile: piecewise-constant C-rates over SOC regions, then a constant-voltage (CV) tail.
// The time to charge dSOC at rate r is T_1C / r * dSOC, where T_1C is the time for 100 % SOC at 1C.

#include <string>
#include <vector>

namespace hp {

struct ChargeStage {
  double soc_from = 0.0;
  double soc_to = 0.0;
  double c_rate = 1.0;  // multiples of 1C
};

struct CvTail {
  enum class Kind { fixed_time, exponential };
  Kind kind = Kind::fixed_time;
  double soc_from = 0.95;
  // fixed_time: the tail from soc_from to 1.0 takes time_s, spread evenly over its SOC range.
  double time_s = 0.0;
  // exponential: SOC(t) = 1 - (1 - soc_from) exp(-t / tau_s); "full" means within full_tolerance of 1.
  double tau_s = 0.0;
  double full_tolerance = 0.005;
};

class ChargeProfile {
 public:
  // Stages must be contiguous from SOC 0 up to the tail's soc_from, with positive rates; t_1c_s > 0.
  // Throws std::invalid_argument otherwise.
  ChargeProfile(std::string name, double t_1c_s, std::vector<ChargeStage> stages, CvTail tail);

  const std::string& name() const { return name_; }
  double t_1c_s() const { return t_1c_s_; }
  const std::vector<ChargeStage>& stages() const { return stages_; }
  const CvTail& tail() const { return tail_; }

  // Seconds to charge from soc_from to soc_to (0 if soc_to <= soc_from); both clamped to [0, 1].
  // Never decreasing in soc_to.
  double charge_time_s(double soc_from, double soc_to) const;

 private:
  double tail_time_to(double soc) const;  // from the tail's start to soc
  std::string name_;
  double t_1c_s_;
  std::vector<ChargeStage> stages_;
  CvTail tail_;
};

// The paper's profiles (DESIGN.md item 11), with T_1C = 7.78 min and an 11.65 min CV tail from 95 %.
ChargeProfile paper_mcc_profile();  // 2C to 15 %, 1C to 40 %, C/2 to 80 %, C/5 to 95 %
ChargeProfile paper_cc_profile();   // C/2 to 80 %, C/5 to 95 %
// The same current tables for a physical battery: T_1C = 60 min, exponential CV tail (tau 15 min).
ChargeProfile physical_mcc_profile();
ChargeProfile physical_cc_profile();

}  // namespace hp
