#include "hangarplan/geometry/voxel_columns.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>

#include "hangarplan/geometry/byte_codec.h"

namespace hp {
namespace {

constexpr int kKeyCount = 1 << 16;  // octomap's keys: 16 bits per axis, 0 at -32768 voxels
constexpr std::string_view kMagic = "hangarplan-voxel-index/1";

// The tree walked column block by column block (x and y halved at each depth, z kept whole), so
// each column's runs come out in z order in one pass. An entry is a node at the current depth or
// an occupied leaf above it, carried down as a run over every column it covers. FCL's rule
// (fcl/geometry/octree/octree-inl.h, octree_solver-inl.h): a node counts iff its log-odds reach the
// tree's occupancy threshold; FCL never enters a node that does not, and reports only such leaves.
struct Entry {
  const octomap::OcTreeNode* node;  // null for a carried run
  int z, size;                      // z key of the low face, edge in voxels
};

struct ColumnWalk {
  const octomap::OcTree& tree;
  float threshold;
  std::vector<std::vector<Entry>> level;  // one buffer per depth, reused
  std::vector<std::array<std::uint32_t, 4>> columns;  // x, y, first run, end of runs
  std::vector<VoxelColumns::Run>& runs;

  bool counts(const octomap::OcTreeNode* n) const { return n->getLogOdds() >= threshold; }

  void descend(int depth, int x, int y, int size) {
    const std::vector<Entry>& set = level[depth];
    if (size == 1) {
      const auto first = static_cast<std::uint32_t>(runs.size());
      for (const Entry& e : set) {
        const auto lo = static_cast<std::uint16_t>(e.z), hi = static_cast<std::uint16_t>(e.z + e.size - 1);
        if (runs.size() > first && lo <= runs.back().hi + 1)
          runs.back().hi = hi;
        else
          runs.push_back({lo, hi});
      }
      columns.push_back({static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), first, static_cast<std::uint32_t>(runs.size())});
      return;
    }
    const int half = size / 2;
    std::vector<Entry>& next = level[depth + 1];
    for (unsigned quadrant = 0; quadrant < 4; ++quadrant) {  // octomap's child index: bit 0 x, bit 1 y, bit 2 z
      next.clear();
      for (const Entry& e : set) {
        if (!e.node || !tree.nodeHasChildren(e.node)) {
          next.push_back({nullptr, e.z, e.size});
          continue;
        }
        for (unsigned up = 0; up < 2; ++up) {
          const unsigned child = quadrant | up << 2;
          if (!tree.nodeChildExists(e.node, child)) continue;
          const octomap::OcTreeNode* c = tree.getNodeChild(e.node, child);
          if (counts(c)) next.push_back({c, e.z + static_cast<int>(up) * half, half});
        }
      }
      if (!next.empty()) descend(depth + 1, x + (quadrant & 1 ? half : 0), y + (quadrant & 2 ? half : 0), half);
    }
  }
};

}  // namespace

VoxelColumns::VoxelColumns(const octomap::OcTree& tree) : resolution_m_(tree.getResolution()) {
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root || root->getLogOdds() < tree.getOccupancyThresLog()) return;
  std::vector<Run> morton_runs;  // in the walk's order
  ColumnWalk walk{tree, tree.getOccupancyThresLog(), std::vector<std::vector<Entry>>(17), {}, morton_runs};
  walk.level[0].push_back({root, 0, kKeyCount});
  walk.descend(0, 0, 0, kKeyCount);
  if (walk.columns.empty()) return;

  int x1 = 0, y1 = 0;
  x0_ = y0_ = kKeyCount;
  for (const auto& c : walk.columns) {
    x0_ = std::min(x0_, static_cast<int>(c[0]));
    y0_ = std::min(y0_, static_cast<int>(c[1]));
    x1 = std::max(x1, static_cast<int>(c[0]) + 1);
    y1 = std::max(y1, static_cast<int>(c[1]) + 1);
  }
  nx_ = x1 - x0_;
  ny_ = y1 - y0_;
  // Row-major order, so that a row's stretch of columns has one range of runs.
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  auto index = [&](const std::array<std::uint32_t, 4>& c) { return static_cast<std::size_t>(c[1] - y0_) * nx_ + (c[0] - x0_); };
  for (const auto& c : walk.columns) count[index(c) + 1] = c[3] - c[2];
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  runs_.resize(morton_runs.size());
  for (const auto& c : walk.columns) std::copy(morton_runs.begin() + c[2], morton_runs.begin() + c[3], runs_.begin() + count[index(c)]);
  first_run_ = std::move(count);
}

