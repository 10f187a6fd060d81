#pragma once
// A charging strategy is a profile times a target-SOC policy. The paper's four:
// CC100 = CC x full, DCC = CC x dynamic, MCC100 = MCC x full, DMCC = MCC x dynamic.
// Others compose as "<profile>+<policy>", e.g. "mcc+full", "cc+dynamic". Names are parsed once, at
// the edge (scenario and command line), into a StrategyChoice.

#include <optional>
#include <string>
#include <vector>

#include "hangarplan/charging/charge_profile.h"
#include "hangarplan/charging/soc_policy.h"

namespace hp {

// "paper" (T_1C 7.78 min, fixed CV tail) and "physical" (T_1C 60 min, exponential tail).
enum class ChargingPreset { paper, physical };
std::optional<ChargingPreset> parse_charging_preset(const std::string& name);
const char* charging_preset_name(ChargingPreset preset);

enum class ProfileKind { cc, mcc };
enum class TargetPolicy { full, dynamic };

struct StrategyChoice {
  std::string name;  // as the user wrote it (plan.json repeats it)
  ProfileKind profile = ProfileKind::mcc;
  TargetPolicy policy = TargetPolicy::dynamic;
};

// CC100, DCC, MCC100, DMCC, or <cc|mcc>+<full|dynamic> in any case; nothing if unknown.
std::optional<StrategyChoice> parse_strategy(const std::string& name);
const std::vector<std::string>& paper_strategy_names();  // CC100, DCC, MCC100, DMCC

struct ChargingStrategy {
  std::string name;
  ChargeProfile profile;
  SocPolicy policy;
};

// The strategy under a preset, with `dynamic` as the dynamic policy.
ChargingStrategy make_strategy(const StrategyChoice& choice, ChargingPreset preset, const SocPolicy& dynamic = SocPolicy::dynamic());

}  // namespace hp
