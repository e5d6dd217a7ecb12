// Hero's excitation sampling: the weighted samples estimate r g(λo) + ∫ M(λo, λi) g(λi) dλi
// for any function g of the excitation wavelength, with the matrix strategy alone and mixed
// with the light strategy; with g the light's own spectrum the mixture has far less noise.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "materials/reradiation_sampler.h"
#include "scene/scene_loader.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

std::shared_ptr<const BispectralFunction> brightener() {
  SceneDescription s = parseScene(R"({"camera": {}, "materials": {"m":
      {"type": "fluorescent", "reflectance": 0.4,
       "excitation": {"gaussian": [350, 40], "scale": 0.55},
       "emission": {"gaussian": [440, 50]}, "quantum_yield": 0.8}}})",
                                  "<brightener>");
  return s.materials[0].reradiation;
}

// The black light's spectrum on the sampler's grid, each value its mean over the nanometre.
std::vector<float> blackLightGrid() {
  CurvePtr e = namedSpectrum("blacklight_365");
  std::vector<float> grid(ReradiationSampler::kRows);
  for (int k = 0; k < ReradiationSampler::kRows; ++k) {
    double sum = 0.0;
    for (int j = 0; j < 10; ++j) sum += e->eval(300.0 + k - 0.45 + 0.1 * j);
    grid[k] = static_cast<float>(sum / 10.0);
  }
  return grid;
}

struct Estimate {
  double mean, stderror;
};

Estimate estimate(const ReradiationSampler& s, float emissionNm, const SpectralCurve& g, int n) {
  Rng rng(7, 3);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    float u1 = rng.nextFloat(), u2 = rng.nextFloat();
    ReradiationSample r = s.sample(emissionNm, u1, u2);
    EXPECT_LE(r.nm, emissionNm);  // Stokes: never a shorter emission than excitation
    double v = r.weight * g.eval(r.nm);
    sum += v;
    sum2 += v * v;
  }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1))};
}

double exact(const BispectralFunction& m, double emissionNm, const SpectralCurve& g) {
  double v = m.eval(emissionNm, emissionNm) * g.eval(emissionNm);
  const double h = 0.01;
  for (double i = 300.0 + h / 2; i < emissionNm; i += h) v += m.eval(emissionNm, i) * g.eval(i) * h;
  return v;
}

TEST(ReradiationSampler, BothStrategiesEstimateTheRowIntegralOfAnyExcitationFunction) {
  auto m = brightener();
  ReradiationSampler byMatrix(*m), mixed(*m, blackLightGrid());
  CurvePtr d65 = namedSpectrum("d65"), black = namedSpectrum("blacklight_365");
  for (float emissionNm : {420.5f, 452.0f, 500.0f})
    for (const SpectralCurve* g : {d65.get(), black.get()}) {
      const double want = exact(*m, emissionNm, *g);
      for (const ReradiationSampler* s : {&byMatrix, &mixed}) {
        Estimate e = estimate(*s, emissionNm, *g, 200000);
        EXPECT_NEAR(e.mean, want, 5.0 * e.stderror + 2e-3 * want)
            << "at " << emissionNm << " nm, " << (s == &mixed ? "mixed" : "matrix only");
      }
    }
}

TEST(ReradiationSampler, LightStrategyCutsTheNoiseUnderABlackLight) {
  auto m = brightener();
  ReradiationSampler byMatrix(*m), mixed(*m, blackLightGrid());
  CurvePtr black = namedSpectrum("blacklight_365");
  Estimate a = estimate(byMatrix, 450.0f, *black, 100000);
  Estimate b = estimate(mixed, 450.0f, *black, 100000);
  ASSERT_GT(a.mean, 0.0);
  // Variance is what equal-error time scales with: at least four times less.
  EXPECT_LT(b.stderror * b.stderror, 0.25 * a.stderror * a.stderror)
      << "matrix only " << a.stderror << ", mixed " << b.stderror;
}

}  // namespace
}  // namespace prisme
