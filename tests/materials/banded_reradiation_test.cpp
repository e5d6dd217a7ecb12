// A reradiation matrix stored by its band gives the products of the dense matrix: M·x,
// its diagonal and M^T·x, for bands of every length (empty rows, rows shorter and longer
// than the vector width of the running sums, and a full row).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "materials/banded_reradiation.h"

namespace prisme {
namespace {

constexpr int kN = 41;

// Row o holds columns [o - width(o), o]: widths 0 to kN - 1 (Stokes: nothing above the
// diagonal), with one row left empty.
ChannelMatrix<kN> bandMatrix() {
  ChannelMatrix<kN> m;
  Rng rng(11, 3);
  for (int o = 0; o < kN; ++o) {
    if (o == 7) continue;  // an empty row
    for (int i = std::max(0, o - (o * 5) % kN); i <= o; ++i) m.rows[o][i] = rng.nextFloat();
  }
  return m;
}

SampledSpectrum<kN> randomSpectrum(uint64_t seed) {
  Rng rng(seed, 1);
  SampledSpectrum<kN> s;
  for (int i = 0; i < kN; ++i) s[i] = rng.nextFloat();
  return s;
}

TEST(BandedReradiation, AppliesAsTheDenseMatrixForEveryBandLength) {
  const ChannelMatrix<kN> m = bandMatrix();
  const BandedReradiation<kN> band(m);
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const SampledSpectrum<kN> x = randomSpectrum(seed);
    const SampledSpectrum<kN> got = band.apply(x), want = m.apply(x);
    for (int o = 0; o < kN; ++o) EXPECT_NEAR(got[o], want[o], 1e-5f * (1.0f + want[o])) << o;
    EXPECT_EQ(got[7], 0.0f);
  }
}

TEST(BandedReradiation, DiagonalAndTransposeMatchTheDenseMatrix) {
  const ChannelMatrix<kN> m = bandMatrix();
  const BandedReradiation<kN> band(m);
  const SampledSpectrum<kN> x = randomSpectrum(9);
  const SampledSpectrum<kN> diagonal = band.applyDiagonal(x), transposed = band.applyTransposed(x);
  for (int i = 0; i < kN; ++i) {
    EXPECT_EQ(diagonal[i], m.rows[i][i] * x[i]);
    double want = 0.0;
    for (int o = 0; o < kN; ++o) want += double(m.rows[o][i]) * x[o];
    EXPECT_NEAR(transposed[i], want, 1e-5 * (1.0 + want)) << i;
  }
}

}  // namespace
}  // namespace prisme
