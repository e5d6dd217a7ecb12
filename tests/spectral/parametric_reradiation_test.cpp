// Parametric fluorescence: photon and energy conservation, refusals, presets.
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/scene_loader.h"
#include "spectral/cie.h"
#include "spectral/parametric_reradiation.h"

namespace prisme {
namespace {

CurvePtr gauss(double peak, double fwhm, double h) {
  return std::make_shared<ScaledCurve>(std::make_shared<GaussianCurve>(peak, fwhm), h);
}

// Energy out per energy in for light at excitation λi: reflectance plus the reradiated
// energy, integrated over emission at 0.5 nm.
double columnEnergy(const BispectralFunction& m, double i) {
  double e = m.eval(i, i);
  for (double o = i + 0.25; o <= kLambdaMax; o += 0.5) e += 0.5 * m.eval(o, i);
  return e;
}

// Photons out per photon absorbed (1 - reflectance) at λi.
double photonYield(const BispectralFunction& m, double i) {
  double p = 0.0;
  for (double o = i + 0.25; o <= kLambdaMax; o += 0.5) p += 0.5 * m.eval(o, i) * o / i;
  return p;
}

TEST(ParametricReradiation, PresetsConserveEnergyAndPhotonsAtEveryExcitation) {
  for (const std::string& name : reradiationPresetNames()) {
    auto p = reradiationPreset(name);
    ASSERT_TRUE(p) << name;
    EXPECT_FALSE(p->problem()) << name << ": " << p->problem().value_or("");
    for (double i = kLambdaMinUv; i <= kLambdaMax; i += 5.0) {
      EXPECT_LE(columnEnergy(*p, i), 1.0 + 1e-3) << name << " at " << i;
      // Photons: Φ a(λi) times the share of the emission band above λi, never more.
      double bound = p->quantumYield() * p->excitation()->eval(i);
      EXPECT_LE(photonYield(*p, i), bound * (1.0 + 2e-3) + 1e-9) << name << " at " << i;
    }
  }
  EXPECT_FALSE(reradiationPreset("nope"));
}

TEST(ParametricReradiation, WellBelowTheEmissionBandTheYieldIsTheQuantumYield) {
  ParametricReradiation p(std::make_shared<ConstantCurve>(0.1), gauss(350, 40, 0.8),
                          gauss(500, 40, 1.0), 0.6);
  // At 350 nm the whole emission band lies above: photons out = Φ a(350).
  EXPECT_NEAR(photonYield(p, 350.0), 0.6 * 0.8, 2e-3);
  EXPECT_EQ(p.eval(400.0, 500.0), 0.0);  // never anti-Stokes
  EXPECT_TRUE(p.excitedBelow(360.0));
  ParametricReradiation visible(std::make_shared<ConstantCurve>(0.1), gauss(450, 10, 0.8),
                                gauss(520, 40, 1.0), 0.6);
  EXPECT_FALSE(visible.excitedBelow(360.0)) << "a band at 450 nm is not excited in the UV";
}

TEST(ParametricReradiation, UnphysicalModelsAreRefused) {
  auto r = std::make_shared<ConstantCurve>(0.3);
  EXPECT_NE(ParametricReradiation(r, gauss(350, 40, 0.5), gauss(450, 40, 1), 1.2)
                .problem()
                .value_or("")
                .find("quantum yield"),
            std::string::npos);
  EXPECT_NE(ParametricReradiation(r, gauss(350, 40, 0.9), gauss(450, 40, 1), 0.5)
                .problem()
                .value_or("")
                .find("reflectance + excitation"),
            std::string::npos);
  EXPECT_NE(ParametricReradiation(r, gauss(500, 40, 0.5), gauss(450, 40, 1), 0.5)
                .problem()
                .value_or("")
                .find("anti-Stokes"),
            std::string::npos);
  // An infrared band would be normalised into the last visible bins; a band that has fallen
  // to a few percent by 830 nm is fine.
  EXPECT_NE(ParametricReradiation(r, gauss(350, 40, 0.5), gauss(900, 40, 1), 0.5)
                .problem()
                .value_or("")
                .find("where the rendered spectrum ends"),
            std::string::npos);
  EXPECT_FALSE(ParametricReradiation(r, gauss(350, 40, 0.5), gauss(800, 30, 1), 0.5).problem());
}

std::string sceneWith(const std::string& material) {
  return R"({"camera": {}, "materials": {"m": )" + material + "}}";
}

void expectSceneError(const std::string& material, const std::string& where,
                      const std::string& what) {
  try {
    parseScene(sceneWith(material), "fl.json");
    ADD_FAILURE() << "accepted " << material;
  } catch (const Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(ParametricReradiation, SceneMaterialsLoadAndBadOnesPointAtTheValue) {
  SceneDescription s = parseScene(sceneWith(R"({"type": "fluorescent", "reflectance": 0.1,
                    "excitation": {"gaussian": [350, 40], "scale": 0.8},
                    "emission": {"gaussian": [440, 50]}, "quantum_yield": 0.7})"),
                                  "fl.json");
  ASSERT_TRUE(s.materials[0].reradiation);
  EXPECT_TRUE(s.materials[0].reradiation->excitedBelow(360.0));
  parseScene(sceneWith(R"({"type": "fluorescent", "preset": "chlorophyll"})"), "fl.json");
  expectSceneError(R"({"type": "fluorescent", "preset": "ruby"})",
                   "fl.json:1:", "unknown fluorescent preset 'ruby'");
  expectSceneError(R"({"type": "fluorescent", "preset": "optical_brightner"})",
                   "fl.json:1:", "did you mean 'optical_brightener'?");
  expectSceneError(R"({"type": "fluorescent", "matrix": "ciba13"})",
                   "fl.json:1:", "did you mean 'ciba12'?");
  expectSceneError(R"({"type": "fluorescent", "excitation": 0.5, "emission": 1,
                       "quantum_yield": 1.5})",
                   "fl.json:", "quantum yield 1.5");
  expectSceneError(R"({"type": "fluorescent", "excitation": {"gaussian": [500, 30]},
                       "emission": {"gaussian": [450, 30]}})",
                   "fl.json:", "anti-Stokes");
  expectSceneError(R"({"type": "fluorescent", "matrix": "ciba12", "quantum_yield": 0.5})",
                   "fl.json:", "belongs to a parametric material");
  expectSceneError(R"({"type": "fluorescent", "reflectance": 0.5})",
                   "fl.json:", "needs 'matrix', 'preset'");
}

}  // namespace
}  // namespace prisme
