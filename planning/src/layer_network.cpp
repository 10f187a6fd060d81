#include "hangarplan/planning/layer_network.h"

#include <algorithm>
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
      target_potential.push_back(profile.charge_time_s(0.0, required_target_soc(config.strategy, config.energy, e.cost_m)));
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
  back.assign(to.size(), kNone);
  for (std::size_t e = 0; e < to.size(); ++e)
    for (std::size_t j = first[static_cast<std::size_t>(to[e])]; j < first[static_cast<std::size_t>(to[e]) + 1]; ++j)
      if (to[j] == from[e]) back[e] = j;
}

TimeToGoal::TimeToGoal(const LayerNetwork& net, int start, int goal, const FleetSearchConfig& config)
    : net_(net),
      goal_(goal),
      min_stop_s_(config.min_stop_s),
      settled_(net.to.size(), kInf),
      best_(net.to.size(), kInf),
      node_(static_cast<std::size_t>(net.graph.size()), kInf),
      toward_start_(static_cast<std::size_t>(net.graph.size())),
      carried_potential_(static_cast<std::size_t>(net.graph.size())),
      least_target_(static_cast<std::size_t>(net.graph.size()), kInf) {
  const Vec2 from = net.graph.hangar(start).xy();
  for (int v = 0; v < net.graph.size(); ++v) {
    const double straight_m = distance(from, net.graph.hangar(v).xy());
    toward_start_[static_cast<std::size_t>(v)] = straight_m / config.speed_mps * (1.0 - 1e-9);  // a hair below, for rounding
    const double carried = std::clamp(config.energy.start_soc - straight_m / config.energy.range_m, 0.0, 1.0);
    carried_potential_[static_cast<std::size_t>(v)] = config.strategy.profile.charge_time_s(0.0, carried);
  }
  node_[static_cast<std::size_t>(goal)] = 0.0;
  for (std::size_t e = net.first[static_cast<std::size_t>(goal)]; e < net.first[static_cast<std::size_t>(goal) + 1]; ++e) {
    const std::size_t in = net.back[e];
    if (in != LayerNetwork::kNone && net.usable[in]) push(in, net.flight_s[in]);
  }
}

double TimeToGoal::edge(std::size_t e) {
  while (settled_[e] == kInf && step()) {
  }
  return settled_[e];
}

// The legs out of one hangar share the heuristic, so the first of them settled is the nearest.
double TimeToGoal::node(int v) {
  while (node_[static_cast<std::size_t>(v)] == kInf && step()) {
  }
  return node_[static_cast<std::size_t>(v)];
}

void TimeToGoal::push(std::size_t e, double d) {
  best_[e] = d;
  open_.push({d + toward_start_[static_cast<std::size_t>(net_.from[e])], e});
}

bool TimeToGoal::step() {
  while (!open_.empty()) {
    const std::size_t e = open_.top().second;
    open_.pop();
    if (settled_[e] != kInf) continue;
    const double d = best_[e];
    settled_[e] = d;
    const auto v = static_cast<std::size_t>(net_.from[e]);
    node_[v] = std::min(node_[v], d);
    // The legs out of v are settled nearest first: one that needs no less charge than a nearer one
    // settled before offers no leg into v a shorter way.
    if (net_.target_potential[e] >= least_target_[v]) return true;
    least_target_[v] = net_.target_potential[e];
    // The legs that land on v: the edges back of v's own.
    for (std::size_t j = net_.first[v]; j < net_.first[v + 1]; ++j) {
      const std::size_t in = net_.back[j];
      if (in == LayerNetwork::kNone || !net_.usable[in] || net_.from[in] == goal_ || settled_[in] != kInf) continue;
      // A bound below the exact charge time by a hair, for the rounding of the potentials' difference.
      const double landed = std::max(net_.arrive_potential[in], carried_potential_[v]);
      const double charge = std::max(0.0, (net_.target_potential[e] - landed) * (1.0 - 1e-9) - 1e-6);
      const double via = d + std::max(charge, min_stop_s_) + net_.flight_s[in];
      if (via < best_[in]) push(in, via);
    }
    return true;
  }
  return false;
}

}  // namespace hp
