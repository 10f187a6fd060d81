#pragma once
// LayerSpace over a real city at one altitude: the raster of the layer's obstacles (grown by the
// drone's clearance), where a segment is free iff it touches no grown cell (closed squares: a line
// between two occupied cells is a wall here, not a gap), and a lattice of lattice_m for the planners.

#include "hangarplan/geometry/layer_raster.h"
#include "hangarplan/planning/layer_space.h"

namespace hp {

class MeshLayerSpace final : public LayerSpace {
 public:
  MeshLayerSpace(LayerRaster raster, double altitude_m, double lattice_m);

  double altitude_m() const override { return altitude_m_; }
  Rect bounds() const override { return bounds_; }
  const Lattice& lattice() const override { return lattice_; }
  bool segment_free(Vec2 a, Vec2 b) const override;
  // Occupied raster cells (not grown) among those whose centres lie in r.
  double blocked_ratio(const Rect& r) const override;
  bool lattice_cell_blocked(LatticeIndex cell) const override;

  const LayerRaster& raster() const { return raster_; }

 private:
  LayerRaster raster_;
  double altitude_m_;
  Rect bounds_;
  Lattice lattice_;
  CellMask lattice_blocked_{1, 1};
};

}  // namespace hp
