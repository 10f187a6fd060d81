#pragma once
// The surface a mesh world's layer is flown on, when its layers are measured above the ground
// (layers_reference "ground"; over the datum a layer is the plane z = altitude): the ground smoothed
// into a surface a drone can follow. On a grid of nodes step_m apart, each node is the highest ground
// within one step of it plus the altitude, rounded up to a whole metre, but never more than the
// ceiling above the lowest ground within that step (rounded down); between nodes the surface is
// bilinear. (The whole metres make ground that varies by less than one a level flight.) A path is flown on it through the points
// where it crosses the grid's lines; between two such points the flown segment stays within the
// heights of its cell's nodes, and every node around a cell bounds the ground in the cell, so
//   - the layer keeps at least its altitude above the ground under it (except where the ceiling
//     holds it lower: the top layer over ground that rises steeply within a step), and
//   - it is never above the ceiling over the ground under it;
// range() bounds every flown segment over a rectangle, which is what the layer rasters are built by.

#include <utility>
#include <vector>

#include "hangarplan/geometry/ground_model.h"
#include "hangarplan/geometry/vec.h"

namespace hp {

class FlightSurface {
 public:
  FlightSurface(const GroundModel& ground, double step_m, double altitude_m, double ceiling_m);

  double height_at(Vec2 p) const;
  // The lowest and highest node of the grid cells that r meets.
  std::pair<double, double> range(const Rect& r) const;
  // The path on the surface, split where it crosses the grid's lines; a split point is kept only
  // where the surface bends under it (over flat ground the path keeps its own points).
  std::vector<Vec3> lift(const std::vector<Vec2>& path) const;
  double step_m() const { return step_; }
  // What a surface over that ground takes (known before it is made).
  static std::size_t bytes_over(const GroundModel& ground_shape, double step_m);

 private:
  double node(int i, int j) const { return z_[static_cast<std::size_t>(j) * nx_ + i]; }

  Vec2 origin_;
  double step_ = 0.0;
  int nx_ = 0, ny_ = 0;  // nodes
  std::vector<double> z_;
  bool level_ = false;  // every node at one height (flat ground): range() needs no search
};

}  // namespace hp
