#pragma once
// The one random generator of the project. The standard distributions are implementation-defined, so
// a plan made with them would differ between standard libraries; this generator and its bounded draws
// are fully specified here, so a seed reproduces a plan bit for bit everywhere.

#include <bit>
#include <cstdint>
#include <string_view>

namespace hp {

// splitmix64 finaliser: a good 64-bit mixing function, used to derive independent seeds.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a, to fold names (mission ids, hangar ids) into a seed.
constexpr std::uint64_t hash_name(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// A running key of values, FNV-1a over each one's bytes (doubles by their bit pattern): the keys of
// cached results (the leg store's).
class KeyHash {
 public:
  KeyHash& add(std::string_view s) {
    h_ = hash_name(s, hash_name("|", h_));
    return *this;
  }
  KeyHash& add(double v) { return add_bits(std::bit_cast<std::uint64_t>(v)); }
  KeyHash& add(std::int64_t v) { return add_bits(static_cast<std::uint64_t>(v)); }
  KeyHash& add(int v) { return add(static_cast<std::int64_t>(v)); }
  std::uint64_t value() const { return h_; }

 private:
  KeyHash& add_bits(std::uint64_t bits) {
    for (int k = 0; k < 8; ++k) h_ = (h_ ^ ((bits >> (8 * k)) & 0xff)) * 0x100000001b3ULL;
    return *this;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& s : state_) {
      seed = mix64(seed);
      s = seed;
    }
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0, without modulo bias (rejection).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r;
    do r = next();
    while (r >= limit);
    return r % n;
  }

  // Uniform integer in [lo, hi], lo <= hi.
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace hp
