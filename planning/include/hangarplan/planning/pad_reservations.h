#pragma once
// What the missions planned so far hold of the hangars' pads: per hangar and pad, the times it is held,
// [from, to + turnaround) (to = infinity for a drone parked at its goal), with whose mission; with a
// time buffer, each hold widened by it on both sides, so that a stay fitted between them stays clear
// with either mission up to the buffer early or late. A pad's free gaps between those holds are the
// safe intervals the fleet search (fleet_search.h) lands in.
// Hangars are indices into the world's hangars. The const queries may run on several threads at once
// (not while hold or release does).

#include <cstddef>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hangarplan/planning/hangar_graph.h"

namespace hp {

class PadReservations {
 public:
  PadReservations(const std::vector<Hangar>& hangars, double turnaround_s, double buffer_s);

  struct Hold {
    double from_s = 0.0;                                       // less the buffer
    double until_s = std::numeric_limits<double>::infinity();  // to_s + turnaround and the buffer, or infinity
    std::size_t owner = 0;
  };
  // A free stretch of a pad: a stay [from, to) fits iff from_s <= from and to + turnaround <= until_s.
  struct Gap {
    double from_s = -std::numeric_limits<double>::infinity();
    double until_s = std::numeric_limits<double>::infinity();
  };

  int pads(int hangar) const { return static_cast<int>(pads_[static_cast<std::size_t>(hangar)].size()); }
  double turnaround_s() const { return turnaround_s_; }
  // The free gaps of a pad, in time order, the owner's own holds not counted.
  std::vector<Gap> gaps(int hangar, int pad, std::size_t owner) const;
  // The gap of the pad that holds the instant t (a stay may start there), if any.
  std::optional<Gap> gap_at(int hangar, int pad, double t, std::size_t owner) const;
  // Whether the pad is free over the stay [from, to) (to none: to the end), its turnaround included.
  bool pad_free(int hangar, int pad, double from_s, std::optional<double> to_s, std::size_t owner) const;
  // The first pad of the hangar free over the stay [from, to) (to none: to the end), if any.
  std::optional<int> free_pad(int hangar, double from_s, std::optional<double> to_s, std::size_t owner) const;
  // When the earliest of the hangar's pads is free again after `from_s` for a stay that long (infinity: never).
  double free_again_s(int hangar, double from_s, std::optional<double> length_s, std::size_t owner) const;
  // The missions whose holds on the hangar's pads overlap [from, until), in order, each once.
  std::vector<std::size_t> holders(int hangar, double from_s, double until_s, std::size_t owner) const;

  void hold(int hangar, int pad, double from_s, std::optional<double> to_s, std::size_t owner);
  // Drops every hold of the owner's.
  void release(std::size_t owner);
  // Every hold of `from`'s, owned by `to` from now on (which holds nothing yet).
  void transfer(std::size_t from, std::size_t to);

 private:
  double turnaround_s_, buffer_s_;
  std::vector<std::vector<std::vector<Hold>>> pads_;  // per hangar, per pad: holds in order of from_s
  std::unordered_map<std::size_t, std::vector<std::pair<int, int>>> held_by_;  // per owner (any number): (hangar, pad) it holds
};

}  // namespace hp
