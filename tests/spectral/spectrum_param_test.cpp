// hero's SpectrumParam evaluates the common kinds of curve inline instead of through
// SpectralCurve::eval: each inline path must give eval's value, rounded to float (tables,
// resampled on hero's 0.5 nm grid, to float rounding).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/rng.h"
#include "spectral/hero_representation.h"
#include "spectral/spectrum_library.h"
#include "spectral/spectrum_param.h"

namespace prisme {
namespace {

// tolerance: relative; 0 = exactly eval's value rounded to float.
void expectParamEqualsEval(const CurvePtr& curve, double tolerance = 0.0) {
  HeroRepresentation<4> hero;
  SpectrumParam<HeroRepresentation<4>> param(hero, curve, CurveRole::Reflectance);
  Rng rng(21, 4);
  for (int i = 0; i < 5000; ++i) {
    Wavelengths<4> wl = hero.sampleWavelengths(rng.nextFloat());
    SampledSpectrum<4> s = param(hero, wl);
    for (int j = 0; j < wl.count; ++j)
      if (tolerance == 0.0)
        ASSERT_EQ(s[j], static_cast<float>(curve->eval(wl.nm[j])))
            << curve->describe() << " at " << wl.nm[j] << " nm";
      else
        ASSERT_NEAR(s[j], curve->eval(wl.nm[j]), tolerance * curve->maxValue())
            << curve->describe() << " at " << wl.nm[j] << " nm";
  }
}

TEST(HeroSpectrumParam, MeasuredMetalTablesGiveTheCurveValueAtEachWavelength) {
  // Johnson & Christy's and Rakić's knots are photon energies converted to nm, off the
  // 0.5 nm grid: the cells holding one are evaluated on the table itself.
  for (const char* metal : {"metal_au", "metal_ag", "metal_cu", "metal_al"})
    for (const char* column : {"n", "k"})
      expectParamEqualsEval(curveFromTable(embeddedTable(metal), column, metal), 5e-7);
}

TEST(HeroSpectrumParam, ShortTablesAreLookedUpExactly) {
  // Under four knots makeFastCurve keeps the table (PiecewiseLinearCurve::lookup inline).
  expectParamEqualsEval(std::make_shared<PiecewiseLinearCurve>(
      std::vector<double>{380.3, 555.55, 777.7}, std::vector<double>{0.2, 0.9, 0.4}, "three"));
}

TEST(HeroSpectrumParam, UpsampledRgbGivesTheCurveValueAtEachWavelength) {
  expectParamEqualsEval(std::make_shared<RgbAlbedoCurve>(Vec3d(0.1, 0.25, 0.5)));
}

}  // namespace
}  // namespace prisme
