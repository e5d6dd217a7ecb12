// The samplers of core/sampler.h: the Sobol sampler's points are stratified in every
// dimension of a pixel, pixels, seeds and dimensions decorrelate, and both kinds are uniform.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sampler.h"

namespace prisme {
namespace {

using sample_dim::Use;

// A cell index along one axis at resolution 2^bits, for a value in [0, 1).
int cell(float v, int bits) {
  return static_cast<int>(std::floor(v * static_cast<float>(1 << bits)));
}

// Samples [first, first + 2^k) of one pixel in a 2D dimension: every elementary interval of
// area 2^-k (2^a x 2^(k-a) cells, every a) holds exactly one point.
void expectNet(uint64_t seed, uint64_t pixel, uint32_t dim, uint32_t first, int k) {
  const int n = 1 << k;
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i)
    points.push_back(Sampler(SamplerKind::Sobol, seed, pixel, first + i).get2D(dim));
  for (int a = 0; a <= k; ++a) {
    std::vector<int> count(static_cast<size_t>(n), 0);
    for (const Vec2& p : points) {
      ASSERT_GE(p.x, 0.0f);
      ASSERT_LT(p.x, 1.0f);
      ASSERT_GE(p.y, 0.0f);
      ASSERT_LT(p.y, 1.0f);
      ++count[static_cast<size_t>(cell(p.x, a) * (1 << (k - a)) + cell(p.y, k - a))];
    }
    for (int c = 0; c < n; ++c)
      ASSERT_EQ(count[c], 1) << "pixel " << pixel << " dim " << dim << " first " << first << ": 2^"
                             << a << " x 2^" << (k - a) << " cell " << c;
  }
}

TEST(SobolSampler, FirstPowerOfTwoSamplesOfAPixelFormA02NetInEvery2DDimension) {
  for (uint64_t pixel : {0ull, 1ull, 777ull, 65535ull})
    for (uint32_t dim : {sample_dim::kFilm, sample_dim::bounce(0, Use::Direction),
                         sample_dim::bounce(3, Use::LightPosition)})
      for (int k = 0; k <= 10; ++k) expectNet(42, pixel, dim, 0, k);
}

// A pass or a resumed render starts at any multiple of its length: those blocks are nets too.
TEST(SobolSampler, EveryAlignedBlockOfSamplesIsANetSoPassesKeepTheStratification) {
  for (uint32_t first : {16u, 48u, 1024u, 4096u + 256u})
    expectNet(3, 99, sample_dim::kFilm, first, 4);
  expectNet(3, 99, sample_dim::kFilm, 256, 8);
}

TEST(SobolSampler, FirstPowerOfTwoSamplesAreStratifiedIn1DDimensions) {
  for (uint32_t dim : {sample_dim::kWavelength, sample_dim::bounce(0, Use::Roulette),
                       sample_dim::bounce(5, Use::LightChoice)})
    for (int k = 0; k <= 12; ++k) {
      std::vector<int> count(static_cast<size_t>(1) << k, 0);
      for (int i = 0; i < (1 << k); ++i) {
        float u = Sampler(SamplerKind::Sobol, 9, 1234, static_cast<uint32_t>(i)).get1D(dim);
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        ++count[static_cast<size_t>(cell(u, k))];
      }
      for (int c : count) ASSERT_EQ(c, 1) << "dim " << dim << " k " << k;
    }
}

// Pearson correlation of two sequences.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double n = static_cast<double>(a.size()), ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= n, mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

// For independent pairs the sample correlation has standard deviation 1/sqrt(n): 5 of them
// is a bound a correlated pair exceeds and an uncorrelated one almost never does.
constexpr int kPairs = 1 << 14;
const double kCorrelationBound = 5.0 / std::sqrt(static_cast<double>(kPairs));

TEST(SobolSampler, NeighbouringPixelsDecorrelate) {
  for (uint32_t s : {0u, 1u, 7u}) {
    std::vector<double> a, b, c;
    for (int p = 0; p < kPairs; ++p) {
      a.push_back(Sampler(SamplerKind::Sobol, 1, 2 * p, s).get2D(sample_dim::kFilm).x);
      b.push_back(Sampler(SamplerKind::Sobol, 1, 2 * p + 1, s).get2D(sample_dim::kFilm).x);
      c.push_back(Sampler(SamplerKind::Sobol, 1, 2 * p + 1, s).get2D(sample_dim::kFilm).y);
    }
    EXPECT_LT(std::abs(correlation(a, b)), kCorrelationBound) << "sample " << s;
    EXPECT_LT(std::abs(correlation(a, c)), kCorrelationBound) << "sample " << s;
  }
}

TEST(SobolSampler, SeedsDecorrelate) {
  std::vector<double> a, b;
  for (int p = 0; p < kPairs; ++p) {
    a.push_back(Sampler(SamplerKind::Sobol, 1, p, 0).get1D(sample_dim::kWavelength));
    b.push_back(Sampler(SamplerKind::Sobol, 2, p, 0).get1D(sample_dim::kWavelength));
  }
  EXPECT_LT(std::abs(correlation(a, b)), kCorrelationBound);
}

// Within a pixel, the dimensions of one path must not move together: over its samples,
// each pair of uses at one bounce and the same use at two bounces are uncorrelated.
TEST(SobolSampler, DimensionsOfOnePixelDecorrelate) {
  const std::vector<uint32_t> dims = {
      sample_dim::kWavelength,          sample_dim::bounce(0, Use::LightChoice),
      sample_dim::bounce(0, Use::Lobe), sample_dim::bounce(0, Use::Roulette),
      sample_dim::bounce(1, Use::Lobe), sample_dim::bounce(2, Use::Lobe),
  };
  std::vector<std::vector<double>> values(dims.size());
  for (int i = 0; i < kPairs; ++i)
    for (size_t d = 0; d < dims.size(); ++d)
      values[d].push_back(
          Sampler(SamplerKind::Sobol, 4, 321, static_cast<uint32_t>(i)).get1D(dims[d]));
  for (size_t d = 0; d < dims.size(); ++d)
    for (size_t e = d + 1; e < dims.size(); ++e)
      EXPECT_LT(std::abs(correlation(values[d], values[e])), kCorrelationBound)
          << "dims " << dims[d] << " and " << dims[e];
}

// Chi-square of 64 equal bins against uniform, for both kinds over many pixels: the 99.9%
// point of chi-square with 63 degrees of freedom is 103.4.
TEST(Sampler, BothKindsAreUniformOverPixelsAndSamples) {
  for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Independent}) {
    std::vector<int> bins(64, 0);
    const int n = 64 * 1000;
    for (int i = 0; i < n; ++i)
      ++bins[static_cast<size_t>(
          cell(Sampler(kind, 8, static_cast<uint64_t>(i / 8), static_cast<uint32_t>(i % 8))
                   .get2D(sample_dim::bounce(1, Use::Direction))
                   .y,
               6))];
    double chi2 = 0.0;
    for (int b : bins) chi2 += (b - 1000.0) * (b - 1000.0) / 1000.0;
    EXPECT_LT(chi2, 103.4) << samplerName(kind);
  }
}

