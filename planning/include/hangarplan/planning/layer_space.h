#pragma once
// LayerSpace: the 2-D free space at one altitude layer. It is all that a planner sees of the world
// (as OMPL planners see only a validity checker): bounds, the lattice to move on, the segment test and
// the obstacle density of a rectangle. Grid and mesh worlds each implement it.

#include <memory>
#include <mutex>
#include <vector>

#include "hangarplan/geometry/vec.h"
#include "hangarplan/planning/lattice.h"

namespace hp {

class LatticeMoves;

class LayerSpace {
 public:
  virtual ~LayerSpace() = default;

  // Above the layer's reference (the datum, or a mesh world's ground: flight_surface.h).
  virtual double altitude_m() const = 0;
  // The points a horizontal path is flown through at this layer; by default at altitude_m above z = 0.
  virtual std::vector<Vec3> flown(const std::vector<Vec2>& path) const;
  virtual Rect bounds() const = 0;
  virtual const Lattice& lattice() const = 0;
  // True iff the horizontal segment a-b at this altitude is free of obstacles.
  virtual bool segment_free(Vec2 a, Vec2 b) const = 0;
  // Share of the rectangle that is blocked at this altitude, in [0, 1].
  virtual double blocked_ratio(const Rect& r) const = 0;
  // Whether the lattice cell with lower-left corner `cell` holds any obstacle (its corners are then
  // the points where a shortest path may bend).
  virtual bool lattice_cell_blocked(LatticeIndex cell) const = 0;

  // The lattice's free unit moves (lattice_moves.h), built from segment_free when first asked for and
  // kept while the space lives. May be called from several threads at once: one builds it, the others
  // wait for it.
  const LatticeMoves& lattice_moves() const;

 private:
  struct MovesCache {
    std::once_flag built;
    std::unique_ptr<const LatticeMoves> moves;
    MovesCache();
    ~MovesCache();
  };
  // Shared by copies of the space, which answer the same.
  std::shared_ptr<MovesCache> moves_ = std::make_shared<MovesCache>();
};

}  // namespace hp
