#include "hangarplan/planning/leg_library.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/parallel.h"
#include "hangarplan/geometry/rng.h"
#include "hangarplan/planning/leg_path.h"
#include "hangarplan/planning/leg_store.h"
#include "hangarplan/planning/optimal_planner.h"
#include "hangarplan/planning/planner_registry.h"

namespace hp {
namespace {

std::string metres(double m) { return std::to_string(static_cast<long long>(std::llround(m))) + " m"; }

}  // namespace

std::string leg_problem(const LegResult& leg, const std::string& from_id, const std::string& to_id, int layer_m, double max_leg_m) {
  const std::string name = from_id + "->" + to_id;
  switch (leg.verdict) {
    case LegVerdict::flown: return name + " (flown)";
    case LegVerdict::no_path: return name + " (no path exists at " + std::to_string(layer_m) + " m: the exact planner found none either)";
    case LegVerdict::fails_check: return name + " (fails the world's check: " + leg.leg->check.problem + ")";
    case LegVerdict::over_range: return name + " (" + metres(leg.leg->length_m) + " > range " + metres(max_leg_m) + ")";
  }
  return name;
}


std::uint64_t leg_seed(std::uint64_t seed, const std::string& from_id, const std::string& to_id, int layer_m) {
  return mix64(seed ^ mix64(hash_name(to_id, hash_name(">", hash_name(from_id))) + static_cast<std::uint64_t>(layer_m)));
}

LegLibrary::LegLibrary(const std::vector<Hangar>& hangars, std::map<int, const LayerSpace*> layers, PlannerFactory factory,
                       LegLibraryConfig config)
    : hangars_(hangars), layers_(std::move(layers)), factory_(std::move(factory)), config_(std::move(config)) {
  read_store();
}

void LegLibrary::read_store() {
  std::string bytes;
  if (config_.store_file.empty() || !read_file(config_.store_file, bytes)) return;
  // A damaged store, or one of another key, is planned anew (and written over when saved).
  if (auto legs = decode_legs(bytes, config_.store_key))
    for (StoredLeg& s : *legs) stored_.insert_or_assign({s.layer_m, s.from_id, s.to_id}, std::move(s));
}

std::optional<LegResult> LegLibrary::from_store(int layer_m, int from, int to) const {
  const Hangar& a = hangars_[static_cast<std::size_t>(from)];
  const Hangar& b = hangars_[static_cast<std::size_t>(to)];
  const auto s = stored_.find({layer_m, a.id, b.id});
  if (s == stored_.end() || !(s->second.from_m == a.position_m) || !(s->second.to_m == b.position_m)) return std::nullopt;
  LegResult out;
  out.verdict = s->second.verdict;
  if (out.verdict == LegVerdict::no_path) return out;
  PlannedLeg leg = s->second.leg;
  leg.from = from;
  leg.to = to;
  leg.within_range = leg.length_m <= config_.max_leg_m;
  if (out.verdict == LegVerdict::fails_check) {
    if (config_.check_leg) leg.check = config_.check_leg(leg.waypoints_m);
    if (!config_.check_leg || leg.check.collision_free) return std::nullopt;  // the world says otherwise now: plan it again
  } else if ((out.verdict == LegVerdict::flown) != leg.within_range) {
    return std::nullopt;
  }
  out.leg = std::move(leg);
  return out;
}

LegCheck LegLibrary::flown_check(int layer_m, int from, int to) {
  const LegResult& result = leg(layer_m, from, to);
  const auto key = std::make_tuple(layer_m, from, to);
  {
    std::lock_guard lock(mutex_);
    const Entry& entry = entries_.at(key);
    if (!entry.stored || !result.leg) return result.leg ? result.leg->check : LegCheck{};
    if (entry.check) return *entry.check;
  }
  const bool checks = config_.check_leg && result.ok();
  LegCheck check = result.leg->check;
  if (checks) check = config_.check_leg(result.leg->waypoints_m);
  const Hangar& a = hangars_[static_cast<std::size_t>(from)];
  const Hangar& b = hangars_[static_cast<std::size_t>(to)];
  std::lock_guard lock(mutex_);
  Entry& entry = entries_.at(key);
  if (entry.check) return *entry.check;  // another thread checked it meanwhile
  if (checks) ++store_checked_;
  if (checks && !check.collision_free) {
    check.problem = "read from the leg store " + config_.store_file + " as flown, it fails the world's check now (" + check.problem +
                    "): the store is out of date (made by a build that checks otherwise, or edited); the leg is dropped from it, so the "
                    "next run plans it again";
    rejected_.insert({layer_m, a.id, b.id});
    ++store_rejected_;
  }
  entry.check = std::move(check);
  return *entry.check;
}

void LegLibrary::save() {
  if (config_.store_file.empty() || (planned_ == 0 && store_rejected_ == 0)) return;
  std::lock_guard writing(save_mutex_);
  last_save_ = std::chrono::steady_clock::now();
  std::map<std::tuple<int, std::string, std::string>, StoredLeg> all;
  std::string bytes;
  if (read_file(config_.store_file, bytes))
    if (auto legs = decode_legs(bytes, config_.store_key))
      for (StoredLeg& s : *legs) all.insert_or_assign({s.layer_m, s.from_id, s.to_id}, std::move(s));
  for (const auto& [key, s] : stored_) all.insert_or_assign(key, s);
  {
    // A ready entry is never changed again: copied under the lock, it is the leg handed out.
    std::lock_guard lock(mutex_);
    for (const auto& [key, entry] : entries_) {
      if (!entry.ready) continue;
      const auto [layer, from, to] = key;
      const Hangar& a = hangars_[static_cast<std::size_t>(from)];
      const Hangar& b = hangars_[static_cast<std::size_t>(to)];
      StoredLeg s{layer, a.id, b.id, a.position_m, b.position_m, entry.result.verdict, entry.result.leg.value_or(PlannedLeg{})};
      s.leg.check = {};
      all.insert_or_assign({layer, a.id, b.id}, std::move(s));
    }
    for (const auto& key : rejected_) all.erase(key);
  }
  std::vector<StoredLeg> legs;
  for (auto& [key, s] : all) legs.push_back(std::move(s));
  std::error_code ignored;  // a folder that cannot be made shows as the write's error
  std::filesystem::create_directories(std::filesystem::path(config_.store_file).parent_path(), ignored);
  write_file_atomically(config_.store_file, encode_legs(config_.store_key, legs));
}

void LegLibrary::save_if_due() {
  if (config_.store_file.empty() || config_.save_every_s <= 0.0) return;
  {
    std::unique_lock writing(save_mutex_, std::try_to_lock);
    if (!writing.owns_lock()) return;  // another thread is writing it now
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_save_).count() < config_.save_every_s) return;
  }
  try {
    save();
  } catch (const OutputError&) {
    // The last save() reports it; a run is not stopped for a cache it cannot write.
  }
}

