#include "hangarplan/charging/charge_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hp {
namespace {

constexpr double kPaperT1cS = 7.78 * 60.0;
constexpr double kPaperCvS = 11.65 * 60.0;
constexpr double kPhysicalT1cS = 60.0 * 60.0;
constexpr double kPhysicalTauS = 15.0 * 60.0;

std::vector<ChargeStage> mcc_stages() { return {{0.0, 0.15, 2.0}, {0.15, 0.40, 1.0}, {0.40, 0.80, 0.5}, {0.80, 0.95, 0.2}}; }
std::vector<ChargeStage> cc_stages() { return {{0.0, 0.80, 0.5}, {0.80, 0.95, 0.2}}; }

CvTail fixed_tail() { return {CvTail::Kind::fixed_time, 0.95, kPaperCvS, 0.0, 0.005}; }
CvTail exponential_tail() { return {CvTail::Kind::exponential, 0.95, 0.0, kPhysicalTauS, 0.005}; }

}  // namespace

ChargeProfile::ChargeProfile(std::string name, double t_1c_s, std::vector<ChargeStage> stages, CvTail tail)
    : name_(std::move(name)), t_1c_s_(t_1c_s), stages_(std::move(stages)), tail_(tail) {
  if (!(t_1c_s > 0.0) || !std::isfinite(t_1c_s)) throw std::invalid_argument("T_1C must be positive");
  double soc = 0.0;
  for (const ChargeStage& s : stages_) {
    if (s.soc_from != soc || !(s.soc_to > s.soc_from) || !(s.c_rate > 0.0) || !std::isfinite(s.c_rate))
      throw std::invalid_argument("charge stages must run contiguously from SOC 0 with positive rates");
    soc = s.soc_to;
  }
  if (soc != tail_.soc_from || !(tail_.soc_from > 0.0) || !(tail_.soc_from <= 1.0))
    throw std::invalid_argument("the CV tail must start where the last stage ends, in (0, 1]");
  const bool tail_ok = tail_.kind == CvTail::Kind::fixed_time
                           ? tail_.time_s >= 0.0 && std::isfinite(tail_.time_s)
                           : tail_.tau_s > 0.0 && std::isfinite(tail_.tau_s) && tail_.full_tolerance > 0.0 &&
                                 tail_.full_tolerance < 1.0 - tail_.soc_from;
  if (!tail_ok) throw std::invalid_argument("invalid CV tail parameters");
}

double ChargeProfile::tail_time_to(double soc) const {
  const double from = tail_.soc_from;
  if (soc <= from) return 0.0;
  if (tail_.kind == CvTail::Kind::fixed_time) return from >= 1.0 ? 0.0 : tail_.time_s * (soc - from) / (1.0 - from);
  const double target = std::min(soc, 1.0 - tail_.full_tolerance);
  return tail_.tau_s * std::log((1.0 - from) / (1.0 - target));
}

double ChargeProfile::charge_time_s(double soc_from, double soc_to) const {
  soc_from = std::clamp(soc_from, 0.0, 1.0);
  soc_to = std::clamp(soc_to, 0.0, 1.0);
  if (soc_to <= soc_from) return 0.0;
  double t = 0.0;
  for (const ChargeStage& s : stages_) {
    const double lo = std::max(soc_from, s.soc_from);
    const double hi = std::min(soc_to, s.soc_to);
    if (hi > lo) t += t_1c_s_ / s.c_rate * (hi - lo);
  }
  return t + tail_time_to(soc_to) - tail_time_to(soc_from);
}

ChargeProfile paper_mcc_profile() { return {"MCC", kPaperT1cS, mcc_stages(), fixed_tail()}; }
ChargeProfile paper_cc_profile() { return {"CC", kPaperT1cS, cc_stages(), fixed_tail()}; }
ChargeProfile physical_mcc_profile() { return {"MCC", kPhysicalT1cS, mcc_stages(), exponential_tail()}; }
ChargeProfile physical_cc_profile() { return {"CC", kPhysicalT1cS, cc_stages(), exponential_tail()}; }

}  // namespace hp
