#include "hangarplan/planning/lattice_moves.h"

#include "hangarplan/geometry/parallel.h"
#include "hangarplan/planning/layer_space.h"

namespace hp {

LatticeMoves::LatticeMoves(const LayerSpace& space) {
  const Lattice& lattice = space.lattice();
  const int nx = lattice.nx, ny = lattice.ny;
  bits_.assign(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1), 0);
  // Row j tests the four moves that point up or east from it (E, NE, N, NW), and sets each one's
  // reverse on the point it reaches: rows j and j + 1 only, so rows are split between threads in
  // two rounds (even rows, then odd) and no two threads write one byte.
  for (int parity = 0; parity < 2; ++parity)
    parallel_for(static_cast<std::size_t>((ny + 1 - parity + 1) / 2), 0, [&](std::size_t r) {
      const int j = static_cast<int>(2 * r) + parity;
      for (int i = 0; i <= nx; ++i) {
        const LatticeIndex k{i, j};
        for (int d = 0; d < 4; ++d) {
          const LatticeIndex m{i + kLatticeMoves[d].i, j + kLatticeMoves[d].j};
          if (!lattice.contains(m) || !space.segment_free(lattice.point(k), lattice.point(m))) continue;
          bits_[static_cast<std::size_t>(lattice.key(k))] |= static_cast<std::uint8_t>(1u << d);
          bits_[static_cast<std::size_t>(lattice.key(m))] |= static_cast<std::uint8_t>(1u << (d + 4));
        }
      }
    });
}

LayerSpace::MovesCache::MovesCache() = default;
LayerSpace::MovesCache::~MovesCache() = default;

const LatticeMoves& LayerSpace::lattice_moves() const {
  std::call_once(moves_->built, [&] { moves_->moves = std::make_unique<const LatticeMoves>(*this); });
  return *moves_->moves;
}

}  // namespace hp
