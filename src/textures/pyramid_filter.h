#pragma once
// How a MIP level's texel is made from the finer level's texels, one axis at a time; shared
// by every pyramid (colour, scalar and spectral images, resident or tiled) so that they
// agree to the bit.
//
// A level has (n + 1) / 2 texels along an axis of n, and lookups place texel i of a level
// of width W at [i, i + 1) / W whatever W is (texel_taps.cpp). So a coarser texel covers
// n / ((n + 1) / 2) finer texels: exactly 2 for even n, fewer for odd n. The filter is the
// box over that footprint, each finer texel weighted by the part of it inside: the coarser
// level keeps the finer one's mean and its texels lie where lookups expect them. (The 2 x 2
// block mean instead gives an odd axis's last texel, alone in its block, twice the weight
// of the others: in an axis of 3 texels it makes half the coarser level's mean, so a
// far-away texture's colour was off.)
//
// Odd axes longer than kExactUpTo keep the blocks of two, the last texel alone: a tiled
// level's tile is made from the tiles under it alone only if no block straddles two of them
// (textures/tiled_texels.h). What that leaves is small: a level's mean moves by
// (last texel - mean) / (n + 1), under 1/65 of the last texel's difference from the mean,
// and the coarse levels, where it would be large, are exact.
#include <algorithm>

namespace prisme {

struct PyramidTaps {
  int first = 0, count = 0;  // finer texels first .. first + count - 1
  int weight[3] = {};        // integers, so that products and sums are exact in float
  int total = 0;             // the sum of the weights
};

inline constexpr int kExactUpTo = 64;

// The taps of coarser texel i along an axis of n finer texels.
inline PyramidTaps pyramidTaps(int n, int i) {
  PyramidTaps t;
  if (n % 2 == 0 || n > kExactUpTo) {
    t.first = 2 * i;
    t.count = std::min(2, n - 2 * i);
    for (int k = 0; k < t.count; ++k) t.weight[k] = 1;
    t.total = t.count;
    return t;
  }
  // In units of 1 / c of a finer texel (c coarser texels): coarser texel i is [i n, i n + n),
  // finer texel f is [f c, f c + c); each weight is their overlap, and they sum to n.
  const int c = (n + 1) / 2, a = i * n, b = a + n;
  t.first = a / c;
  for (int f = t.first; f * c < b && t.count < 3; ++f)
    t.weight[t.count++] = std::min(b, (f + 1) * c) - std::max(a, f * c);
  t.total = n;
  return t;
}

// Calls add(fx, fy, weight) for each finer texel under a coarser one, row by row, and returns
// the sum of the weights (what the weighted sum is divided by). With blocks of two the
// weights are 1 and the sum is over the same texels in the same order as a plain 2 x 2 mean.
template <class Add>
int forEachPyramidTap(const PyramidTaps& x, const PyramidTaps& y, Add&& add) {
  for (int j = 0; j < y.count; ++j)
    for (int i = 0; i < x.count; ++i) add(x.first + i, y.first + j, x.weight[i] * y.weight[j]);
  return x.total * y.total;
}

}  // namespace prisme
