#include "hangarplan/store/write_scope.h"

#include <algorithm>
#include <cmath>

#include "hangarplan/geometry/rng.h"

namespace hp {
namespace {

// Lock keys. Two writers whose missions could meet take a key in common exclusive: a square of the
// frame in a period that both stand or fly in (bit 60 and a hash of the three: keys that hash alike
// only wait for each other), each under the square's own key (bit 62 and its indices) taken shared;
// a stay to the end has no last period and takes the square's key exclusive. An id's key has bit 61
// (FNV-1a, the same in every build); the whole store's lock is a constant of the store.
std::int64_t area_key(long long ix, long long iy) {
  constexpr long long low30 = (1LL << 30) - 1;
  return static_cast<std::int64_t>((1ULL << 62) | (static_cast<unsigned long long>(ix & low30) << 30) | static_cast<unsigned long long>(iy & low30));
}
std::int64_t period_key(long long ix, long long iy, long long period) {
  const auto u = [](long long v) { return static_cast<std::uint64_t>(v); };
  const std::uint64_t h = mix64(u(period) * 0x9E3779B97F4A7C15ULL ^ mix64(u(ix) * 0xC2B2AE3D27D4EB4FULL ^ u(iy)));
  return static_cast<std::int64_t>((1ULL << 60) | (h & ((1ULL << 60) - 1)));
}
std::int64_t id_key(const std::string& id) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ULL;
  return static_cast<std::int64_t>((1ULL << 61) | (h & ((1ULL << 61) - 1)));
}

void sort_unique(std::vector<std::int64_t>& keys) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

// Both lists sorted and each key once, the shared ones without those taken exclusive.
void settle(WriteScope& scope) {
  sort_unique(scope.keys);
  sort_unique(scope.shared);
  std::erase_if(scope.shared, [&](std::int64_t k) { return std::binary_search(scope.keys.begin(), scope.keys.end(), k); });
}

long long lock_square(double v) { return static_cast<long long>(std::floor(v / kLockArea_m)); }
long long lock_period(double t) { return static_cast<long long>(std::floor(t / kLockPeriod_s)); }

// The keys of standing or flying in square (ix, iy) over [from_s, to_s].
void add_square(WriteScope& scope, long long ix, long long iy, double from_s, double to_s) {
  scope.shared.push_back(area_key(ix, iy));
  for (long long p = lock_period(from_s); p <= lock_period(to_s); ++p) scope.keys.push_back(period_key(ix, iy, p));
}

// The squares a flight comes within wide_m of, each over the times it does (the segment's parameter
// range inside the square grown by wide_m, per axis), those widened by widen_s either side.
void add_flight(WriteScope& scope, const SegmentMotion& f, double wide_m, double widen_s) {
  for (long long ix = lock_square(std::min(f.a.x, f.b.x) - wide_m); ix <= lock_square(std::max(f.a.x, f.b.x) + wide_m); ++ix)
    for (long long iy = lock_square(std::min(f.a.y, f.b.y) - wide_m); iy <= lock_square(std::max(f.a.y, f.b.y) + wide_m); ++iy) {
      double u0 = 0.0, u1 = 1.0;
      const auto clip = [&](double a, double b, long long i) {
        const double lo = static_cast<double>(i) * kLockArea_m - wide_m, hi = static_cast<double>(i + 1) * kLockArea_m + wide_m;
        if (b == a) {
          if (a < lo || a > hi) u1 = -1.0;
          return;
        }
        const double s = (lo - a) / (b - a), t = (hi - a) / (b - a);
        u0 = std::max(u0, std::min(s, t));
        u1 = std::min(u1, std::max(s, t));
      };
      clip(f.a.x, f.b.x, ix);
      clip(f.a.y, f.b.y, iy);
      if (u0 > u1) continue;
      const double t0 = f.t0 + u0 * (f.t1 - f.t0), t1 = f.t0 + u1 * (f.t1 - f.t0);
      add_square(scope, ix, iy, std::min(t0, t1) - widen_s, std::max(t0, t1) + widen_s);
    }
}

}  // namespace

bool WriteScope::covers(const WriteScope& other) const {
  if (whole()) return true;
  if (other.whole() || !std::includes(keys.begin(), keys.end(), other.keys.begin(), other.keys.end())) return false;
  return std::all_of(other.shared.begin(), other.shared.end(), [&](std::int64_t k) {
    return std::binary_search(shared.begin(), shared.end(), k) || std::binary_search(keys.begin(), keys.end(), k);
  });
}

WriteScope route_scope(const RouteFootprint& route, const std::vector<Hangar>& hangars, const FleetRules& rules, const std::string& id) {
  WriteScope scope;
  // A hair wider in time than the rules ask, so that rounding never drops a shared period.
  const double widen_s = rules.time_buffer_s + 1.0;
  for (std::size_t k = 0; k < route.hangars.size(); ++k) {
    const Vec3& at = hangars[static_cast<std::size_t>(route.hangars[k])].position_m;
    const auto& [from_s, to_s] = route.held_s[k];
    if (to_s) add_square(scope, lock_square(at.x), lock_square(at.y), from_s - widen_s, *to_s + rules.pad_turnaround_s + widen_s);
    else scope.keys.push_back(area_key(lock_square(at.x), lock_square(at.y)));
  }
  for (const SegmentMotion& f : route.flights) add_flight(scope, f, rules.separation_m * (1.0 + 1e-9) + 1e-6, widen_s);
  scope.keys.push_back(id_key(id));
  settle(scope);
  return scope;
}

WriteScope joined(const WriteScope& a, const WriteScope& b) {
  WriteScope out = a;
  out.keys.insert(out.keys.end(), b.keys.begin(), b.keys.end());
  out.shared.insert(out.shared.end(), b.shared.begin(), b.shared.end());
  settle(out);
  return out;
}

}  // namespace hp