// The sampler draws from nothing but its key: the same key gives the same numbers, in any
// order of calls, which is what makes images independent of threads and pass boundaries.
TEST(Sampler, NumbersDependOnlyOnSeedPixelSampleAndDimension) {
  for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Independent}) {
    Sampler a(kind, 11, 5, 3), b(kind, 11, 5, 3);
    float late = a.get1D(sample_dim::bounce(4, Use::Roulette));
    EXPECT_EQ(a.get2D(sample_dim::kFilm), b.get2D(sample_dim::kFilm));
    EXPECT_EQ(late, b.get1D(sample_dim::bounce(4, Use::Roulette)));
    EXPECT_NE(a.get1D(sample_dim::kWavelength),
              Sampler(kind, 12, 5, 3).get1D(sample_dim::kWavelength));
  }
}

TEST(Sobol, ReverseBitsMirrorsEveryBit) {
  for (int b = 0; b < 32; ++b) EXPECT_EQ(sobol::reverseBits(1u << b), 1u << (31 - b)) << b;
  EXPECT_EQ(sobol::reverseBits(0x12345678u), 0x1e6a2c48u);
}

TEST(Sobol, Dimension1TablesEqualTheBitByBitProduct) {
  for (uint32_t i : {0u, 1u, 2u, 3u, 255u, 256u, 0x12345678u, 0x80000000u, 0xffffffffu}) {
    EXPECT_EQ(sobol::dimension1(i), sobol::dimension1Reference(i)) << i;
    EXPECT_EQ(sobol::reversedDimension1(i), sobol::reverseBits(sobol::dimension1Reference(i))) << i;
  }
  uint64_t x = 1;
  for (int n = 0; n < 10000; ++n) {
    x = hashMix(x);
    uint32_t i = static_cast<uint32_t>(x);
    ASSERT_EQ(sobol::dimension1(i), sobol::dimension1Reference(i)) << i;
    ASSERT_EQ(sobol::reversedDimension1(i), sobol::reverseBits(sobol::dimension1(i))) << i;
  }
  // The first points of the definition: 0, 1/2, 3/4, 1/4, 5/8 (as 32-bit fixed point).
  EXPECT_EQ(sobol::dimension1(1), 0x80000000u);
  EXPECT_EQ(sobol::dimension1(2), 0xc0000000u);
  EXPECT_EQ(sobol::dimension1(3), 0x40000000u);
  EXPECT_EQ(sobol::dimension1(4), 0xa0000000u);
}

TEST(Sampler, NamesRoundTrip) {
  for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Independent})
    EXPECT_EQ(parseSamplerKind(samplerName(kind)), kind);
  EXPECT_FALSE(parseSamplerKind("halton").has_value());
}

}  // namespace
}  // namespace prisme
