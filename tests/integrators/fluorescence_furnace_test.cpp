// A fluorescent white furnace: the camera inside a closed sphere whose wall emits Le(λ) on
// both sides and reflects and reradiates with a fluorescent Lambertian material. Under
// uniform incident radiance L the wall sends out ∫ M(λo, λi) L(λi) dλi (the 1/π of the
// Lambertian lobe and the π of the irradiance cancel), so the radiance inside solves
//   L = Le + M L,   L = Σ_k M^k Le,
// computed here at 1 nm in both wavelengths from the material's definition, never from the
// renderer's projection or sampler. Energy bound: with a = the largest energy albedo of an
// excitation wavelength (reflectance plus the reradiated share), ∫ L ≤ ∫ Le / (1 - a).
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/render.h"
#include "sample_stats.h"
#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "spectral/reradiation_matrix.h"

namespace prisme {
namespace {

constexpr double kLo = 300.0, kHi = 830.0;
constexpr int kCount = 531;  // 300-830 nm every 1 nm

SceneDescription fluorescentFurnace(const std::string& material, double le, int spp) {
  return parseScene(R"({
    "camera": {"position": [0, 0, 0], "look_at": [0.3, 0.2, 1], "fov": 90,
               "resolution": [16, 16]},
    "render": {"spp": )" +
                        std::to_string(spp) +
                        R"(, "max_depth": 1024},
    "materials": {"wall": )" +
                        material +
                        R"(},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall",
                "emission": {"spectrum": )" +
                        std::to_string(le) + R"(, "two_sided": true}}]
  })",
                    "<fluorescent furnace>");
}

// The wall's operator on a 1 nm grid: out(o) = r(o) in(o) + Σ_{i<o} D(o, i) in(i) · 1 nm,
// from the material's own definition M.eval (diagonal reflectance at i = o, density below).
struct GridOperator {
  std::vector<double> diagonal;              // r(o)
  std::vector<std::vector<double>> density;  // D(o, i), i < o, per nm

  explicit GridOperator(const BispectralFunction& m) : diagonal(kCount), density(kCount) {
    for (int o = 0; o < kCount; ++o) {
      diagonal[o] = m.eval(kLo + o, kLo + o);
      density[o].resize(o);
      // Cell [i, i + 1) read at its centre, as a midpoint rule.
      for (int i = 0; i < o; ++i) density[o][i] = m.eval(kLo + o, kLo + i + 0.5);
    }
  }
  std::vector<double> apply(const std::vector<double>& in) const {
    std::vector<double> out(kCount, 0.0);
    for (int o = 0; o < kCount; ++o) {
      double s = diagonal[o] * in[o];
      for (int i = 0; i < o; ++i) s += density[o][i] * 0.5 * (in[i] + in[i + 1]);
      out[o] = s;
    }
    return out;
  }
  // Energy albedo of excitation wavelength i: what one unit of energy absorbed there sends
  // out at every wavelength.
  double maxEnergyAlbedo() const {
    double best = 0.0;
    for (int i = 0; i < kCount; ++i) {
      double e = diagonal[i];
      for (int o = i + 1; o < kCount; ++o) e += density[o][i];
      best = std::max(best, e);
    }
    return best;
  }
};

// L = Σ_k M^k Le by the Neumann series, until a term adds less than 1e-9 relative.
std::vector<double> furnaceRadiance(const GridOperator& m, double le) {
  std::vector<double> term(kCount, le), sum = term;
  for (int k = 0; k < 1000; ++k) {
    term = m.apply(term);
    double added = 0.0, total = 0.0;
    for (int j = 0; j < kCount; ++j) {
      sum[j] += term[j];
      added += term[j];
      total += sum[j];
    }
    if (added < 1e-9 * total) break;
  }
  return sum;
}

double luminance(const std::vector<double>& l) {
  const Observer& obs = cie1931();
  double y = 0.0;
  for (int j = 0; j < kCount; ++j) {
    double nm = kLo + j;
    if (nm < 360.0) continue;
    y += obs.eval(nm).y * l[j] * (nm == 360.0 || nm == kHi ? 0.5 : 1.0);
  }
  return y / obs.yIntegral;
}

