#pragma once
// A deterministic random number generator whose outputs are fixed by its seed alone, on any
// platform and standard library: std distributions are implementation-defined, so every
// distribution the simulator needs is written out here.
//
// Rng is xoshiro256** (Blackman and Vigna) with its 256-bit state filled by splitmix64 from a
// 64-bit seed, as the xoshiro authors recommend.

#include <cstdint>
#include <initializer_list>

namespace loopscope {

// splitmix64's output function: a bijective avalanche of all 64 bits.
constexpr uint64_t splitmix64_finalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Advances `state` by the golden-ratio increment and returns the next splitmix64 output.
constexpr uint64_t splitmix64_next(uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  return splitmix64_finalize(state);
}

// Combines two values into one seed. Order matters (mix_seed(a, b) != mix_seed(b, a) in
// general), and for a fixed `a` distinct `b` give distinct results (the map is a bijection),
// so per-cell seeds derived from one master seed never collide within one level.
constexpr uint64_t mix_seed(uint64_t a, uint64_t b) {
  return splitmix64_finalize(splitmix64_finalize(a + 0x9e3779b97f4a7c15ULL) + b);
}

// Folds `values` into `master` left to right: derive_seed(m, {x, y}) ==
// mix_seed(mix_seed(m, x), y). Used to give each experiment cell or generator step its own
// stream, so adding draws to one never shifts the numbers another sees.
constexpr uint64_t derive_seed(uint64_t master, std::initializer_list<uint64_t> values) {
  uint64_t seed = master;
  for (uint64_t v : values) seed = mix_seed(seed, v);
  return seed;
}

class Rng {
 public:
  explicit Rng(uint64_t seed) {
    uint64_t sm = seed;
    for (uint64_t& word : s_) word = splitmix64_next(sm);
  }

  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // In [0, 1), on the grid of multiples of 2^-53 (every value exactly representable).
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // In [lo, hi) for lo < hi.
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Uniform over [lo, hi_inclusive], without modulo bias.
  // REQUIRES: lo <= hi_inclusive.
  int uniform_int(int lo, int hi_inclusive) {
    const uint64_t range =
        static_cast<uint64_t>(static_cast<int64_t>(hi_inclusive) - static_cast<int64_t>(lo)) + 1;
    // Rejecting the lowest 2^64 mod range outputs leaves a multiple of `range` values, so
    // the remainder is exactly uniform; at most half the outputs are ever rejected.
    const uint64_t threshold = (0 - range) % range;
    uint64_t x = next();
    while (x < threshold) x = next();
    return static_cast<int>(static_cast<int64_t>(lo) + static_cast<int64_t>(x % range));
  }

 private:
  static constexpr uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  uint64_t s_[4];
};

}  // namespace loopscope
