#include <catch2/catch.hpp>

#include <map>

#include "hangarplan/charging/strategy.h"
#include "hangarplan/charging/strategy_comparison.h"
#include "hangarplan/charging/timeline.h"
#include "hangarplan/geometry/rng.h"

using namespace hp;

namespace {

const std::vector<double> kTable6Legs{9100, 18910, 18110, 18910, 20020, 10900, 17230, 18110, 14140, 12820};
// Table 6, minutes, rows 2..10 (row 1 is the first leg: no charge before it); columns
// CC100, DCC, MCC100, DMCC. The CC100 cell of the last row (23.1) is the paper's typo (DESIGN.md 11).
const double kTable6[9][4] = {{20.3, 8.6, 20.3, 8.6},   {26.6, 15.8, 25.2, 13.9}, {26.1, 15.3, 24.9, 13.6},
                              {26.7, 15.7, 25.2, 13.9}, {27.4, 10.7, 25.6, 8.3},  {21.5, 12.9, 21.5, 12.5},
                              {25.6, 14.7, 24.7, 13.4}, {26.2, 9.4, 24.9, 7.8},   {23.1, 9.2, 23.6, 7.7}};
const double kTable6Totals[4] = {223.5, 112.3, 215.9, 99.7};
const int kTable6Targets[9] = {95, 95, 95, 95, 80, 95, 95, 80, 80};

ChargingStrategy strategy(const std::string& name, ChargingPreset preset = ChargingPreset::paper) {
  return make_strategy(*parse_strategy(name), preset);
}

}  // namespace

TEST_CASE("Table 6: every charge time of the four strategies within 0.1 min of the paper", "[charging][paper]") {
  const EnergyModel energy;  // d_max 24 km
  const auto& names = paper_strategy_names();
  for (std::size_t s = 0; s < names.size(); ++s) {
    const Schedule schedule = schedule_mission(kTable6Legs, 0.0, energy, strategy(names[s]));
    REQUIRE(schedule.feasible());
    REQUIRE(schedule.stops.size() == 9);
    for (std::size_t row = 0; row < 9; ++row) {
      INFO(names[s] << " row " << row + 2);
      const double minutes = schedule.stops[row].charge_s / 60.0;
      if (names[s] == "CC100" && row == 8) {
        CHECK(minutes == Approx(23.54).margin(0.05));  // the model; the paper's 23.1 is a typo
        continue;
      }
      CHECK(minutes == Approx(kTable6[row][s]).margin(0.1));
    }
    CHECK(schedule.charge_s / 60.0 == Approx(kTable6Totals[s]).margin(0.5));
  }
  const Schedule dmcc = schedule_mission(kTable6Legs, 0.0, energy, strategy("DMCC"));
  for (std::size_t row = 0; row < 9; ++row) CHECK(dmcc.stops[row].soc_target * 100 == Approx(kTable6Targets[row]));
}

TEST_CASE("Table 6: DMCC's reductions against the baselines", "[charging][paper]") {
  const auto c = compare_strategies(kTable6Legs, EnergyModel{}, ChargingPreset::paper, SocPolicy::dynamic());
  CHECK(c.reduction("CC100") == Approx(-55.0).margin(1.0));
  CHECK(c.reduction("DCC") == Approx(-11.0).margin(1.0));
  CHECK(c.reduction("MCC100") == Approx(-54.0).margin(1.0));
}

TEST_CASE("the MCC profile integrates its stage rates", "[charging]") {
  const ChargeProfile mcc = paper_mcc_profile();
  const double t1c = 7.78 * 60;
  CHECK(mcc.charge_time_s(0.0, 0.15) == Approx(0.15 * t1c / 2));
  CHECK(mcc.charge_time_s(0.15, 0.40) == Approx(0.25 * t1c));
  CHECK(mcc.charge_time_s(0.40, 0.80) == Approx(0.40 * t1c * 2));
  CHECK(mcc.charge_time_s(0.80, 0.95) == Approx(0.15 * t1c * 5));
  CHECK(mcc.charge_time_s(0.95, 1.00) == Approx(11.65 * 60));
  CHECK(mcc.charge_time_s(0.50, 0.50) == 0.0);
  CHECK(mcc.charge_time_s(0.90, 0.50) == 0.0);
  // The exponential tail of the physical preset: tau ln((1 - 0.95) / (1 - s)), capped at 99.5 %.
  const ChargeProfile phys = physical_mcc_profile();
  CHECK(phys.charge_time_s(0.95, 0.99) == Approx(15 * 60 * std::log(0.05 / 0.01)));
  CHECK(phys.charge_time_s(0.95, 1.0) == Approx(15 * 60 * std::log(0.05 / 0.005)));
  CHECK(phys.t_1c_s() == 3600.0);
}

TEST_CASE("profiles reject stage tables that do not cover the SOC range", "[charging]") {
  CvTail tail;
  tail.time_s = 60;
  CHECK_THROWS(ChargeProfile("gap", 60, {{0.0, 0.5, 1.0}, {0.6, 0.95, 1.0}}, tail));
  CHECK_THROWS(ChargeProfile("zero", 60, {{0.0, 0.95, 0.0}}, tail));
  CHECK_THROWS(ChargeProfile("t1c", 0, {{0.0, 0.95, 1.0}}, tail));
  CHECK_NOTHROW(ChargeProfile("ok", 60, {{0.0, 0.95, 1.0}}, tail));
}

