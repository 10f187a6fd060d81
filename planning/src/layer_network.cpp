#include "hangarplan/planning/layer_network.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace hp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The fullest a drone can land after a leg of at least lb_m that it took off on charged to the leg's
// own target (not fuller): the target less the drain, at most where the policy's target steps up.
double fullest_landing_at_target(double lb_m, const FleetSearchConfig& config) {
  const double range = config.energy.range_m;
  auto landing = [&](double leg_m) { return required_target_soc(config.strategy, config.energy, leg_m) - leg_m / range; };
  double best = landing(lb_m);
  if (config.strategy.policy.kind == SocPolicy::Kind::dynamic)
    for (double threshold : config.strategy.policy.thresholds)
      if (threshold * range > lb_m) best = std::max(best, landing(threshold * range));
  return best;
}

}  // namespace

LayerNetwork::LayerNetwork(HangarGraph g, const FleetSearchConfig& config) : graph(std::move(g)) {
  const ChargeProfile& profile = config.strategy.profile;
  std::vector<double> at_target;
  for (int v = 0; v < graph.size(); ++v) {
    first.push_back(to.size());
    for (const HangarGraph::Edge& e : graph.edges(v)) {
      from.push_back(v);
      to.push_back(e.to);
      usable.push_back(!e.removed);
      flight_s.push_back(e.cost_m / config.speed_mps);
      at_target.push_back(fullest_landing_at_target(e.cost_m, config));
      target_soc.push_back(required_target_soc(config.strategy, config.energy, e.cost_m));
      target_potential.push_back(profile.charge_time_s(0.0, target_soc.back()));
    }
  }
  first.push_back(to.size());
  // A drone lands fuller than its leg's target left it only if it took off fuller than that, carrying
  // what it landed with before: at most the fullest landing after any leg, less this leg's drain (or
  // what it started with, less the flight from the start: TimeToGoal adds that per search).
  double fullest = 0.0;
  for (std::size_t e = 0; e < to.size(); ++e)
    if (usable[e]) fullest = std::max(fullest, at_target[e]);
  for (std::size_t e = 0; e < to.size(); ++e) {
    const double carried = fullest - flight_s[e] * config.speed_mps / config.energy.range_m;
    arrive_potential.push_back(profile.charge_time_s(0.0, std::clamp(std::max(at_target[e], carried), 0.0, 1.0)));
  }
  // Per edge, the edge the other way (the graph's edges come in pairs where both ways are in range).
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> back(to.size(), kNone);
  for (std::size_t e = 0; e < to.size(); ++e)
    for (std::size_t j = first[static_cast<std::size_t>(to[e])]; j < first[static_cast<std::size_t>(to[e]) + 1]; ++j)
      if (to[j] == from[e]) back[e] = j;
  for (int v = 0; v < graph.size(); ++v) {
    into_first.push_back(into.size());
    for (std::size_t j = first[static_cast<std::size_t>(v)]; j < first[static_cast<std::size_t>(v) + 1]; ++j)
      if (back[j] != kNone && usable[back[j]]) into.push_back(back[j]);
  }
  into_first.push_back(into.size());
}

NetworkLegs::NetworkLegs(const LayerNetwork& net, LegLibrary& legs, int layer_m)
    : net_(net), legs_(legs), layer_m_(layer_m), by_edge_(new std::atomic<const LegResult*>[net.to.size()]) {
  for (std::size_t e = 0; e < net.to.size(); ++e) by_edge_[e].store(nullptr, std::memory_order_relaxed);
}

// The library hands out references that stay valid, so a pointer published once is good for all.
const LegResult& NetworkLegs::leg(std::size_t edge) {
  const LegResult* known = by_edge_[edge].load(std::memory_order_acquire);
  if (!known) {
    known = &legs_.leg(layer_m_, net_.from[edge], net_.to[edge]);
    by_edge_[edge].store(known, std::memory_order_release);
  }
  return *known;
}

namespace {

// Per thread, the arrays of the searches that ended there, for the next ones.
thread_local std::vector<std::unique_ptr<TimeToGoal::Arrays>> spare_arrays;

}  // namespace

