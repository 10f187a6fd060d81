#pragma once
// The occupied voxels of an octree as z intervals per (x, y) column, in the tree's own frame. It
// holds exactly the leaves FCL can report a contact with: FCL descends only through nodes at or
// over the occupancy threshold and reports only such leaves, and this index is built by the same
// rule. So "no occupied voxel meets this box" here means FCL cannot find a contact inside the box,
// and "this point lies in an occupied voxel" means any capsule around the point touches one.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hangarplan/geometry/vec.h"

namespace octomap {
class OcTree;
}

namespace hp {

class VoxelColumns {
 public:
  VoxelColumns() = default;  // no occupied voxel
  explicit VoxelColumns(const octomap::OcTree& tree);

  // Does an occupied (closed) voxel meet the closed box [lo, hi]? Tree frame, metres.
  bool any_occupied(Vec3 lo, Vec3 hi) const;
  // Is the voxel that holds p occupied? (A point on a voxel face belongs to one of its two voxels.)
  bool occupied_at(Vec3 p) const;

  // f(lo, hi) with the footprint (tree frame, metres) of every column that holds an occupied voxel
  // meeting the closed band z_lo..z_hi, row by row.
  template <class F>
  void for_each_column_meeting(double z_lo, double z_hi, F&& f) const;
  // The same with a band per column: band(lo, hi) gives the pair z_lo, z_hi for the column's footprint.
  template <class Band, class F>
  void for_each_column_meeting_band(Band&& band, F&& f) const;

  // The index as bytes (a tile's ".idx" cache entry) and back: none unless the bytes are an index
  // this version wrote, checked whole (every column's runs sorted and apart), so that a damaged
  // entry is rebuilt rather than believed. serialize(deserialize(b)) == b.
  std::string serialize() const;
  static std::optional<VoxelColumns> deserialize(std::string_view bytes);

  double resolution_m() const { return resolution_m_; }
  std::size_t intervals() const { return runs_.size(); }
  std::size_t bytes() const { return runs_.size() * sizeof(Run) + first_run_.size() * sizeof(std::uint32_t); }

  struct Run {  // voxel keys lo..hi along z, both included
    std::uint16_t lo, hi;
  };

 private:
  static constexpr int kKeyOrigin = 1 << 15;  // octomap's key of the voxel at the origin
  int key(double voxels) const;  // a key from a whole number of voxels off the origin, clamped to -1..65536
  // Voxel k spans [k, k + 1] resolutions: the keys of the closed voxels that meet [lo, hi] along an axis.
  int lowest_key(double lo_m) const { return key(std::ceil(lo_m / resolution_m_) - 1.0); }
  int highest_key(double hi_m) const { return key(std::floor(hi_m / resolution_m_)); }
  // Does column c (row-major index) hold an occupied voxel with a z key in za..zb?
  bool column_meets(std::size_t c, int za, int zb) const {
    for (std::uint32_t r = first_run_[c], e = first_run_[c + 1]; r < e && runs_[r].lo <= zb; ++r)
      if (runs_[r].hi >= za) return true;
    return false;
  }

  double resolution_m_ = 1.0;
  int x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;  // the columns cover keys x0_..x0_+nx_-1, y0_..y0_+ny_-1
  std::vector<std::uint32_t> first_run_{0};  // column (x, y) holds runs first_run_[c]..first_run_[c+1]-1, sorted, disjoint
  std::vector<Run> runs_;
};

template <class F>
void VoxelColumns::for_each_column_meeting(double z_lo, double z_hi, F&& f) const {
  for_each_column_meeting_band([&](Vec2, Vec2) { return std::pair<double, double>{z_lo, z_hi}; }, f);
}

template <class Band, class F>
void VoxelColumns::for_each_column_meeting_band(Band&& band, F&& f) const {
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
      if (first_run_[c] == first_run_[c + 1]) continue;
      const double x0 = (x + x0_ - kKeyOrigin) * resolution_m_, y0 = (y + y0_ - kKeyOrigin) * resolution_m_;
      const Vec2 lo{x0, y0}, hi{x0 + resolution_m_, y0 + resolution_m_};
      const auto [z_lo, z_hi] = band(lo, hi);
      if (column_meets(c, lowest_key(z_lo), highest_key(z_hi))) f(lo, hi);
    }
}

}  // namespace hp
