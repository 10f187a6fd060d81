#pragma once
// The reserved flights of a fleet plan, indexed in space and time so that a new flight segment is
// checked against the few reserved segments near it rather than against all of them. Time is cut
// into bins of bin_s and the plane into square cells of cell_m; a reserved segment is listed, per
// bin it spans, in every cell that the part of it flown in that bin comes within separation_m of.
// A segment that conflicts with the query therefore shares a (bin, cell) with it: the index only
// narrows the candidates, and segment_conflict (exact) decides. With a time buffer in the rules, a
// query is a conflict if flown by any delay within the buffer it would be one (conflict_within_buffer):
// it is looked up over its segment's box in every bin of its times widened by the buffer. bin_s and
// cell_m change speed, never the answer. first_conflict may be called from several threads at once (not while add is).

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hangarplan/planning/fleet_check.h"

namespace hp {

class FlightIndex {
 public:
  explicit FlightIndex(const FleetRules& rules, double bin_s = 300.0, double cell_m = 3000.0);

  void add(const SegmentMotion& m);
  // The first reserved segment (in the order added) the motion conflicts with, and the conflict.
  struct Conflict {
    SegmentMotion reserved;
    Encounter encounter;
  };
  std::optional<Conflict> first_conflict(const SegmentMotion& m) const;
  std::size_t size() const { return segments_.size(); }

 private:
  // Calls f(key) for every (bin, cell) the motion's flown part touches, its box grown by grow_m.
  template <class F>
  void for_each_key(const SegmentMotion& m, double grow_m, F f) const;

  FleetRules rules_;
  double bin_s_, cell_m_;
  std::vector<SegmentMotion> segments_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> buckets_;
};

}  // namespace hp
