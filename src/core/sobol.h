#pragma once
// The first two dimensions of the Sobol sequence and hash-based Owen scrambling, the
// building blocks of the default sampler (core/sampler.h).
//
// Sobol (1967): dimension 0 is the van der Corput sequence (the index's bits reversed),
// dimension 1 the Pascal matrix mod 2 (direction numbers v_k = v_{k-1} ^ (v_{k-1} >> 1),
// the primitive polynomial x + 1). Together they form a (0,2)-sequence: every aligned
// block of 2^k consecutive points has exactly one point in each elementary interval of
// area 2^-k.
//
// Owen scrambling (Owen 1995) flips each bit of a point depending on all the bits above
// it; it keeps the (0,2) property and makes the estimate unbiased. It is computed with a
// hash in the style of Laine and Karras (2011), whose output bit j depends only on input
// bits <= j, applied to the reversed bits (Burley 2020, "Practical Hash-based Owen
// Scrambling", JCGT 9(4)); the constants are Vegdahl's improved hash (2021), the ones
// pbrt-v4 uses.
#include <bit>
#include <cstdint>

namespace prisme::sobol {

// The bytes swapped by one instruction, then the bits within each byte.
inline uint32_t reverseBits(uint32_t v) {
  v = __builtin_bswap32(v);
  v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
  v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
  return ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
}

// Output bit j depends on input bits 0..j only (multiplication and addition carry upwards).
inline uint32_t laineKarrasPermutation(uint32_t v, uint32_t seed) {
  v ^= v * 0x3d20adeau;
  v += seed;
  v *= (seed >> 16) | 1u;
  v ^= v * 0x05526c56u;
  v ^= v * 0x53a22864u;
  return v;
}

// Owen scrambling of a 32-bit fixed-point value in [0, 1): bit j from the top is flipped
// by a function of the bits above it.
inline uint32_t owenScramble(uint32_t v, uint32_t seed) {
  return reverseBits(laineKarrasPermutation(reverseBits(v), seed));
}

// Dimension 0: the van der Corput radical inverse of the index.
inline uint32_t dimension0(uint32_t index) {
  return reverseBits(index);
}

// Dimension 1: the index's set bits select columns of the Pascal matrix, XORed together.
// Shuffled indices (core/sampler.h) have random high bits, so instead of a loop over 32
// bits the product is four lookups, one per byte, in tables of the columns' XOR sums.
// `reversed`: the same for the columns' bit reversal (the product is linear, so
// reverseBits(dimension1(i)) is the XOR of reversed columns), which the Owen scramble of
// dimension 1 starts with.
struct Dimension1Tables {
  uint32_t byte[4][256];
  constexpr explicit Dimension1Tables(bool reversed) : byte{} {
    uint32_t column[32] = {};
    uint32_t v = 0x80000000u;
    for (int b = 0; b < 32; ++b, v ^= v >> 1) {
      uint32_t r = 0;
      for (int k = 0; k < 32; ++k)
        if (v & (1u << k)) r |= 1u << (31 - k);
      column[b] = reversed ? r : v;
    }
    for (int t = 0; t < 4; ++t)
      for (int i = 0; i < 256; ++i) {
        uint32_t sum = 0;
        for (int b = 0; b < 8; ++b)
          if (i & (1 << b)) sum ^= column[8 * t + b];
        byte[t][i] = sum;
      }
  }
};
inline constexpr Dimension1Tables kDimension1Tables{false}, kDimension1ReversedTables{true};

inline uint32_t tableProduct(const Dimension1Tables& tables, uint32_t index) {
  const auto& t = tables.byte;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
         t[3][index >> 24];
}
inline uint32_t dimension1(uint32_t index) {
  return tableProduct(kDimension1Tables, index);
}
inline uint32_t reversedDimension1(uint32_t index) {
  return tableProduct(kDimension1ReversedTables, index);
}

// The same product bit by bit, as the definition reads (for the tests of the tables).
inline uint32_t dimension1Reference(uint32_t index) {
  uint32_t result = 0, v = 0x80000000u;
  for (; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}

// A fixed-point value as a float in [0, 1): the top 24 bits, so it never rounds up to 1.
inline float toUnitFloat(uint32_t v) {
  return static_cast<float>(v >> 8) * 0x1p-24f;
}

}  // namespace prisme::sobol