RenderResult renderIn(const SceneDescription& s, const char* repr, bool spectral = false) {
  RenderOptions o;
  o.representation = repr;
  o.spectralChannels = spectral;
  return render(s, o);
}

// Radiant energy of the pixels from full:STEP's bins, W m^-2 sr^-1: mean and its error.
testing::MeanAndError renderedEnergy(const RenderResult& r, double stepNm) {
  std::vector<double> e;
  for (int y = 0; y < r.film.height(); ++y)
    for (int x = 0; x < r.film.width(); ++x) {
      double sum = 0.0;
      for (int c = 0; c < r.film.spectralChannels(); ++c) sum += r.film.spectral(x, y, c) * stepNm;
      e.push_back(sum);
    }
  return testing::meanAndError(e);
}

// Blue light turned green: the glow shows in Y.
const char* kParametricBrightener = R"({"type": "fluorescent", "reflectance": 0.3,
    "excitation": {"gaussian": [440, 40], "scale": 0.65},
    "emission": {"gaussian": [530, 40]}, "quantum_yield": 0.9})";

TEST(FluorescenceFurnace, ParametricWallMatchesTheNeumannSeriesInFullAndHero) {
  const double le = 0.2;
  SceneDescription s = fluorescentFurnace(kParametricBrightener, le, 8);
  ASSERT_TRUE(s.materials[0].reradiation);
  GridOperator m(*s.materials[0].reradiation);
  std::vector<double> l = furnaceRadiance(m, le);
  const double expected = luminance(l);
  // The glow is a real part of the result: without reradiation Y = Le / (1 - r).
  ASSERT_GT(expected, 1.1 * le / (1.0 - 0.3));
  for (const char* repr : {"full:1", "full:5"}) {
    RenderResult r = renderIn(s, repr);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << repr;
    testing::MeanAndError y = testing::imageMeanY(r.film);
    EXPECT_NEAR(y.mean, expected, 5.0 * y.stderror + 5e-3 * expected) << repr;
  }
  SceneDescription h = fluorescentFurnace(kParametricBrightener, le, 64);
  RenderResult r = renderIn(h, "hero:4");
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
  testing::MeanAndError y = testing::imageMeanY(r.film);
  EXPECT_NEAR(y.mean, expected, 5.0 * y.stderror + 5e-3 * expected) << "+- " << y.stderror;
}

TEST(FluorescenceFurnace, NoWallIsBrighterThanItsEnergyBound) {
  const double le = 0.2;
  for (const std::string matrix :
       {"ciba12", "textyell", "herpiora", "ixcrlale", "php8hp1c", "polgree"}) {
    SceneDescription s =
        fluorescentFurnace(R"({"type": "fluorescent", "matrix": ")" + matrix + R"("})", le, 8);
    GridOperator m(*s.materials[0].reradiation);
    const double a = m.maxEnergyAlbedo();
    ASSERT_LT(a, 1.0) << matrix << ": cleaning must leave every column below unit energy";
    // The emitted energy over the simulated range, and the bound on what the furnace holds.
    const double bound = le * (kHi - kLo) / (1.0 - a);
    RenderResult r = renderIn(s, "full:5", true);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << matrix;
    EXPECT_LE(renderedEnergy(r, 5.0).mean, bound) << matrix;
    // And it holds what the series says: reradiation is neither lost nor invented. full:1's
    // bins are the series' 1 nm grid; its range starts at 300 nm only where the matrix
    // responds to UV.
    s.camera.width = s.camera.height = 8;
    r = renderIn(s, "full:1", true);
    testing::MeanAndError energy = renderedEnergy(r, 1.0);
    std::vector<double> l = furnaceRadiance(m, le);
    double exact = 0.0;
    for (int j = 0; j < kCount; ++j)
      if (kLo + j >= r.wavelengths.front() - 0.5) exact += l[j];
    EXPECT_NEAR(energy.mean, exact, 5.0 * energy.stderror + 5e-3 * exact)
        << matrix << ": +- " << energy.stderror;
  }
}

}  // namespace
}  // namespace prisme
