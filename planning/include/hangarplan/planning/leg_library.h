#pragma once
// The legs of a world: the fine path between two hangars at a layer, planned once and shared by every
// mission, pass, re-plan and layer that asks for it. A leg is a function of the world, the layer, its
// two hangars and the planner settings, never of time or of the order legs are asked for: a sampling
// planner's seed comes from the library's seed and the leg's hangar ids and layer alone. Legs are
// planned lazily (only those a search asks for); plan_all plans a batch on every core with the same
// results as one at a time.
//
// A leg the configured planner cannot fly is planned again by the exact planner (OptimalPlanner, with
// a budget of at least 10 million steps and the same wall-clock cap) before it is declared to have no
// path, and a sampling planner's path with a detour over refine_detour is handed to it to be made
// shortest; the leg records which planner flew it. The lattice planner (complete on the same lattice)
// is neither planned again nor refined, and gets the exact planner's budget, as `optimal` does. Every leg handed out
// is within max_leg_m. A leg planned in this run has passed the world's check (LegChecker) before it
// is handed out; a leg read from the store is handed out on the verdict it was stored with and checked
// by flown_check when a route is to fly it: a search asks for many more legs than its routes fly (on
// the 100 km² dock network, 225 000 legs for the first 1 000 missions, each check a millisecond).
//
// Thread safety: leg(), flown_check() and plan_all() may be called from several threads at once; the LayerSpaces,
// the planner factory and the checker must then be safe for concurrent calls (as World's are,
// world.h). A leg is planned by one thread; others asking for it wait for it.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "hangarplan/planning/hangar_graph.h"
#include "hangarplan/planning/layer_space.h"
#include "hangarplan/planning/local_planner.h"
#include "hangarplan/planning/mission_planner.h"

namespace hp {

// Why a leg cannot be flown.
enum class LegVerdict { flown, no_path, fails_check, over_range };

struct LegResult {
  LegVerdict verdict = LegVerdict::no_path;
  std::optional<PlannedLeg> leg;  // the planned leg (also when over range or failing the check)
  bool ok() const { return verdict == LegVerdict::flown; }
};

struct StoredLeg {
  int layer_m = 0;
  std::string from_id, to_id;
  Vec3 from_m, to_m;  // the hangars' pads
  LegVerdict verdict = LegVerdict::no_path;
  PlannedLeg leg;     // from, to left 0: the library that reads it sets them; check not stored
};

struct LegLibraryConfig {
  double max_leg_m = 24000.0;           // the longest leg a drone can fly
  std::size_t leg_iterations = 200000;  // iteration budget of one leg, per planner
  double leg_time_s = 30.0;             // wall-clock cap of one leg, per planner
  std::uint64_t seed = 0;
  bool exact_fallback = true;  // plan a leg the configured planner missed again with the exact planner
  // A path a sampling planner found longer than this times the straight line between its hangars
  // is handed to the exact planner, which keeps it or finds the shortest path no longer (0: never),
  // if the ellipse of its length holds at most refine_max_points lattice points (the exact search
  // visits up to that many a step: 100 000 is a 2.6 km leg with a 5 % detour on a 5 m lattice). Such
  // a leg is no longer than refine_detour times its optimum (the optimum is no shorter than the line).
  double refine_detour = 1.02;
  double refine_max_points = 100000.0;
  LegChecker check_leg;        // the world's own verdict on a flown leg
  // The leg store (leg_store.h) read at construction and written by save(); empty: none. store_key
  // names the world and the settings above (leg_settings_key): a store of another key is not read.
  std::string store_file;
  std::uint64_t store_key = 0;
  // A run that plans legs for longer than this writes the store on the way (from leg(), after a leg
  // is planned), so that a long cold run that is stopped keeps what it planned; 0: only save() writes.
  double save_every_s = 300.0;
};

class LegLibrary {
 public:
  LegLibrary(const std::vector<Hangar>& hangars, std::map<int, const LayerSpace*> layers, PlannerFactory factory,
             LegLibraryConfig config);
  LegLibrary(const LegLibrary&) = delete;
  LegLibrary& operator=(const LegLibrary&) = delete;

