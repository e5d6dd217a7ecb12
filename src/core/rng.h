#pragma once
// PCG32 (O'Neill 2014): small state, good statistics, and cheap independent streams,
// so every pixel gets its own deterministic sequence whatever the thread count.
#include <cstdint>

namespace prisme {

class Rng {
 public:
  Rng() = default;
  Rng(uint64_t seed, uint64_t stream) { seedWith(seed, stream); }

  void seedWith(uint64_t seed, uint64_t stream) {
    state_ = 0u;
    inc_ = (stream << 1u) | 1u;
    nextUint();
    state_ += seed;
    nextUint();
  }

  uint32_t nextUint() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
  }

  // Uniform in [0, 1): 24 random bits, so the result is never rounded up to 1.
  float nextFloat() { return static_cast<float>(nextUint() >> 8) * 0x1p-24f; }
  double nextDouble() {
    uint64_t hi = nextUint(), lo = nextUint();
    return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1p-53;
  }

 private:
  uint64_t state_ = 0x853c49e6748fea9bULL;
  uint64_t inc_ = 0xda3e39cb94b95bdbULL;
};

// Mixes several integers into one well-distributed 64-bit value (splitmix64 finaliser).
inline uint64_t hashMix(uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL) ^ (c << 17 | c >> 47);
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBULL;
  x ^= x >> 31;
  return x;
}

}  // namespace prisme
