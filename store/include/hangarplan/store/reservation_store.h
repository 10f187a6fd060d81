#pragma once
// The reservation store: what a hangar network has booked, kept between processes and shared by
// the planners that book into it at the same time (docs/FORMATS.md, "The reservation store").
// Rows only: what a mission holds (its pads, its flight segments) and its plan.json object; the
// planning is fleet_planner.h's, the decisions on what may be booked are the booker's
// (store_booking.h). A store is a SQLite file (the embedded default) or a PostgreSQL database
// (a postgresql:// URI).
//
// Threads: one ReservationStore per thread; several processes (and several stores opened on one
// file or database) may book at once: begin_write() serializes the writers that could meet.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "hangarplan/planning/fleet_check.h"
#include "hangarplan/store/write_scope.h"

namespace hp {

inline constexpr const char* kStoreFormat = "hangarplan.store/1";

// What `store init` writes once: the network the missions are booked into.
struct StoreHeader {
  std::string format = kStoreFormat;
  std::string scenario_json;  // the scenario, its missions left out and its mesh paths absolute
  std::string plan_json;      // plan.json without missions: world, hangars, drone, fleet, charging
  std::string epoch_utc;
  std::string created_by;     // "hangarplan <version>"
  double pad_turnaround_s = 60.0;  // fleet.pad_turnaround_s: a pad hold's span (PostgreSQL's exclusion constraint) ends that much after it
};

struct StoreHold {
  std::string hangar;
  int pad = 0;
  double from_s = 0.0;
  std::optional<double> to_s;  // none: to the end
};

struct StoreMission {
  std::int64_t seq = 0;     // booking order (set by insert)
  std::string id;
  std::string order_json;   // the order as booked (scenario mission form): what a re-plan books again
  std::string plan_json;    // its plan.json mission object
  double takeoff_s = 0.0;   // its first take-off
  std::vector<StoreHold> holds;          // in its booking order
  std::vector<SegmentMotion> flights;    // in flight order
};

// A hangar out of service: it takes no drone in [from_s, to_s].
struct StoreOutage {
  std::int64_t seq = 0;
  std::string hangar;
  double from_s = 0.0, to_s = 0.0;
};

// Where a reader is in the store's history: a read since a mark returns at least every mission and
// outage committed after the read that gave the mark, and may return again some returned before
// (PostgreSQL's writers commit side by side, not in seq order): readers skip the seqs they have.
struct StoreMark {
  std::int64_t missions = 0, outages = 0;
};

struct StoreContents {
  std::vector<StoreMission> missions;  // in booking order
  std::vector<StoreOutage> outages;    // in the order declared
  StoreMark mark;                      // for the next read
  std::size_t missions_in_store = 0;   // how many are booked, as the read saw the store (a read outside a write transaction only)
};

// What a read gives of each mission: all of it, or what a booking reserves (seq, id, take-off, holds
// and flights; order_json and plan_json empty): a booker reads every other booker's missions, and
// their documents are most of their bytes.
enum class MissionRows { whole, reservations };

class ReservationStore {
 public:
  virtual ~ReservationStore() = default;

  virtual StoreHeader header() = 0;
  // The missions and outages that hold a pad or fly at some time in [from_s, to_s] (found through
  // the store's spatial-temporal index), those committed after `since` only (a read with the default
  // mark: all), but the missions whose seqs are in `have` (the reader has them: its own bookings,
  // those a read before returned). Outside a write transaction a read sees one committed state.
  virtual StoreContents read(double from_s, double to_s, StoreMark since = {}, MissionRows rows = MissionRows::whole,
                             const std::unordered_set<std::int64_t>* have = nullptr) = 0;
  // Everything the store holds.
  StoreContents read_all(MissionRows rows = MissionRows::whole) {
    const double inf = std::numeric_limits<double>::infinity();
    return read(-inf, inf, {}, rows);
  }

  // Begins a write transaction, waiting for the writers whose scope meets this one (the whole store:
  // every writer). A writer books only within its scope: one whose route leaves it begins again.
  virtual void begin_write(const WriteScope& scope = {}) = 0;
  virtual void commit() = 0;
  virtual void rollback() = 0;
  // Whether a mission of that id is booked (in a write transaction: as the transaction sees it).
  virtual bool contains(const std::string& id) = 0;
  // Within a write transaction.
  virtual std::int64_t insert(const StoreMission& m) = 0;  // its seq
  virtual bool remove(const std::string& id) = 0;           // whether it was there
  virtual std::int64_t insert(const StoreOutage& o) = 0;
};

// A new store at `where` (a file path, or a postgresql:// URI) with the header; refuses an
// existing one. Throws InputError naming `where`.
void create_store(const std::string& where, const StoreHeader& header);
// An existing store; refuses one made by another format version, naming it. A URI that does not
// connect is an InputError naming it.
std::unique_ptr<ReservationStore> open_store(const std::string& where);
// Whether `where` names a store rather than a plan.json: a postgresql:// URI or a SQLite file.
bool is_store(const std::string& where);

}  // namespace hp