TEST_CASE("the dynamic policy follows the paper's thresholds", "[charging]") {
  const SocPolicy p = SocPolicy::dynamic();
  CHECK(p.target(0.0) == 0.80);
  CHECK(p.target(0.6999) == 0.80);
  CHECK(p.target(0.70) == 0.95);
  CHECK(p.target(0.8999) == 0.95);
  CHECK(p.target(0.90) == 1.00);
  CHECK(SocPolicy::full().target(0.1) == 1.0);
  SocPolicy bad = p;
  bad.thresholds = {0.9, 0.7};
  CHECK_THROWS(bad.validate());
}

TEST_CASE("a leg that the battery cannot fly is reported, never a negative SOC", "[charging]") {
  EnergyModel energy;
  energy.reserve_soc = 0.1;
  const Schedule s = schedule_mission({10000, 23000}, 0.0, energy, strategy("DMCC"));
  REQUIRE_FALSE(s.feasible());
  CHECK(*s.infeasible_leg == 1);
  CHECK_THAT(s.failure, Catch::Contains("leg 2"));
  // Without the reserve the same legs can be flown: the target rises to what the leg needs.
  const Schedule ok = schedule_mission({10000, 23000}, 0.0, EnergyModel{}, strategy("DMCC"));
  REQUIRE(ok.feasible());
  CHECK(ok.soc_at_goal >= 0.0);
  CHECK(energy.max_leg_m() == Approx(21600));
}

TEST_CASE("timeline: times add up and the SOC stays in [0, 1]", "[charging][property]") {
  Rng rng(77);
  const EnergyModel energy;
  for (int round = 0; round < 200; ++round) {
    std::vector<double> legs;
    const int n = 1 + static_cast<int>(rng.below(12));
    for (int k = 0; k < n; ++k) legs.push_back(100.0 + rng.uniform() * 23900.0);
    const double release = rng.uniform() * 1000.0;
    std::map<std::string, double> total;
    for (const std::string& name : paper_strategy_names()) {
      const Schedule s = schedule_mission(legs, release, energy, strategy(name));
      REQUIRE(s.feasible());
      double t = release, charge = 0.0;
      for (const ScheduleStop& stop : s.stops) {
        CHECK(stop.soc_arrive >= 0.0);
        CHECK(stop.soc_target <= 1.0);
        CHECK(stop.soc_target >= stop.soc_arrive);
        CHECK(stop.depart_s == Approx(stop.arrive_s + stop.charge_s));
        CHECK(stop.arrive_s >= t);
        t = stop.depart_s;
        charge += stop.charge_s;
      }
      CHECK(s.soc_at_goal >= -1e-12);
      CHECK(s.charge_s == Approx(charge));
      CHECK(s.total_s == Approx(s.flight_s + s.charge_s));
      double flight = 0;
      for (double d : legs) flight += d / energy.speed_mps;
      CHECK(s.flight_s == Approx(flight));
      total[name] = s.charge_s;
    }
    // DMCC <= DCC <= CC100 and DMCC <= MCC100 on every leg sequence.
    CHECK(total["DMCC"] <= total["DCC"] + 1e-9);
    CHECK(total["DCC"] <= total["CC100"] + 1e-9);
    CHECK(total["DMCC"] <= total["MCC100"] + 1e-9);
  }
}

TEST_CASE("a stop lasts its charge or the least stop, whichever is longer, and charges no more", "[charging]") {
  const EnergyModel energy;
  // Three legs: after the first (short) the charge is brief, after the second (long) it is long.
  const std::vector<double> legs{2000.0, 20000.0, 20000.0};
  const Schedule plain = schedule_mission(legs, 100.0, energy, strategy("DMCC"));
  const double min_stop_s = 600.0;
  const Schedule held = schedule_mission(legs, 100.0, energy, strategy("DMCC"), min_stop_s);
  REQUIRE(plain.stops.size() == 2);
  REQUIRE(held.stops.size() == 2);
  REQUIRE(plain.stops[0].charge_s < min_stop_s);
  REQUIRE(plain.stops[1].charge_s > min_stop_s);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(held.stops[k].charge_s == plain.stops[k].charge_s);
    CHECK(held.stops[k].soc_target == plain.stops[k].soc_target);
    CHECK(held.stops[k].depart_s - held.stops[k].arrive_s == Approx(std::max(plain.stops[k].charge_s, min_stop_s)));
  }
  CHECK(held.charge_s == plain.charge_s);
  CHECK(held.total_s == Approx(plain.total_s + min_stop_s - plain.stops[0].charge_s));
}

TEST_CASE("a higher target never charges faster", "[charging][property]") {
  Rng rng(5);
  for (const ChargeProfile& p : {paper_mcc_profile(), paper_cc_profile(), physical_mcc_profile(), physical_cc_profile()})
    for (int k = 0; k < 500; ++k) {
      const double from = rng.uniform();
      const double a = rng.uniform(), b = rng.uniform();
      CHECK(p.charge_time_s(from, std::min(a, b)) <= p.charge_time_s(from, std::max(a, b)));
    }
}

TEST_CASE("strategies compose from a profile and a policy", "[charging]") {
  CHECK(strategy("DMCC").profile.name() == "MCC");
  CHECK(strategy("DCC").policy.kind == SocPolicy::Kind::dynamic);
  CHECK(strategy("mcc+full", ChargingPreset::physical).profile.t_1c_s() == 3600.0);
  CHECK(strategy("CC+Full").policy.kind == SocPolicy::Kind::full);
  CHECK(strategy("Cc+Full").name == "Cc+Full");  // the name as written, for plan.json
  CHECK_FALSE(parse_strategy("XYZ").has_value());
  CHECK_FALSE(parse_strategy("mcc+half").has_value());
  CHECK_FALSE(parse_strategy("dmcc").has_value());  // the paper's names are case-sensitive
  CHECK(parse_charging_preset("physical") == ChargingPreset::physical);
  CHECK_FALSE(parse_charging_preset("nope").has_value());
}
