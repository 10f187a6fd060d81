#include "hangarplan/planning/leg_store.h"

#include <cstdio>

#include "hangarplan/geometry/byte_codec.h"
#include "hangarplan/geometry/rng.h"

namespace hp {
namespace {

constexpr std::string_view kMagic = "hangarplan.legs/2";
// The store's own bytes vouch for its legs' verdicts (a stored leg is not checked again until it is
// flown): a damaged byte anywhere fails the sum.
std::uint64_t sum_of(std::string_view bytes) { return hash_name(bytes); }
// Bounds a damaged count must not get past before anything is allocated.
constexpr std::uint64_t kMaxLegs = 100000000, kMaxWaypoints = 1000000, kMaxText = 4096;

void put_text(std::string& out, const std::string& s) {
  bytes::put(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

bool get_text(std::string_view in, std::size_t& at, std::string& s) {
  std::uint32_t n = 0;
  if (!bytes::get(in, at, n) || n > kMaxText || in.size() - at < n) return false;
  s.assign(in.substr(at, n));
  at += n;
  return true;
}

void put_vec(std::string& out, const Vec3& v) {
  bytes::put(out, v.x);
  bytes::put(out, v.y);
  bytes::put(out, v.z);
}

bool get_vec(std::string_view in, std::size_t& at, Vec3& v) { return bytes::get(in, at, v.x) && bytes::get(in, at, v.y) && bytes::get(in, at, v.z); }

}  // namespace

std::string encode_legs(std::uint64_t key, const std::vector<StoredLeg>& legs) {
  std::string out(kMagic);
  bytes::put(out, key);
  bytes::put(out, static_cast<std::uint64_t>(legs.size()));
  for (const StoredLeg& s : legs) {
    bytes::put(out, static_cast<std::int32_t>(s.layer_m));
    put_text(out, s.from_id);
    put_text(out, s.to_id);
    put_vec(out, s.from_m);
    put_vec(out, s.to_m);
    bytes::put(out, static_cast<std::uint8_t>(s.verdict));
    put_text(out, s.leg.planner);
    bytes::put(out, static_cast<std::uint64_t>(s.leg.iterations));
    bytes::put(out, static_cast<std::uint8_t>(s.leg.stopped_by));
    bytes::put(out, s.leg.length_m);
    bytes::put(out, static_cast<std::uint64_t>(s.leg.waypoints_m.size()));
    for (const Vec3& w : s.leg.waypoints_m) put_vec(out, w);
  }
  bytes::put(out, sum_of(out));
  return out;
}

std::optional<std::vector<StoredLeg>> decode_legs(std::string_view in, std::uint64_t key) {
  if (in.substr(0, kMagic.size()) != kMagic || in.size() < kMagic.size() + sizeof(std::uint64_t)) return std::nullopt;
  std::uint64_t sum = 0;
  std::size_t sum_at = in.size() - sizeof sum;
  if (!bytes::get(in, sum_at, sum)) return std::nullopt;
  in.remove_suffix(sizeof sum);
  if (sum != sum_of(in)) return std::nullopt;
  std::size_t at = kMagic.size();
  std::uint64_t stored_key = 0, count = 0;
  if (!bytes::get(in, at, stored_key) || stored_key != key || !bytes::get(in, at, count) || count > kMaxLegs) return std::nullopt;
  std::vector<StoredLeg> legs;
  for (std::uint64_t k = 0; k < count; ++k) {
    StoredLeg s;
    std::int32_t layer = 0;
    std::uint8_t verdict = 0, stopped = 0;
    std::uint64_t iterations = 0, waypoints = 0;
    if (!bytes::get(in, at, layer) || !get_text(in, at, s.from_id) || !get_text(in, at, s.to_id) || !get_vec(in, at, s.from_m) ||
        !get_vec(in, at, s.to_m) || !bytes::get(in, at, verdict) || verdict > static_cast<std::uint8_t>(LegVerdict::over_range) ||
        !get_text(in, at, s.leg.planner) || !bytes::get(in, at, iterations) || !bytes::get(in, at, stopped) ||
        stopped > static_cast<std::uint8_t>(StopReason::clock) || !bytes::get(in, at, s.leg.length_m) || !bytes::get(in, at, waypoints) ||
        waypoints > kMaxWaypoints || (in.size() - at) / (3 * sizeof(double)) < waypoints)
      return std::nullopt;
    s.layer_m = layer;
    s.verdict = static_cast<LegVerdict>(verdict);
    s.leg.iterations = static_cast<std::size_t>(iterations);
    s.leg.stopped_by = static_cast<StopReason>(stopped);
    s.leg.waypoints_m.resize(static_cast<std::size_t>(waypoints));
    for (Vec3& w : s.leg.waypoints_m)
      if (!get_vec(in, at, w)) return std::nullopt;
    if (legs.size() < count) legs.push_back(std::move(s));
  }
  if (at != in.size()) return std::nullopt;
  return legs;
}

std::string leg_store_file(const std::string& cache_dir, std::uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.legs", static_cast<unsigned long long>(key));
  return cache_dir + "/" + name;
}

}  // namespace hp
