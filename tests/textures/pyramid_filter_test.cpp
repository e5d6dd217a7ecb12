// The MIP pyramid's filter: each coarser texel the box over its footprint, so that every
// level keeps the image's mean and a texel's value sits where lookups place it.
#include "textures/pyramid_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "textures/float_texture.h"
#include "textures/texture_image.h"

namespace prisme {
namespace {

std::vector<float> noise(int n, uint64_t seed) {
  std::vector<float> v(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<size_t>(i)] = static_cast<float>(hashMix(seed, uint64_t(i)) >> 40) * 0x1p-24f;
  return v;
}

double levelMean(const ScalarImage& im, int l) {
  const ScalarImage::Level& lv = im.level(l);
  double sum = 0.0;
  for (float v : lv.values) sum += v;
  return sum / static_cast<double>(lv.values.size());
}

TEST(PyramidFilter, WeightsOfAnAxisSumToItsLengthAndCoverEachFinerTexelOnce) {
  for (int n = 1; n <= 2 * kExactUpTo + 3; ++n) {
    const int c = (n + 1) / 2;
    std::vector<int> cover(static_cast<size_t>(n), 0);
    long total = 0;
    for (int i = 0; i < c; ++i) {
      PyramidTaps t = pyramidTaps(n, i);
      ASSERT_GE(t.first, 0);
      ASSERT_LE(t.first + t.count, n) << n << " " << i;
      int sum = 0;
      for (int k = 0; k < t.count; ++k) {
        ASSERT_GT(t.weight[k], 0);
        sum += t.weight[k];
        cover[static_cast<size_t>(t.first + k)] += t.weight[k];
      }
      EXPECT_EQ(sum, t.total);
      total += t.total;
    }
    const bool exact = n % 2 == 1 && n <= kExactUpTo;
    for (int f = 0; f < n; ++f) {
      // Exact: every finer texel weighs c (a whole texel, in units of 1 / c) in all.
      // Blocks: every finer texel is in one block with weight 1.
      EXPECT_EQ(cover[static_cast<size_t>(f)], exact ? c : 1) << n << " " << f;
    }
    EXPECT_EQ(total, exact ? long(c) * n : n);
  }
}

TEST(PyramidFilter, EveryLevelOfAnOddSizedImageKeepsTheMeanOfLevelZero) {
  for (auto [w, h] :
       {std::pair{3, 3}, std::pair{5, 1}, std::pair{1, 7}, std::pair{63, 9}, std::pair{21, 64}}) {
    SCOPED_TRACE(std::to_string(w) + " x " + std::to_string(h));
    ScalarImage im(w, h, noise(w * h, uint64_t(w * 100 + h)), true);
    const double mean = levelMean(im, 0);
    for (int l = 1; l < im.levels(); ++l) EXPECT_NEAR(levelMean(im, l), mean, 1e-6) << l;
  }
}

TEST(PyramidFilter, ColourLevelsOfAThreeByThreeImageKeepItsMeanColour) {
  // The last column bright: a 2 x 2 block mean gave it half of the 1 x 1 level, not a third.
  std::vector<Vec3> rgb;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) rgb.push_back(x == 2 ? Vec3(0.9f, 0.6f, 0.3f) : Vec3(0.1f));
  TextureImage im(3, 3, rgb, true);
  ASSERT_EQ(im.levels(), 3);
  const Vec3 mean = (2.0f * Vec3(0.1f) + Vec3(0.9f, 0.6f, 0.3f)) / 3.0f;
  const Vec3 top = im.rgb(2, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(top[c], mean[c], 1e-6f) << c;
}

TEST(PyramidFilter, ACoarserTexelIsTheFinerImagesMeanOverItsFootprint) {
  // Coarser texel i of c covers [i, i + 1) n / c of the finer axis, where the finer image is
  // constant over each texel [f, f + 1): its mean there, from real-valued overlaps.
  for (int n : {3, 5, 7, 33, 63}) {
    std::vector<float> v = noise(n, uint64_t(n));
    ScalarImage im(n, 1, v, true);
    const ScalarImage::Level& l1 = im.level(1);
    const double s = double(n) / l1.width;
    for (int i = 0; i < l1.width; ++i) {
      double sum = 0.0;
      for (int f = 0; f < n; ++f) {
        const double overlap = std::min(double(f + 1), (i + 1) * s) - std::max(double(f), i * s);
        if (overlap > 0.0) sum += overlap * v[static_cast<size_t>(f)];
      }
      EXPECT_NEAR(l1.values[static_cast<size_t>(i)], sum / s, 1e-6) << n << " " << i;
    }
  }
}

TEST(PyramidFilter, AnOddAxisLongerThanATileMovesTheMeanByAtMostOneOverNPlusOne) {
  // Blocks of two past kExactUpTo: the last texel alone weighs double, and the level's mean
  // moves by (last - mean) / (n + 1).
  const int n = 2 * kExactUpTo + 3;  // 131 -> 66 -> 33: the later levels are even or exact
  std::vector<float> v(static_cast<size_t>(n), 0.0f);
  v.back() = 1.0f;
  ScalarImage im(n, 1, v, true);
  const double mean = 1.0 / n;
  EXPECT_NEAR(levelMean(im, 1) - mean, (1.0 - mean) / (n + 1), 1e-7);
  // So the mean moves no further.
  for (int l = 2; l < im.levels(); ++l) EXPECT_NEAR(levelMean(im, l), levelMean(im, 1), 1e-7);
}

TEST(PyramidFilter, EvenAxesKeepThePlainTwoByTwoMean) {
  std::vector<float> v = noise(6 * 4, 7);
  ScalarImage im(6, 4, v, true);
  const ScalarImage::Level& l1 = im.level(1);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      auto at = [&](int fx, int fy) { return double(v[static_cast<size_t>(fy * 6 + fx)]); };
      const double mean = (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) +
                           at(2 * x + 1, 2 * y + 1)) /
                          4.0;
      EXPECT_EQ(l1.values[static_cast<size_t>(y * 3 + x)], static_cast<float>(mean));
    }
}

}  // namespace
}  // namespace prisme
