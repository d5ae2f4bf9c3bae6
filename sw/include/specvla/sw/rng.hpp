// Deterministic, platform-independent random numbers for the host software.
// std::normal_distribution & co. are implementation-defined, so a seed would
// not give the same episode with another standard library; these are spelled
// out: SplitMix64 for seeding/hashing, xoshiro256** for streams, Box-Muller
// for normals.
#pragma once
#include <cmath>
#include <cstdint>

namespace specvla::sw {

inline uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Mixes several words into one seed, e.g. hash_seed(episode_seed, step, stream):
// the same inputs give the same stream, so const observers (observe(),
// features()) can draw their noise without mutable state.
inline uint64_t hash_seed(uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  uint64_t x = a;
  uint64_t h = splitmix64(x);
  x = h ^ (b * 0xD6E8FEB86659FD93ull);
  h = splitmix64(x);
  x = h ^ (c * 0xA0761D6478BD642Full);
  return splitmix64(x);
}

class Rng {
 public:
  explicit Rng(uint64_t seed = 1) {
    uint64_t x = seed;
    for (auto& w : s_) w = splitmix64(x);
  }
  uint64_t next() {
    const uint64_t r = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (modulo bias below 2^-40 for n < 2^24).
  uint64_t below(uint64_t n) { return next() % n; }
  // Standard normal (Box-Muller; one value per call, the second is discarded for simplicity).
  double normal() {
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace specvla::sw
