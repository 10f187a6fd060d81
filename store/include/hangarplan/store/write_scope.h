#pragma once
// What a write transaction of the store locks (ReservationStore::begin_write). PostgreSQL's writers
// lock the places and times they book in, squares of kLockArea_m in periods of kLockPeriod_s (where
// the mission stands, and where it flies widened by the separation, when it does), and its id, so
// that writers apart in space or in time book at once; SQLite has one writer at a time whatever the
// scope. Two routes that could meet (a pad held by both at once, flights closer than the separations
// within the time buffer) always have a key in common that one of them takes exclusive.
//
// Threads: plain functions of their arguments.

#include <cstdint>
#include <string>
#include <vector>

#include "hangarplan/planning/fleet_ledger.h"

namespace hp {

inline constexpr double kLockArea_m = 2000.0;
inline constexpr double kLockPeriod_s = 600.0;

struct WriteScope {
  std::vector<std::int64_t> keys;    // taken exclusive; sorted, each once; empty: the whole store
  std::vector<std::int64_t> shared;  // taken shared; sorted, each once, none of them in keys
  bool whole() const { return keys.empty(); }
  // Every key of other is held here at least as strongly (the whole store covers all).
  bool covers(const WriteScope& other) const;
};

// The scope that books `route` for the mission of that id: a key exclusive per square and period it
// stands or flies in (the square's own key shared under it; exclusive for a stay to the end), and the
// id's. Hangar indices are into `hangars`.
WriteScope route_scope(const RouteFootprint& route, const std::vector<Hangar>& hangars, const FleetRules& rules, const std::string& id);
// Both scopes' keys (neither the whole store).
WriteScope joined(const WriteScope& a, const WriteScope& b);

}  // namespace hp
