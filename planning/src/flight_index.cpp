#include "hangarplan/planning/flight_index.h"

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/rng.h"

namespace hp {
namespace {

Vec3 at(const SegmentMotion& m, double t) {
  if (!(m.t1 > m.t0)) return m.a;
  return m.a + ((t - m.t0) / (m.t1 - m.t0)) * (m.b - m.a);
}

std::uint64_t key_of(std::int64_t bin, std::int64_t cx, std::int64_t cy, std::int64_t band) {
  // Two keys that hash alike only share a bucket: more candidates, the same answer.
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
  return mix64(u(bin) * 0x9E3779B97F4A7C15ULL ^ mix64(u(cx) * 0xC2B2AE3D27D4EB4FULL ^ mix64(u(cy) * 0x165667B19E3779F9ULL ^ u(band))));
}

std::int64_t floor_of(double v) { return static_cast<std::int64_t>(std::floor(v)); }

double hair(double d) { return d * (1.0 + 1e-9) + 1e-6; }

}  // namespace

FlightIndex::FlightIndex(const FleetRules& rules, double bin_s, double cell_m)
    : rules_(rules), first_bin_s_(bin_s), bin_s_(bin_s), cell_m_(cell_m), band_m_(std::max(rules.vertical_separation_m, 1.0)), slots_(1024) {}

FlightIndex::Slot& FlightIndex::slot_of(std::uint64_t key) {
  if (2 * (used_ + 1) > slots_.size()) {
    std::vector<Slot> old(2 * slots_.size());
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.last != kNone) {
        std::size_t i = s.key & (slots_.size() - 1);
        while (slots_[i].last != kNone) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = s;
      }
  }
  std::size_t i = key & (slots_.size() - 1);  // keys are mixed already
  while (slots_[i].last != kNone && slots_[i].key != key) i = (i + 1) & (slots_.size() - 1);
  if (slots_[i].last == kNone) {
    slots_[i].key = key;
    ++used_;
  }
  return slots_[i];
}

std::uint32_t FlightIndex::last_listed(std::uint64_t key) const {
  std::size_t i = key & (slots_.size() - 1);
  while (slots_[i].last != kNone) {
    if (slots_[i].key == key) return slots_[i].last;
    i = (i + 1) & (slots_.size() - 1);
  }
  return kNone;
}

template <class F>
void FlightIndex::for_each_key_of_part(Vec3 p, Vec3 q, std::int64_t bin, double grow_m, double grow_z_m, F f) const {
  const double across = std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));  // a count of pieces: no need of hypot's care
  const auto pieces = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(across / cell_m_)));
  Vec3 u = p;
  for (std::int64_t i = 1; i <= pieces; ++i) {
    const Vec3 v = i == pieces ? q : p + (static_cast<double>(i) / static_cast<double>(pieces)) * (q - p);
    const auto lo_x = floor_of((std::min(u.x, v.x) - grow_m) / cell_m_), hi_x = floor_of((std::max(u.x, v.x) + grow_m) / cell_m_);
    const auto lo_y = floor_of((std::min(u.y, v.y) - grow_m) / cell_m_), hi_y = floor_of((std::max(u.y, v.y) + grow_m) / cell_m_);
    const auto lo_z = floor_of((std::min(u.z, v.z) - grow_z_m) / band_m_ + 0.5), hi_z = floor_of((std::max(u.z, v.z) + grow_z_m) / band_m_ + 0.5);
    for (std::int64_t cx = lo_x; cx <= hi_x; ++cx)
      for (std::int64_t cy = lo_y; cy <= hi_y; ++cy)
        for (std::int64_t cz = lo_z; cz <= hi_z; ++cz) f(key_of(bin, cx, cy, cz));
    u = v;
  }
}

template <class F>
void FlightIndex::for_each_key(const SegmentMotion& m, double grow_m, double grow_z_m, F f) const {
  const auto first_bin = floor_of(m.t0 / bin_s_);
  const auto last_bin = floor_of(m.t1 / bin_s_);
  for (std::int64_t bin = first_bin; bin <= last_bin; ++bin) {
    if (!(m.t1 > m.t0)) {
      for_each_key_of_part(m.a, m.b, bin, grow_m, grow_z_m, f);
      continue;
    }
    const Vec3 p = at(m, std::max(m.t0, static_cast<double>(bin) * bin_s_));
    const Vec3 q = at(m, std::min(m.t1, static_cast<double>(bin + 1) * bin_s_));
    for_each_key_of_part(p, q, bin, grow_m, grow_z_m, f);
  }
}