LegResult LegLibrary::plan(int layer_m, int from, int to) const {
  const LayerSpace& space = *layers_.at(layer_m);
  const Hangar& a = hangars_[static_cast<std::size_t>(from)];
  const Hangar& b = hangars_[static_cast<std::size_t>(to)];
  const LegQuery query{a.xy(), b.xy(), leg_seed(config_.seed, a.id, b.id, layer_m)};
  // The exact planner's own clock starts when it starts.
  const auto exact_termination = [&] { return Termination(leg_iterations_for("optimal", config_.leg_iterations), config_.leg_time_s); };
  auto planner = factory_(space);
  std::string name(planner->name());
  LegSolution solution = planner->solve(query, Termination(leg_iterations_for(name, config_.leg_iterations), config_.leg_time_s));
  // The lattice planner's search is complete on the lattice the exact planner bends on: where it ran
  // to the end and found nothing, the exact planner finds nothing either.
  const bool exhausted = name == "lattice" && solution.stopped_by == StopReason::completed;
  if (!solution.solved && config_.exact_fallback && name != "optimal" && !exhausted) {
    OptimalPlanner exact(space);
    solution = exact.solve(query, exact_termination());
    name = "optimal";
  } else if (solution.solved && config_.refine_detour > 0.0 && !searches_lattice(name) &&
             solution.length_m > config_.refine_detour * distance(query.start, query.goal)) {
    // A sampling planner's detour this long may have gone round the wrong side of something: the
    // exact planner looks for a shorter path inside the ellipse of this one's length, where that
    // ellipse is small enough. A lattice search went round the side its lattice path is shortest on:
    // the exact search within an ellipse of 100 000 points, each step a scan of it, took up to its
    // 30 s clock a leg on the 100 km² mosaic, where the lattice planner takes 50 ms.
    const OptimalPlanner exact(space);
    const double found_m = solution.length_m;
    if (exact.ellipse_points(query, found_m) <= config_.refine_max_points) {
      solution = exact.shortest_within(query, std::move(solution), exact_termination());
      if (solution.length_m < found_m) name = "optimal";
    }
  }
  LegResult out;
  if (!solution.solved) return out;
  PlannedLeg leg;
  leg.from = from;
  leg.to = to;
  leg.planner = name;
  leg.waypoints_m = leg_waypoints(solution.path, a.position_m.z, b.position_m.z, space);
  leg.length_m = polyline_length(leg.waypoints_m);
  leg.iterations = solution.iterations;
  leg.stopped_by = solution.stopped_by;
  if (config_.check_leg) leg.check = config_.check_leg(leg.waypoints_m);
  leg.within_range = leg.length_m <= config_.max_leg_m;
  out.verdict = config_.check_leg && !leg.check.collision_free ? LegVerdict::fails_check
                : !leg.within_range                          ? LegVerdict::over_range
                                                             : LegVerdict::flown;
  out.leg = std::move(leg);
  return out;
}

const LegResult& LegLibrary::leg(int layer_m, int from, int to) {
  const auto key = std::make_tuple(layer_m, from, to);
  std::unique_lock lock(mutex_);
  auto [it, inserted] = entries_.try_emplace(key);
  Entry& entry = it->second;
  if (!inserted) {
    planned_one_.wait(lock, [&] { return entry.ready; });
    ++reused_;
    return entry.result;
  }
  lock.unlock();
  std::optional<LegResult> stored = from_store(layer_m, from, to);
  const bool planned_now = !stored;
  LegResult result = stored ? std::move(*stored) : plan(layer_m, from, to);
  lock.lock();
  entry.result = std::move(result);
  entry.stored = !planned_now;
  entry.ready = true;
  ++(planned_now ? planned_ : from_store_);
  planned_one_.notify_all();
  lock.unlock();
  if (planned_now) save_if_due();
  return entry.result;
}

void LegLibrary::plan_all(const std::vector<std::tuple<int, int, int>>& legs, unsigned workers) {
  std::vector<std::tuple<int, int, int>> missing;
  {
    std::lock_guard lock(mutex_);
    for (const auto& key : legs)
      if (!entries_.count(key)) missing.push_back(key);
  }
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  parallel_for(missing.size(), workers, [&](std::size_t k) {
    const auto [layer, from, to] = missing[k];
    leg(layer, from, to);
  });
}

}  // namespace hp
