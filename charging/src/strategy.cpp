#include "hangarplan/charging/strategy.h"

#include <algorithm>
#include <cctype>

namespace hp {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::optional<ChargeProfile> profile_for(const std::string& profile, const std::string& preset) {
  const bool paper = preset == "paper";
  if (profile == "mcc") return paper ? paper_mcc_profile() : physical_mcc_profile();
  if (profile == "cc") return paper ? paper_cc_profile() : physical_cc_profile();
  return std::nullopt;
}

}  // namespace

bool is_charging_preset(const std::string& preset) { return preset == "paper" || preset == "physical"; }

const std::vector<std::string>& paper_strategy_names() {
  static const std::vector<std::string> names{"CC100", "DCC", "MCC100", "DMCC"};
  return names;
}

std::optional<ChargingStrategy> make_strategy(const std::string& name, const std::string& preset,
                                              const SocPolicy& dynamic) {
  if (!is_charging_preset(preset)) return std::nullopt;
  static const std::vector<std::pair<std::string, std::string>> paper{
      {"CC100", "cc+full"}, {"DCC", "cc+dynamic"}, {"MCC100", "mcc+full"}, {"DMCC", "mcc+dynamic"}};
  std::string composed = lower(name);
  for (const auto& [short_name, parts] : paper)
    if (name == short_name) composed = parts;
  const auto plus = composed.find('+');
  if (plus == std::string::npos) return std::nullopt;
  const std::string policy = composed.substr(plus + 1);
  auto profile = profile_for(composed.substr(0, plus), preset);
  if (!profile || (policy != "full" && policy != "dynamic")) return std::nullopt;
  return ChargingStrategy{name, *profile, policy == "full" ? SocPolicy::full() : dynamic};
}

}  // namespace hp
