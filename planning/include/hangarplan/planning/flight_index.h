#pragma once
// The reserved flights of a fleet plan, indexed in space and time so that a new flight segment is
// checked against the few reserved segments near it rather than against all of them. Time is cut
// into bins of bin_s, the plane into square cells of cell_m and height into bands of the vertical
// separation (centred on its multiples, so that layers two separations apart share none). A reserved
// segment is listed, per bin it spans, in every (cell, band) that the part of it flown in that bin
// comes within the separations of: that part is cut into pieces no longer than a cell, each keyed by
// its box, so a long diagonal is not listed over the whole square it spans. A segment that conflicts
// with the query therefore shares a key with it: the index only narrows the candidates, and
// segment_conflict (exact) decides. With a time buffer in the rules, a query is a conflict if flown by
// any delay within the buffer it would be one (conflict_within_buffer): it is looked up over its
// segment in every bin of its times widened by the buffer. bin_s and cell_m change speed, never the
// answer: the constructor's (the defaults suit dense traffic of drones at 10-20 m/s: a bin is about
// the time to cross a cell) are where the index starts and its finest; as segments are added it
// makes them coarser where the traffic is sparse and back finer where it crowds (see add).
// first_conflict may be called from several threads at once (not while add is).

#include <cstdint>
#include <optional>
#include <vector>

#include "hangarplan/planning/fleet_check.h"

namespace hp {

class FlightIndex {
 public:
  explicit FlightIndex(const FleetRules& rules, double bin_s = 30.0, double cell_m = 400.0);

  void add(const SegmentMotion& m);
  // The first reserved segment (in the order added) the motion conflicts with, and the conflict.
  struct Conflict {
    SegmentMotion reserved;
    Encounter encounter;
  };
  std::optional<Conflict> first_conflict(const SegmentMotion& m) const;
  std::size_t size() const { return segments_.size(); }
  // The key sizes now (the constructor's, or coarser: see add).
  double bin_s() const { return bin_s_; }
  double cell_m() const { return cell_m_; }

 private:
  // Calls f(key) for every (bin, cell, band) the motion's flown part touches, its pieces' boxes grown
  // by grow_m across and grow_z_m up and down (a key may come more than once).
  template <class F>
  void for_each_key(const SegmentMotion& m, double grow_m, double grow_z_m, F f) const;
  template <class F>
  void for_each_key_of_part(Vec3 p, Vec3 q, std::int64_t bin, double grow_m, double grow_z_m, F f) const;

  // A segment in a bucket, with its times, so that a query passes over those of other times without
  // reading the segment; the bucket's entries are a list through next, the last listed first.
  struct Listed {
    double t0, t1;
    std::uint32_t id;
    std::uint32_t next;  // kNone: the bucket's first
  };
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  // The buckets: an open-addressing table (linear probing) of key to its last entry. A sparse plan
  // (1 000 missions over 400 km x 400 km) lists six million (key, segment) pairs, nearly each in a
  // bucket of its own: a node and a vector per bucket cost more than the searches.
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t last = kNone;  // kNone: empty
    std::uint32_t entries = 0;
  };
  void list(std::uint32_t id);  // the segment's entries, under every key it touches
  void relist(double scale);    // every segment listed anew with the bin and the cell scaled
  Slot& slot_of(std::uint64_t key);  // made if absent
  std::uint32_t last_listed(std::uint64_t key) const;

  FleetRules rules_;
  double first_bin_s_, bin_s_, cell_m_, band_m_;
  // add looks at the buckets every time the count of segments doubles from kFirstReview.
  static constexpr std::size_t kFirstReview = 4096;
  // Their crowding: the entries in an entry's bucket, on average over the entries.
  static constexpr double kCoarsenBelow = 2.0;
  static constexpr double kRefineAbove = 16.0;  // a step coarser crowds dense traffic about four times as much
  static constexpr double kMaxCoarsening = 64.0;
  std::size_t next_review_ = kFirstReview;
  std::vector<SegmentMotion> segments_;
  std::vector<Listed> listed_;
  std::vector<Slot> slots_;  // a power of two long, at most half full
  std::size_t used_ = 0;
  std::uint64_t squares_ = 0;  // the sum over the buckets of their entries squared
};

}  // namespace hp
