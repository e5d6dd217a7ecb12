// full:STEP reads a spectrum per bin: at the bin centre for tables as coarse as the bins,
// as the bin's mean for finer ones, so narrow lines keep their energy.
#include <gtest/gtest.h>

#include "spectral/bins_representation.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

TEST(BinProjection, ANarrowLineBetweenBinCentresKeepsItsEnergy) {
  // A triangle 4 nm wide at the base (2 nm at half height) at 553 nm, between the 550 and
  // 560 nm bins: area 4.
  PiecewiseLinearCurve line({551.0, 553.0, 555.0}, {0.0, 2.0, 0.0}, "line");
  BinsRepresentation<48> repr(10.0);
  auto wl = repr.sampleWavelengths(0.5f);
  auto s = repr.project(line, CurveRole::Emission, wl);
  double energy = 0.0;
  for (int i = 0; i < repr.channelCount(); ++i) energy += s[i] * 10.0;
  EXPECT_NEAR(energy, 4.0, 1e-5);
}

TEST(BinProjection, TablesAsCoarseAsTheBinsAreReadAtTheBinCentres) {
  // D65 is tabulated every 5 nm: full:5 takes its values as published.
  BinsRepresentation<96> repr(5.0);
  auto wl = repr.sampleWavelengths(0.5f);
  CurvePtr d65 = namedSpectrum("d65");
  auto s = repr.project(*d65, CurveRole::Emission, wl);
  for (int i = 0; i < repr.channelCount(); ++i)
    ASSERT_FLOAT_EQ(s[i], static_cast<float>(d65->eval(wl.nm[i]))) << wl.nm[i];
}

TEST(BinProjection, TheBlackLightsMercuryLinesReachFull10) {
  BinsRepresentation<128> repr(10.0, 300.0);
  auto wl = repr.sampleWavelengths(0.5f);
  CurvePtr uv = namedSpectrum("blacklight_365");
  auto s = repr.project(*uv, CurveRole::Emission, wl);
  // 365 nm lies between the 360 and 370 nm bins; its line carries most of the power there.
  EXPECT_GT(s[6] + s[7], 0.05);
}

}  // namespace
}  // namespace prisme