  // The leg from hangar `from` to `to` at the layer, planned on the first call.
  const LegResult& leg(int layer_m, int from, int to);
  // The world's check of that leg, for a route that is to fly it: the check it was planned with, or,
  // read from the store, the world's check now (once). A stored leg the world rejects now is out of
  // date in the store (made by a build whose check differs, or edited): the check says so, and the
  // leg is dropped from the store, which save() then writes without it.
  LegCheck flown_check(int layer_m, int from, int to);
  // Plans every leg in the list that is not planned yet, on up to `workers` threads (0: one per core).
  void plan_all(const std::vector<std::tuple<int, int, int>>& legs, unsigned workers = 0);

  // Writes every leg known (planned, or read from the store and not asked for) to the store, if any
  // leg was planned since it was read, merged with what another process wrote there meanwhile.
  // Throws OutputError if it cannot be written. May run beside leg() (it writes the legs ready then).
  void save();

  bool has_layer(int layer_m) const { return layers_.count(layer_m) > 0; }
  const LegLibraryConfig& config() const { return config_; }
  // How many legs were planned, read from the store, and how many requests were answered from a leg
  // planned (or read) before.
  std::size_t planned() const { return planned_.load(); }
  std::size_t from_store() const { return from_store_.load(); }
  std::size_t reused() const { return reused_.load(); }
  // How many legs read from the store flown_check has checked, and how many of them it rejected.
  std::size_t store_checked() const { return store_checked_.load(); }
  std::size_t store_rejected() const { return store_rejected_.load(); }

 private:
  struct Entry {
    bool ready = false;
    bool stored = false;            // read from the store: checked by flown_check
    std::optional<LegCheck> check;  // a stored leg's check, once flown_check made it
    LegResult result;
  };
  LegResult plan(int layer_m, int from, int to) const;
  // The stored leg on its stored verdict (one that failed the check is checked again, for its
  // problem); nothing if there is none for these hangars or the range says otherwise now.
  std::optional<LegResult> from_store(int layer_m, int from, int to) const;
  void read_store();
  // save() when save_every_s has passed since the last write and no other thread is writing; an
  // error is left for the last save() to report.
  void save_if_due();

  const std::vector<Hangar>& hangars_;
  std::map<int, const LayerSpace*> layers_;
  PlannerFactory factory_;
  LegLibraryConfig config_;
  std::mutex mutex_;
  std::condition_variable planned_one_;
  std::mutex save_mutex_;  // one write of the store at a time
  std::chrono::steady_clock::time_point last_save_ = std::chrono::steady_clock::now();  // under save_mutex_
  struct KeyHash {
    std::size_t operator()(const std::tuple<int, int, int>& k) const {
      const auto [layer, from, to] = k;
      return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(static_cast<std::uint32_t>(layer)) << 40) ^
                                        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 20) ^ static_cast<std::uint32_t>(to));
    }
  };
  std::unordered_map<std::tuple<int, int, int>, Entry, KeyHash> entries_;  // node-based: references stay valid
  std::map<std::tuple<int, std::string, std::string>, StoredLeg> stored_;  // by layer and ids
  std::set<std::tuple<int, std::string, std::string>> rejected_;          // stored legs flown_check rejected (under mutex_)
  std::atomic<std::size_t> planned_{0}, from_store_{0}, reused_{0}, store_checked_{0}, store_rejected_{0};
};

// "A->B (no path exists at 30 m: ...)": why a leg cannot be flown, for people.
std::string leg_problem(const LegResult& leg, const std::string& from_id, const std::string& to_id, int layer_m, double max_leg_m);

// The seed of a sampling planner for the leg: the library's seed and the leg alone.
std::uint64_t leg_seed(std::uint64_t seed, const std::string& from_id, const std::string& to_id, int layer_m);

}  // namespace hp