int VoxelColumns::key(double voxels) const {
  return static_cast<int>(std::clamp(voxels + kKeyOrigin, -1.0, static_cast<double>(kKeyCount)));
}

bool VoxelColumns::any_occupied(Vec3 lo, Vec3 hi) const {
  const int xa = std::max(lowest_key(lo.x), x0_) - x0_, xb = std::min(highest_key(hi.x), x0_ + nx_ - 1) - x0_;
  const int ya = std::max(lowest_key(lo.y), y0_) - y0_, yb = std::min(highest_key(hi.y), y0_ + ny_ - 1) - y0_;
  const int za = std::max(lowest_key(lo.z), 0), zb = std::min(highest_key(hi.z), kKeyCount - 1);
  if (xa > xb || ya > yb || za > zb) return false;
  for (int y = ya; y <= yb; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * nx_;
    const std::uint32_t end = first_run_[row + xb + 1];
    if (first_run_[row + xa] == end) continue;  // no runs at all in this stretch of the row
    for (int x = xa; x <= xb; ++x)
      if (column_meets(row + x, za, zb)) return true;
  }
  return false;
}

bool VoxelColumns::occupied_at(Vec3 p) const {
  const int x = key(std::floor(p.x / resolution_m_)) - x0_, y = key(std::floor(p.y / resolution_m_)) - y0_,
            z = key(std::floor(p.z / resolution_m_));
  return x >= 0 && y >= 0 && x < nx_ && y < ny_ && column_meets(static_cast<std::size_t>(y) * nx_ + x, z, z);
}

std::string VoxelColumns::serialize() const {
  std::string out(kMagic);
  bytes::put(out, resolution_m_);
  for (std::int32_t v : {x0_, y0_, nx_, ny_}) bytes::put(out, v);
  bytes::put(out, std::uint64_t{runs_.size()});
  out.append(reinterpret_cast<const char*>(first_run_.data()), first_run_.size() * sizeof(std::uint32_t));
  if (!runs_.empty()) out.append(reinterpret_cast<const char*>(runs_.data()), runs_.size() * sizeof(Run));
  return out;
}

std::optional<VoxelColumns> VoxelColumns::deserialize(std::string_view in) {
  if (in.substr(0, kMagic.size()) != kMagic) return std::nullopt;
  std::size_t at = kMagic.size();
  VoxelColumns v;
  std::int32_t x0 = 0, y0 = 0, nx = 0, ny = 0;
  std::uint64_t runs = 0;
  if (!bytes::get(in, at, v.resolution_m_) || !bytes::get(in, at, x0) || !bytes::get(in, at, y0) || !bytes::get(in, at, nx) ||
      !bytes::get(in, at, ny) || !bytes::get(in, at, runs))
    return std::nullopt;
  // Columns within octomap's keys, and exactly the bytes the counts say.
  if (!(v.resolution_m_ > 0.0 && std::isfinite(v.resolution_m_)) || x0 < 0 || y0 < 0 || nx < 0 || ny < 0 || nx > kKeyCount - x0 ||
      ny > kKeyCount - y0 || (nx == 0) != (ny == 0))
    return std::nullopt;
  const std::uint64_t columns = static_cast<std::uint64_t>(nx) * static_cast<std::uint64_t>(ny);
  const std::uint64_t left = in.size() - at;
  if (runs > left / sizeof(Run) || columns + 1 > left / sizeof(std::uint32_t) ||
      (columns + 1) * sizeof(std::uint32_t) + runs * sizeof(Run) != left)
    return std::nullopt;
  v.x0_ = x0, v.y0_ = y0, v.nx_ = nx, v.ny_ = ny;
  v.first_run_.resize(columns + 1);
  v.runs_.resize(runs);
  std::memcpy(v.first_run_.data(), in.data() + at, v.first_run_.size() * sizeof(std::uint32_t));
  if (!v.runs_.empty())  // (an empty vector's data() may be null, which memcpy may not be given)
    std::memcpy(v.runs_.data(), in.data() + at + v.first_run_.size() * sizeof(std::uint32_t), v.runs_.size() * sizeof(Run));
  if (v.first_run_.front() != 0 || v.first_run_.back() != runs) return std::nullopt;
  if (!std::is_sorted(v.first_run_.begin(), v.first_run_.end())) return std::nullopt;
  for (std::size_t c = 0; c < columns; ++c)
    for (std::uint32_t r = v.first_run_[c]; r < v.first_run_[c + 1]; ++r)
      if (v.runs_[r].lo > v.runs_[r].hi || (r > v.first_run_[c] && v.runs_[r].lo <= v.runs_[r - 1].hi)) return std::nullopt;
  return v;
}

}  // namespace hp
