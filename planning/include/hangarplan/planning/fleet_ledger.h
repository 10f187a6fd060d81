#pragma once
// Where a fleet pass keeps the missions it inserts when memory is not enough: a reservation store
// that outlives the process and that other planners book into at the same time (issue "Orders
// through the day"). The pass starts from what the store holds (BookedMission), and for each mission
// it keeps it takes the store's write lock over where its route goes, adds what others booked
// meanwhile, checks the route still fits (else searches again against the store as it is now, and
// locks again if the new route goes further) and commits that one mission: a mission is booked whole
// or not at all, and two bookers never hold one pad or one piece of sky.
//
// Threads: the pass calls its ledger from the thread that runs the pass only (never from the searches
// ahead, which run on other threads), one call at a time.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/planning/pipeline.h"
#include "hangarplan/planning/plan_in_time.h"

namespace hp {

// A pad held by something the pass does not plan: a mission booked before, or a hangar out of service.
struct BookedHold {
  int hangar = 0;  // index into the world's hangars
  int pad = 0;
  double from_s = 0.0;
  std::optional<double> to_s;  // none: to the end
};

// What a booked mission (or an outage) reserves, as the pass must respect it.
struct BookedMission {
  std::string id;  // in reasons: "held by <id>"
  std::vector<BookedHold> holds;
  std::vector<SegmentMotion> flights;
};

// A mission the pass has inserted, to be written: the plan's types, as plan.json would give them.
struct KeptMission {
  std::size_t index = 0;  // in the scenario's missions
  const MissionResult& result;
  const TimedMission& timed;
  const std::vector<PadBooking>& bookings;
  double delay_s = 0.0;
};

// What lock() finds: what others booked since the pass started or since the last lock, and whether
// the mission may be booked at all (not if its id was booked meanwhile).
struct LedgerLock {
  std::vector<BookedMission> booked;
  std::optional<std::string> refusal;  // for people: why the mission is refused
};

// Where a route stands and flies: what the lock that books it must reach.
struct RouteFootprint {
  std::vector<int> hangars;  // per pad the route holds, its hangar's index into the world's hangars
  std::vector<std::pair<double, std::optional<double>>> held_s;  // per pad held, from and to (none: to the end)
  std::vector<SegmentMotion> flights;
};

class FleetLedger {
 public:
  virtual ~FleetLedger() = default;
  // Takes the write lock for the mission (waiting for it), over enough of the ledger to book a route
  // within `route` (none: the whole ledger). Called while it holds a lock for the mission, it lets
  // that go and takes one that reaches the route too. Cancellations are not returned: a pass that
  // misses a freed pad only books less than it could.
  virtual LedgerLock lock(std::size_t index, const RouteFootprint* route) = 0;
  // Whether the lock held reaches the route (else lock again with it before booking it).
  virtual bool covers(const RouteFootprint& route) const = 0;
  // Writes the mission in the transaction lock() began, commits it and releases the lock.
  virtual void commit(const KeptMission& kept) = 0;
  // The mission fits nowhere now (or was refused): writes what that means to the ledger, if
  // anything, and releases the lock.
  virtual void refuse(std::size_t index) = 0;
};

}  // namespace hp
