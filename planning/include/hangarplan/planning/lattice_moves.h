#pragma once
// The free unit moves of a layer's lattice: for every lattice point, which of its eight neighbours
// (E, NE, N, NW, W, SW, S, SE) the layer's own segment test lets it reach. A lattice search asks the
// same short segments again and again; the table asks each once, so that a search's step is a bit
// test. Built on every core, the same bits as on one.

#include <cstdint>
#include <vector>

#include "hangarplan/planning/lattice.h"

namespace hp {

class LayerSpace;

// The eight unit moves, in the order of their bits.
inline constexpr LatticeIndex kLatticeMoves[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

class LatticeMoves {
 public:
  // Every move tested with space.segment_free (each segment once: a move and its reverse share it).
  explicit LatticeMoves(const LayerSpace& space);

  // Bit d set iff the move kLatticeMoves[d] from the point with key k is free (never off the lattice).
  std::uint8_t free_moves(std::int64_t k) const { return bits_[static_cast<std::size_t>(k)]; }
  // What a table over a lattice of that many points takes.
  static std::size_t bytes(std::int64_t points) { return static_cast<std::size_t>(points); }

 private:
  std::vector<std::uint8_t> bits_;
};

}  // namespace hp