void FlightIndex::add(const SegmentMotion& m) {
  segments_.push_back(m);
  list(static_cast<std::uint32_t>(segments_.size() - 1));
  if (segments_.size() < next_review_) return;
  next_review_ *= 2;
  // Sparse traffic lists nearly every (key, segment) in a bucket of its own: its many keys cost time
  // and memory and narrow nothing more, and coarser keys (a bucket twice the time and four times the
  // area) cost less. Dense traffic crowds the buckets, and finer keys (down to the constructor's)
  // narrow more. Every review may go either way, so early traffic does not decide the sizes for good.
  // How crowded is the bucket of an entry, on average (so that a rush among sparse traffic counts
  // for what its queries meet, not for its few buckets).
  const auto crowding = [&] { return static_cast<double>(squares_) / static_cast<double>(listed_.size()); };
  if (crowding() < kCoarsenBelow) {
    while (crowding() < kCoarsenBelow && bin_s_ < kMaxCoarsening * first_bin_s_) relist(2.0);
  } else {
    while (crowding() > kRefineAbove && bin_s_ > first_bin_s_) relist(0.5);
  }
}

void FlightIndex::relist(double scale) {
  bin_s_ *= scale;
  cell_m_ *= scale;
  listed_.clear();
  slots_.assign(1024, Slot{});
  used_ = 0;
  squares_ = 0;
  for (std::size_t id = 0; id < segments_.size(); ++id) list(static_cast<std::uint32_t>(id));
}

void FlightIndex::list(std::uint32_t id) {
  // The grown boxes are a hair wider than the separations, so that rounding never drops a neighbour.
  const SegmentMotion& m = segments_[id];
  for_each_key(m, hair(rules_.separation_m), hair(rules_.vertical_separation_m), [&](std::uint64_t key) {
    Slot& slot = slot_of(key);
    if (slot.last != kNone && listed_[slot.last].id == id) return;
    listed_.push_back({m.t0, m.t1, id, slot.last});
    slot.last = static_cast<std::uint32_t>(listed_.size() - 1);
    squares_ += 2 * std::uint64_t{slot.entries} + 1;  // (n + 1)^2 - n^2
    ++slot.entries;
  });
}

std::optional<FlightIndex::Conflict> FlightIndex::first_conflict(const SegmentMotion& m) const {
  // The candidates of every key, each once, tested in the order added: the first that conflicts is
  // the answer. The lists are this thread's own, so that queries may run on several threads at once.
  thread_local std::vector<std::uint64_t> keys;
  thread_local std::vector<std::uint32_t> candidates;
  keys.clear();
  candidates.clear();
  auto note = [&](std::uint64_t key) { keys.push_back(key); };
  const double buffer = rules_.time_buffer_s;
  if (buffer > 0.0) {
    // Flown up to the buffer early or late, the motion may be anywhere on its segment at any time of
    // [t0 - buffer, t1 + buffer]: every key of that, a motion standing still over the whole segment.
    const auto first_bin = floor_of((m.t0 - buffer) / bin_s_);
    const auto last_bin = floor_of((m.t1 + buffer) / bin_s_);
    for (std::int64_t bin = first_bin; bin <= last_bin; ++bin) for_each_key_of_part(m.a, m.b, bin, 0.0, 0.0, note);
  } else {
    for_each_key(m, 0.0, 0.0, note);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  for (std::uint64_t key : keys)
    for (std::uint32_t at = last_listed(key); at != kNone; at = listed_[at].next) {
      const Listed& e = listed_[at];
      if (e.t0 <= m.t1 + buffer && m.t0 - buffer <= e.t1) candidates.push_back(e.id);
    }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  // Boxes a separation apart never conflict, at any time or delay (as conflict_delays tests first;
  // a hair more, so that rounding never drops a pair the exact test would find).
  const double S = hair(rules_.separation_m), V = hair(rules_.vertical_separation_m);
  const Vec3 lo{std::min(m.a.x, m.b.x) - S, std::min(m.a.y, m.b.y) - S, std::min(m.a.z, m.b.z) - V};
  const Vec3 hi{std::max(m.a.x, m.b.x) + S, std::max(m.a.y, m.b.y) + S, std::max(m.a.z, m.b.z) + V};
  for (std::uint32_t id : candidates) {
    const SegmentMotion& r = segments_[id];
    if (std::max(r.a.x, r.b.x) <= lo.x || std::min(r.a.x, r.b.x) >= hi.x || std::max(r.a.y, r.b.y) <= lo.y || std::min(r.a.y, r.b.y) >= hi.y ||
        std::max(r.a.z, r.b.z) <= lo.z || std::min(r.a.z, r.b.z) >= hi.z)
      continue;
    if (auto c = conflict_within_buffer(m, r, rules_)) return Conflict{r, c->encounter};
  }
  return std::nullopt;
}

}  // namespace hp
