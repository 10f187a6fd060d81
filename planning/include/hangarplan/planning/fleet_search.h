#pragma once
// One mission's earliest-arrival route through the hangar network against what is already reserved: a
// search over (hangar, pad, free gap of that pad) — safe intervals, as in SIPP (Phillips & Likhachev,
// 2011) — whose edges are the legs of the LegLibrary. A state is reached at its earliest time: the
// drone may wait on a pad while the pad stays free, never in the air. Each take-off waits at least
// for the charge to the target SOC the next leg sets (the charging strategy: DMCC's target, raised to
// what the leg needs), at a stop for min_stop_s if that is longer, and for as long as clears every reserved flight it would conflict with (the
// exact closest approach; the delay that clears a conflict computed by delay_past). The start pad is
// held from the release to the take-off, every stop from landing to take-off, the goal from landing for
// goal_dwell_s (or to the end), each with the turnaround after it.
//
// The states carry the SOC too. Which pad of a hangar a drone stands on does not change what it can
// do next, only until when that pad stays free: an arrival is dropped when another at the same hangar
// is no later, no emptier and free no shorter. The bound on the time still to go (layer_network.h:
// the legs' lower-bound flights and, between two legs, the least charge the pair needs) never
// overestimates, so the first arrival at the goal taken from the queue is the earliest. Legs are
// evaluated lazily: an edge is put into the queue with a lower bound (TimeToGoal's if settled, else
// the straight flight on, with no charging still to come) and its leg planned only when that entry
// comes out with its full bound; a landing in a later gap of a pad is only looked
// at once the earlier gap is out of the queue. No bound is below the start of the goal's first gap
// that can hold the stay there; of entries with the same bound the one with the least time still to
// go comes out first (a route that lands as the goal frees is found before the detours that could
// not land earlier either have their legs planned), then first in, first out, so the route does not
// depend on the heap, nor on which legs were planned before.
//
// Where the goal frees at a time no drone can land at (the one leaving it is still within the
// separation), every entry whose bound is below it shares its key, and the search must look at all of
// them (in a dense network, every hop round the city that the wait allows) before a later arrival
// comes out. Past exact_expansions such a search takes the earliest arrival at the goal it has found
// so far, if it has one (on 2 000 missions of the 100 km² dock network, 58 searches went past 50 000
// entries with one found: in 49 it was the earliest, in the others 14 s later on average and 60 s at
// most; one of them had given up at 500 000), and until it has one, the entries that fly to the goal
// (edges into it, landings on it) come out before the others.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hangarplan/planning/flight_index.h"
#include "hangarplan/planning/layer_network.h"
#include "hangarplan/planning/leg_library.h"
#include "hangarplan/planning/pad_reservations.h"

namespace hp {

struct RouteQuery {
  std::size_t owner = 0;  // the mission's index: its own holds do not count against it
  int start = 0, goal = 0;
  double release_s = 0.0;
  double deadline_s = 0.0;  // no arrival at the goal later than this
};

// A route in time: hangars, the pad of each stay, the legs, the take-off and landing of each leg.
struct TimedRoute {
  std::vector<int> hangars;  // start ... goal
  std::vector<int> pads;     // per hangar of the route
  std::vector<const PlannedLeg*> legs;
  std::vector<double> depart_s, arrive_s;  // per leg
};

// Why a search found nothing: the kind decides, the holders name who.
// too_late: no arrival by the deadline (the network may have no route at this layer at all: the
// caller tells that from the route planned alone).
enum class SearchFailure { none, start_pads_held, goal_pads_held, too_late, effort };

struct SearchResult {
  std::optional<TimedRoute> route;
  bool proven_earliest = true;  // route: false where the search took it past FleetSearchConfig::exact_expansions
  SearchFailure failure = SearchFailure::none;
  std::vector<std::size_t> holders;  // start_pads_held, goal_pads_held: the missions holding those pads
  std::size_t expansions = 0;
};

// May run on several threads at once for different missions, while nothing is added to `pads` and
// `flights` (the fleet pass searches missions ahead so). legs: the network's at the query's layer.
SearchResult earliest_route(const RouteQuery& query, const LayerNetwork& network, NetworkLegs& legs, const PadReservations& pads,
                            const FlightIndex& flights, const FleetSearchConfig& config);

// The earliest take-off at or after depart_s, and no later than latest_s, at which the leg flown
// from it meets no reserved flight (nothing if none).
std::optional<double> clear_departure(const PlannedLeg& leg, double depart_s, double latest_s, const FlightIndex& flights,
                                      const FleetSearchConfig& config);

}  // namespace hp
