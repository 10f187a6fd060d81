#include "hangarplan/planning/flight_index.h"

#include <algorithm>
#include <cmath>

namespace hp {
namespace {

Vec3 at(const SegmentMotion& m, double t) {
  if (!(m.t1 > m.t0)) return m.a;
  return m.a + ((t - m.t0) / (m.t1 - m.t0)) * (m.b - m.a);
}

std::uint64_t key_of(std::int64_t bin, std::int64_t cx, std::int64_t cy) {
  // 21 bits a field: bins of a minute span 4 years, cells of a km 2 000 km; wrapping only merges buckets.
  const auto field = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << 21) - 1); };
  return (field(bin) << 42) | (field(cx) << 21) | field(cy);
}

}  // namespace

FlightIndex::FlightIndex(const FleetRules& rules, double bin_s, double cell_m) : rules_(rules), bin_s_(bin_s), cell_m_(cell_m) {}

template <class F>
void FlightIndex::for_each_key(const SegmentMotion& m, double grow_m, F f) const {
  const auto first_bin = static_cast<std::int64_t>(std::floor(m.t0 / bin_s_));
  const auto last_bin = static_cast<std::int64_t>(std::floor(m.t1 / bin_s_));
  for (std::int64_t bin = first_bin; bin <= last_bin; ++bin) {
    Vec3 p = m.a, q = m.b;
    if (m.t1 > m.t0) {
      p = at(m, std::max(m.t0, static_cast<double>(bin) * bin_s_));
      q = at(m, std::min(m.t1, static_cast<double>(bin + 1) * bin_s_));
    }
    const auto lo_x = static_cast<std::int64_t>(std::floor((std::min(p.x, q.x) - grow_m) / cell_m_));
    const auto hi_x = static_cast<std::int64_t>(std::floor((std::max(p.x, q.x) + grow_m) / cell_m_));
    const auto lo_y = static_cast<std::int64_t>(std::floor((std::min(p.y, q.y) - grow_m) / cell_m_));
    const auto hi_y = static_cast<std::int64_t>(std::floor((std::max(p.y, q.y) + grow_m) / cell_m_));
    for (std::int64_t cx = lo_x; cx <= hi_x; ++cx)
      for (std::int64_t cy = lo_y; cy <= hi_y; ++cy) f(key_of(bin, cx, cy));
  }
}

void FlightIndex::add(const SegmentMotion& m) {
  const auto id = static_cast<std::uint32_t>(segments_.size());
  segments_.push_back(m);
  // The grown box is a hair wider than the separation, so that rounding never drops a neighbour.
  for_each_key(m, rules_.separation_m * (1.0 + 1e-9) + 1e-6, [&](std::uint64_t key) {
    auto& list = buckets_[key];
    if (list.empty() || list.back() != id) list.push_back(id);
  });
}

std::optional<FlightIndex::Conflict> FlightIndex::first_conflict(const SegmentMotion& m) const {
  // The candidates of every key, each once, tested in the order added: the first that conflicts is
  // the answer. The list is this thread's own, so that queries may run on several threads at once.
  thread_local std::vector<std::uint32_t> candidates;
  candidates.clear();
  auto collect = [&](std::uint64_t key) {
    const auto b = buckets_.find(key);
    if (b != buckets_.end()) candidates.insert(candidates.end(), b->second.begin(), b->second.end());
  };
  const double buffer = rules_.time_buffer_s;
  if (buffer > 0.0) {
    // Flown up to the buffer early or late, the motion may be anywhere on its segment at any time of
    // [t0 - buffer, t1 + buffer]: every key of that, a stationary motion over the segment's box.
    const auto first_bin = static_cast<std::int64_t>(std::floor((m.t0 - buffer) / bin_s_));
    const auto last_bin = static_cast<std::int64_t>(std::floor((m.t1 + buffer) / bin_s_));
    for (std::int64_t bin = first_bin; bin <= last_bin; ++bin) {
      const double mid = (static_cast<double>(bin) + 0.5) * bin_s_;  // a motion standing still is keyed by its box
      for_each_key({m.a, m.b, mid, mid}, 0.0, collect);
    }
  } else {
    for_each_key(m, 0.0, collect);
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (std::uint32_t id : candidates) {
    const SegmentMotion& r = segments_[id];
    if (r.t0 <= m.t1 + buffer && m.t0 - buffer <= r.t1)
      if (auto c = conflict_within_buffer(m, r, rules_)) return Conflict{r, c->encounter};
  }
  return std::nullopt;
}

}  // namespace hp