TimeToGoal::TimeToGoal(const LayerNetwork& net, int start, int goal, const FleetSearchConfig& config)
    : net_(net),
      goal_(goal),
      min_stop_s_(config.min_stop_s),
      start_soc_(config.energy.start_soc),
      range_m_(config.energy.range_m),
      start_xy_(net.graph.hangar(start).xy()),
      profile_(config.strategy.profile) {
  if (spare_arrays.empty()) {
    a_ = std::make_unique<Arrays>();
  } else {
    a_ = std::move(spare_arrays.back());
    spare_arrays.pop_back();
  }
  const std::size_t hangars = static_cast<std::size_t>(net.graph.size());
  a_->settled.assign(net.to.size(), kInf);
  a_->best.assign(net.to.size(), kInf);
  a_->node.assign(hangars, kInf);
  a_->least_target.assign(hangars, kInf);
  a_->carried_potential.assign(hangars, -1.0);  // not asked yet
  a_->toward_start.resize(hangars);
  a_->open.clear();
  for (std::size_t v = 0; v < hangars; ++v)
    a_->toward_start[v] = distance(start_xy_, net.graph.hangar(static_cast<int>(v)).xy()) / config.speed_mps * (1.0 - 1e-9);  // a hair below, for rounding
  a_->node[static_cast<std::size_t>(goal)] = 0.0;
  for (std::size_t j = net.into_first[static_cast<std::size_t>(goal)]; j < net.into_first[static_cast<std::size_t>(goal) + 1]; ++j)
    push(net.into[j], net.flight_s[net.into[j]]);
}

TimeToGoal::~TimeToGoal() { spare_arrays.push_back(std::move(a_)); }

// What a drone lands with at v carried from its start (what it started with less the straight flight),
// as a charge time from empty; worked out the first time it is asked.
double TimeToGoal::carried_potential(std::size_t v) {
  double& p = a_->carried_potential[v];
  if (p < 0.0) {
    const double straight_m = distance(start_xy_, net_.graph.hangar(static_cast<int>(v)).xy());
    p = profile_.charge_time_s(0.0, std::clamp(start_soc_ - straight_m / range_m_, 0.0, 1.0));
  }
  return p;
}

double TimeToGoal::edge(std::size_t e) {
  while (a_->settled[e] == kInf && step()) {
  }
  return a_->settled[e];
}

// The legs out of one hangar share the heuristic, so the first of them settled is the nearest.
double TimeToGoal::node(int v) {
  while (a_->node[static_cast<std::size_t>(v)] == kInf && step()) {
  }
  return a_->node[static_cast<std::size_t>(v)];
}

void TimeToGoal::push(std::size_t e, double d) {
  a_->best[e] = d;
  a_->open.emplace_back(d + a_->toward_start[static_cast<std::size_t>(net_.from[e])], e);
  std::push_heap(a_->open.begin(), a_->open.end(), std::greater<>());
}

bool TimeToGoal::step() {
  std::vector<std::pair<double, std::size_t>>& open = a_->open;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const std::size_t e = open.back().second;
    open.pop_back();
    if (a_->settled[e] != kInf) continue;
    const double d = a_->best[e];
    a_->settled[e] = d;
    const auto v = static_cast<std::size_t>(net_.from[e]);
    a_->node[v] = std::min(a_->node[v], d);
    // The legs out of v are settled nearest first: one that needs no less charge than a nearer one
    // settled before offers no leg into v a shorter way.
    if (net_.target_potential[e] >= a_->least_target[v]) return true;
    a_->least_target[v] = net_.target_potential[e];
    // The legs that land on v.
    const double carried = carried_potential(v);
    for (std::size_t j = net_.into_first[v]; j < net_.into_first[v + 1]; ++j) {
      const std::size_t in = net_.into[j];
      if (a_->settled[in] != kInf || net_.from[in] == goal_) continue;
      // A bound below the exact charge time by a hair, for the rounding of the potentials' difference.
      const double landed = std::max(net_.arrive_potential[in], carried);
      const double charge = std::max(0.0, (net_.target_potential[e] - landed) * (1.0 - 1e-9) - 1e-6);
      const double via = d + std::max(charge, min_stop_s_) + net_.flight_s[in];
      if (via < a_->best[in]) push(in, via);
    }
    return true;
  }
  return false;
}

}  // namespace hp
