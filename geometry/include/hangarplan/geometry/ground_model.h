#pragma once
// The ground under a city model, per square column: the surface the layers are measured from and the
// pads stand on. A column's height is that of the highest ground triangle over its centre; a column
// with none (under a building, or where the model has no data) takes the height of the nearest
// column that has one (breadth first, ties to the first in row order); a model with no ground
// triangle at all stands on the plane through its lowest point.

#include <cstdint>
#include <utility>
#include <vector>

#include "hangarplan/geometry/triangle_mesh.h"
#include "hangarplan/geometry/vec.h"

namespace hp {

// What covers a column's centre: nothing (no data), ground on top, water on top, or only obstacles
// (a building's footprint: its floor or roof, no ground).
enum class GroundCover : std::uint8_t { none, land, water, covered };

struct GroundModel {
  Vec2 origin;  // planning frame: south-west corner of column (0, 0)
  double cell_m = 1.0;
  int cols = 0, rows = 0;
  bool from_classes = false;     // false: no ground triangle, the plane through the lowest point
  std::vector<float> height_m;   // row-major, planning frame
  std::vector<GroundCover> cover;
  std::vector<std::uint16_t> top_class;  // the class (of the solid mesh) of the highest triangle over the centre; with cover none: 0

  // The column holding p, clamped to the raster.
  double height_at(Vec2 p) const { return height_m[index(p)]; }
  // none outside the raster.
  GroundCover cover_at(Vec2 p) const;
  std::uint16_t top_class_at(Vec2 p) const { return top_class[index(p)]; }
  // The lowest and highest height of the columns that meet r (clamped to the raster).
  std::pair<double, double> range(const Rect& r) const;
  // The share of the columns with this cover, in [0, 1].
  double share(GroundCover c) const;

 private:
  std::size_t index(Vec2 p) const;
};

// A model over area without its columns' contents: its origin, cell and shape, known before it is
// built. A model takes 7 bytes a column, and 4 more while it is built.
GroundModel ground_model_shape(const Rect& area, double cell_m);
inline constexpr std::size_t kGroundBytesPerColumn = sizeof(float) + sizeof(GroundCover) + sizeof(std::uint16_t);
inline constexpr std::size_t kGroundBuildBytesPerColumn = sizeof(float);

// area: the planning-frame rectangle to cover. ground_class / water_class: per class of solid.
GroundModel build_ground_model(const TriangleMesh& solid, const std::vector<bool>& ground_class, const std::vector<bool>& water_class,
                               const Rect& area, double cell_m);

}  // namespace hp
