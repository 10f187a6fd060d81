#include "hangarplan/charging/strategy.h"

#include <algorithm>
#include <cctype>

namespace hp {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::optional<ChargingPreset> parse_charging_preset(const std::string& name) {
  if (name == "paper") return ChargingPreset::paper;
  if (name == "physical") return ChargingPreset::physical;
  return std::nullopt;
}

const char* charging_preset_name(ChargingPreset preset) { return preset == ChargingPreset::paper ? "paper" : "physical"; }

const std::vector<std::string>& paper_strategy_names() {
  static const std::vector<std::string> names{"CC100", "DCC", "MCC100", "DMCC"};
  return names;
}

std::optional<StrategyChoice> parse_strategy(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> paper{
      {"CC100", "cc+full"}, {"DCC", "cc+dynamic"}, {"MCC100", "mcc+full"}, {"DMCC", "mcc+dynamic"}};
  std::string composed = lower(name);
  for (const auto& [short_name, parts] : paper)
    if (name == short_name) composed = parts;
  const auto plus = composed.find('+');
  if (plus == std::string::npos) return std::nullopt;
  const std::string profile = composed.substr(0, plus);
  const std::string policy = composed.substr(plus + 1);
  if ((profile != "cc" && profile != "mcc") || (policy != "full" && policy != "dynamic")) return std::nullopt;
  return StrategyChoice{name, profile == "cc" ? ProfileKind::cc : ProfileKind::mcc,
                        policy == "full" ? TargetPolicy::full : TargetPolicy::dynamic};
}

ChargingStrategy make_strategy(const StrategyChoice& choice, ChargingPreset preset, const SocPolicy& dynamic) {
  const bool paper = preset == ChargingPreset::paper;
  ChargeProfile profile = choice.profile == ProfileKind::mcc ? (paper ? paper_mcc_profile() : physical_mcc_profile())
                                                             : (paper ? paper_cc_profile() : physical_cc_profile());
  return {choice.name, std::move(profile), choice.policy == TargetPolicy::full ? SocPolicy::full() : dynamic};
}

}  // namespace hp
