#pragma once
// A charging strategy is a profile times a target-SOC policy. The paper's four:
// CC100 = CC x full, DCC = CC x dynamic, MCC100 = MCC x full, DMCC = MCC x dynamic.
// Others compose as "<profile>+<policy>", e.g. "mcc+full", "cc+dynamic".

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/charging/charge_profile.h"
#include "hangarplan/charging/soc_policy.h"

namespace hp {

struct ChargingStrategy {
  std::string name;
  ChargeProfile profile;
  SocPolicy policy;
};

// Known presets: "paper" (T_1C 7.78 min, fixed CV tail) and "physical" (T_1C 60 min, exponential tail).
bool is_charging_preset(const std::string& preset);
const std::vector<std::string>& paper_strategy_names();  // CC100, DCC, MCC100, DMCC

// The strategy for a name under a preset, with `dynamic` as the dynamic policy; nothing if unknown.
std::optional<ChargingStrategy> make_strategy(const std::string& name, const std::string& preset,
                                              const SocPolicy& dynamic = SocPolicy::dynamic());

}  // namespace hp
