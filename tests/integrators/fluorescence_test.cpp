// Fluorescence through the whole render path: a fluorescent Lambertian plane under a
// directional light, against the matrix-vector product M E computed here from the
// measured matrix at its own 10 nm interval.
#include <gtest/gtest.h>

#include "integrators/prepared_scene.h"
#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "sample_stats.h"
#include "scene/scene_loader.h"
#include "spectral/bins_representation.h"
#include "spectral/cie.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// A plane of `material` seen from above, lit straight down by a directional light.
SceneDescription litPlane(const std::string& material, const std::string& irradiance) {
  return parseScene(R"({
    "camera": {"position": [0, 3, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 20,
               "resolution": [4, 4]},
    "render": {"spp": 1, "max_depth": 1},
    "materials": {"m": )" +
                        material + R"(},
    "shapes": [{"type": "quad", "material": "m",
                "vertices": [[-5, 0, -5], [-5, 0, 5], [5, 0, 5], [5, 0, -5]]}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": )" +
                        irradiance + R"(}]
  })",
                    "<fluorescent plane>");
}

RenderResult renderIn(const SceneDescription& s, const char* repr, bool spectral = false) {
  RenderOptions o;
  o.representation = repr;
  o.spectralChannels = spectral;
  return render(s, o);
}

// Y of the plane: L(λo) = (1/π) [r(λo) E(λo) + Σ_i D(λo, λi) E(λi)], the sum over the
// matrix's excitation bands, on the matrix's 10 nm emission grid; outside 380-780 nm only
// the end reflectances (the render holds them there). Trapezoid rule over 360-830 nm, the
// observer normalised as the renderer's Y (∫ ȳ of the 1 nm table).
double expectedY(const ReradiationMatrix& m, const SpectralCurve& e) {
  const Observer& obs = cie1931();
  double y = 0.0;
  for (double nm = 360.0; nm <= 830.0 + 1e-9; nm += 10.0) {
    double l = m.reflectance(nm) * e.eval(nm);
    for (size_t o = 0; o < m.emission().size(); ++o) {
      if (std::abs(m.emission()[o] - nm) > 1e-9) continue;
      for (size_t i = 0; i < m.excitation().size(); ++i)
        if (m.excitation()[i] < nm - 1e-9) l += m.value(o, i) * e.eval(m.excitation()[i]);
    }
    double w = (nm == 360.0 || nm > 829.0) ? 5.0 : 10.0;
    y += w * obs.eval(nm).y * l / kPi;
  }
  return y / obs.yIntegral;
}

double meanY(const RenderResult& r) {
  return r.film.meanXyz().y;
}

// The image mean within five standard errors of the pixel mean (pixels are independent
// estimates of one uniform radiance).
void expectHeroMean(const RenderResult& r, double expected) {
  testing::MeanAndError s = testing::imageMeanY(r.film);
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
  EXPECT_NEAR(s.mean, expected, 5.0 * s.stderror + 1e-3 * expected)
      << "standard error " << s.stderror;
}

TEST(Fluorescence, MeasuredBrightenerUnderD65MatchesTheMatrixProductInFull) {
  const ReradiationMatrix& ciba = measuredReradiation("ciba12");
  SceneDescription s = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  ASSERT_TRUE(s.needsUvRange()) << "D65 excites the brightener below 360 nm";
  const double expected = expectedY(ciba, *namedSpectrum("d65"));
  // full:10 samples the matrix exactly at its grid; full:5 and full:1 interpolate it.
  EXPECT_NEAR(meanY(renderIn(s, "full:10")), expected, 5e-3 * expected);
  EXPECT_NEAR(meanY(renderIn(s, "full:5")), expected, 5e-3 * expected);
  EXPECT_NEAR(meanY(renderIn(s, "full:1")), expected, 5e-3 * expected);
  // hero:4 samples excitation wavelengths from the matrix; it estimates the integral of the
  // interpolated matrix, as full:1 sums it.
  SceneDescription h = s;
  h.camera.width = h.camera.height = 32;
  h.render.spp = 64;
  expectHeroMean(renderIn(h, "hero:4"), meanY(renderIn(s, "full:1")));
  // The fluorescent part is a real share of the result: the diagonal alone is darker.
  SceneDescription diag = litPlane(R"({"type": "lambert", "kd": 0.5})", R"("d65")");
  diag.materials[0].kd = s.materials[0].kd;
  EXPECT_LT(meanY(renderIn(diag, "full:10")), 0.97 * expected);
}

TEST(Fluorescence, RepresentationsWithoutReradiationRenderTheDiagonalAndSaySo) {
  SceneDescription s = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  SceneDescription diag = litPlane(R"({"type": "lambert", "kd": 0.5})", R"("d65")");
  diag.materials[0].kd = s.materials[0].kd;
  for (const char* repr : {"rgb", "meyer"}) {
    RenderResult f = renderIn(s, repr), d = renderIn(diag, repr);
    EXPECT_NE(f.droppedEffects.find("fluorescence"), std::string::npos) << repr;
    EXPECT_TRUE(d.droppedEffects.empty()) << repr;
    EXPECT_NEAR(meanY(f), meanY(d), 1e-6 * meanY(d)) << repr;
  }
  EXPECT_TRUE(renderIn(s, "full:5").droppedEffects.empty());
  EXPECT_TRUE(renderIn(s, "hero:4").droppedEffects.empty());
  // Lit only outside its excitation band (red light on a UV absorber), nothing reradiates:
  // its diagonal is the whole answer and nothing is said to be dropped.
  SceneDescription red = litPlane(
      R"({"type": "fluorescent", "excitation": {"gaussian": [360, 20]}, "emission": {"gaussian": [450, 30]}})",
      R"({"gaussian": [650, 10]})");
  for (const char* repr : {"rgb", "meyer", "full:5"})
    EXPECT_TRUE(renderIn(red, repr).droppedEffects.empty())
        << repr << ": " << renderIn(red, repr).droppedEffects;
}

TEST(Fluorescence, ADiagonalOnlyMatrixRendersAsTheSameLambertMaterial) {
  const ReradiationMatrix& ciba = measuredReradiation("ciba12");
  std::vector<std::vector<double>> values(ciba.emission().size(),
                                          std::vector<double>(ciba.excitation().size(), 0.0));
  for (size_t o = 0; o < ciba.emission().size(); ++o)
    for (size_t i = 0; i < ciba.excitation().size(); ++i)
      if (ciba.emission()[o] == ciba.excitation()[i]) values[o][i] = ciba.value(o, i);
  auto diagonalOnly = std::make_shared<const ReradiationMatrix>(
      "diagonal", ciba.emission(), ciba.excitation(), std::move(values));
  SceneDescription f = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  f.materials[0].reradiation = diagonalOnly;
  SceneDescription l = litPlane(R"({"type": "lambert", "kd": 0.5})", R"("d65")");
  l.materials[0].kd = f.materials[0].kd;
  for (const char* repr : {"full:5", "full:10", "hero:4"}) {
    double a = meanY(renderIn(f, repr)), b = meanY(renderIn(l, repr));
    EXPECT_NEAR(a, b, 1e-5 * b) << repr;
  }
}

// UV only (a box spectrum over 300-350 nm, zero from 351 nm on, where the observer is
// still zero): reflection keeps it invisible, the brightener turns it blue where its
// matrix says.
TEST(Fluorescence, PureUvLightLeavesReflectionBlackAndLightsTheBrightenerAtItsPeak) {
  const std::string uv = "[[299, 0], [300, 1], [350, 1], [351, 0]]";
  SceneDescription plain = litPlane(R"({"type": "lambert", "kd": 0.9})", uv);
  EXPECT_EQ(meanY(renderIn(plain, "full:5")), 0.0);
  SceneDescription f = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", uv);
  RenderResult r = renderIn(f, "full:10", true);
  EXPECT_GT(meanY(r), 1e-3);
  // hero draws excitation wavelengths below its observed range: it sees the glow too, at
  // the brightness full:10 finds (a statistical bound).
  SceneDescription h = f;
  h.camera.width = h.camera.height = 32;
  h.render.spp = 64;
  expectHeroMean(renderIn(h, "hero:4"), meanY(renderIn(f, "full:1")));
  // The emission peak of M E on the matrix grid.
  const ReradiationMatrix& ciba = measuredReradiation("ciba12");
  double best = 0.0, peakNm = 0.0;
  for (size_t o = 0; o < ciba.emission().size(); ++o) {
    double l = 0.0;
    for (size_t i = 0; i < ciba.excitation().size(); ++i)
      if (ciba.excitation()[i] <= 350.0 && ciba.excitation()[i] < ciba.emission()[o])
        l += ciba.value(o, i);
    if (l > best) {
      best = l;
      peakNm = ciba.emission()[o];
    }
  }
  int peakChannel = 0;
  for (int c = 0; c < r.film.spectralChannels(); ++c)
    if (r.film.spectral(1, 1, c) > r.film.spectral(1, 1, peakChannel)) peakChannel = c;
  EXPECT_NEAR(r.wavelengths[peakChannel], peakNm, 1e-3);
  EXPECT_GT(peakNm, 400.0);
  EXPECT_LT(peakNm, 480.0);
}

// A parametric brightener under D65: the expected Y integrates the model's definition
// directly (not the material's eval), at 1 nm in both wavelengths.
TEST(Fluorescence, ParametricBrightenerUnderD65MatchesItsClosedForm) {
  SceneDescription s = litPlane(R"({"type": "fluorescent", "reflectance": 0.1,
      "excitation": {"gaussian": [350, 40], "scale": 0.8},
      "emission": {"gaussian": [440, 50]}, "quantum_yield": 0.7})",
                                R"("d65")");
  CurvePtr d65 = namedSpectrum("d65");
  auto g = [](double x, double peak, double fwhm) {
    return std::exp(-4.0 * std::log(2.0) * (x - peak) * (x - peak) / (fwhm * fwhm));
  };
  double norm = 0.0;
  for (double x = 300.0; x <= 830.0; x += 0.25) norm += 0.25 * g(x, 440, 50);
  const Observer& obs = cie1931();
  double y = 0.0;
  for (double o = 360.0; o <= 830.0; o += 1.0) {
    double l = 0.1 * d65->eval(o);
    for (double i = 300.0; i < o; i += 1.0)
      l += 0.7 * 0.8 * g(i, 350, 40) * g(o, 440, 50) / norm * (i / o) * d65->eval(i);
    y += obs.eval(o).y * l / kPi * ((o == 360.0 || o == 830.0) ? 0.5 : 1.0);
  }
  const double expected = y / obs.yIntegral;
  for (const char* repr : {"full:1", "full:5"})
    EXPECT_NEAR(meanY(renderIn(s, repr)), expected, 5e-3 * expected) << repr;
  // hero:4 samples the excitation wavelength: a statistical bound from the pixel scatter.
  s.camera.width = s.camera.height = 32;
  s.render.spp = 64;
  expectHeroMean(renderIn(s, "hero:4"), expected);
}

// Light choice for next-event estimation: by luminance a black light is worth almost
// nothing, but with a fluorescent material its UV is what makes the image, so lights are
// then chosen by radiant power over the simulated range.
TEST(Fluorescence, ABlackLightIsChosenByItsPowerWhenSomethingFluoresces) {
  auto lightShare = [](const std::string& material) {
    SceneDescription s = parseScene(R"({"camera": {}, "materials": {"m": )" + material + R"(},
        "lights": [{"type": "point", "position": [0, 1, 0], "intensity": {"name": "blacklight_365", "scale": 300}},
                   {"type": "point", "position": [0, 1, 0], "intensity": {"name": "d65", "scale": 0.1}}]})",
                                    "<lights>");
    SceneGeometry g(s);
    BinsRepresentation<128> repr(5.0, kLambdaMinUv);
    PreparedScene<BinsRepresentation<128>> p(repr, s, g);
    return p.lightPmf[0];
  };
  EXPECT_GT(lightShare(R"({"type": "fluorescent", "preset": "optical_brightener"})"), 0.5);
  EXPECT_LT(lightShare(R"({"type": "lambert", "kd": 0.5})"), 0.2);
}

Vec3d meanReradiated(const Film& f) {
  Vec3d s(0.0);
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) s += f.reradiated(x, y);
  return s / static_cast<double>(f.width() * f.height());
}

// The reradiated layer holds exactly what fluorescence adds: the fluorescent material minus
// its non-fluorescent twin (the matrix's diagonal), and nothing for the twin itself.
TEST(Fluorescence, ReradiatedLayerHoldsWhatTheDiagonalTwinLacks) {
  SceneDescription f = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  SceneDescription twin =
      litPlane(R"({"type": "fluorescent", "matrix": "ciba12", "diagonal_only": true})", R"("d65")");
  RenderOptions o;
  o.reradiatedLayer = true;
  o.representation = "full:5";
  RenderResult rf = render(f, o), rt = render(twin, o);
  ASSERT_TRUE(rf.film.hasReradiatedLayer());
  const double glow = meanY(rf) - meanY(rt);
  ASSERT_GT(glow, 0.02 * meanY(rf));
  EXPECT_NEAR(meanReradiated(rf.film).y, glow, 1e-4 * meanY(rf));
  EXPECT_EQ(meanReradiated(rt.film).y, 0.0);
  // The layer changes nothing else: the image is the one rendered without it.
  EXPECT_EQ(meanY(rf), meanY(renderIn(f, "full:5")));
  // Hero: the channels that changed wavelength, within a statistical bound of full:1's glow.
  SceneDescription h = f;
  h.camera.width = h.camera.height = 32;
  h.render.spp = 64;
  o.representation = "hero:4";
  RenderResult rh = render(h, o);
  std::vector<double> values;
  for (int y = 0; y < rh.film.height(); ++y)
    for (int x = 0; x < rh.film.width(); ++x) values.push_back(rh.film.reradiated(x, y).y);
  testing::MeanAndError s = testing::meanAndError(values);
  const double glow1 = meanY(renderIn(f, "full:1")) - meanY(renderIn(twin, "full:1"));
  EXPECT_NEAR(s.mean, glow1, 5.0 * s.stderror + 1e-3 * glow1) << "+- " << s.stderror;
}

// Under a black light (spectra/blacklight_365.spd: a few mercury lines) hero draws excitation
// wavelengths partly by the lights' spectrum; it must still find the brightness full:1 sums.
TEST(Fluorescence, HeroUnderABlackLightMatchesFull) {
  SceneDescription f =
      litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("blacklight_365")");
  const double expected = meanY(renderIn(f, "full:1"));
  ASSERT_GT(expected, 0.0);
  f.camera.width = f.camera.height = 32;
  f.render.spp = 64;
  expectHeroMean(renderIn(f, "hero:4"), expected);
}

// A fluorescent layer inside a mix: each hit is shaded by one of the mix's materials, drawn
// by weight, so the image is the weighted mean of the two materials' images.
TEST(Fluorescence, AMixWithAFluorescentLayerIsTheWeightedMeanOfItsMaterials) {
  auto scene = [](const std::string& material) {
    SceneDescription s = parseScene(R"({
      "camera": {"position": [0, 3, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 20,
                 "resolution": [32, 32]},
      "render": {"spp": 64, "max_depth": 1},
      "materials": {"paper": {"type": "fluorescent", "matrix": "ciba12"},
                    "paint": {"type": "lambert", "kd": 0.2},
                    "m": )" + material + R"(},
      "shapes": [{"type": "quad", "material": "m",
                  "vertices": [[-5, 0, -5], [-5, 0, 5], [5, 0, 5], [5, 0, -5]]}],
      "lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": "d65"}]
    })",
                                    "<mix>");
    return s;
  };
  SceneDescription mixed =
      scene(R"({"type": "mix", "materials": ["paper", "paint"], "weight": 0.3})");
  // Each material alone is noise-free in full (a plane under a directional light); hero
  // estimates what full:1 sums.
  SceneDescription paper = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  SceneDescription paint = litPlane(R"({"type": "lambert", "kd": 0.2})", R"("d65")");
  for (const char* repr : {"full:5", "hero:4"}) {
    const char* reference = std::string(repr) == "hero:4" ? "full:1" : repr;
    const double expected =
        0.3 * meanY(renderIn(paper, reference)) + 0.7 * meanY(renderIn(paint, reference));
    RenderResult r = renderIn(mixed, repr);
    EXPECT_TRUE(r.droppedEffects.empty()) << repr;
    expectHeroMean(r, expected);
  }
  // Without reradiation the mix is its diagonal, and says so.
  RenderResult rgb = renderIn(mixed, "rgb");
  EXPECT_NE(rgb.droppedEffects.find("fluorescence"), std::string::npos);
}

// A textured weight: the material drawn at each hit follows the weight there. With 1 and 0
// the squares of the checkerboard are each one material alone (full is noise-free on a
// plane under a directional light), and between them the expectation is the weighted mean.
TEST(Fluorescence, AMixWithATexturedWeightDrawsEachHitsMaterialByTheWeightThere) {
  auto scene = [](const std::string& weight) {
    return parseScene(R"({
      "camera": {"position": [0, 3, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 20,
                 "resolution": [32, 32]},
      "render": {"spp": 16, "max_depth": 1},
      "materials": {"paper": {"type": "fluorescent", "matrix": "ciba12"},
                    "paint": {"type": "lambert", "kd": 0.2},
                    "m": {"type": "mix", "materials": ["paper", "paint"], "weight": )" +
                          weight + R"(}},
      "shapes": [{"type": "quad", "material": "m",
                  "vertices": [[-5, 0, -5], [-5, 0, 5], [5, 0, 5], [5, 0, -5]]}],
      "lights": [{"type": "directional", "direction": [0, -1, 0], "irradiance": "d65"}]
    })",
                      "<textured mix>");
  };
  const double paper = meanY(
      renderIn(litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")"), "full:5"));
  const double paint =
      meanY(renderIn(litPlane(R"({"type": "lambert", "kd": 0.2})", R"("d65")"), "full:5"));
  ASSERT_GT(std::abs(paper - paint), 0.1 * paint);
  // uv_scale 2 puts the corner of four squares at the image centre (pixel 16).
  RenderResult r = renderIn(scene(R"({"checkerboard": [1, 0], "uv_scale": [2, 2]})"), "full:5");
  EXPECT_TRUE(r.droppedEffects.empty());
  int onPaper = 0, onPaint = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      if (x == 15 || x == 16 || y == 15 || y == 16) continue;  // samples on both sides
      const double v = r.film.xyz(x, y).y;
      const bool isPaper = std::abs(v - paper) < 1e-4 * paper;
      EXPECT_TRUE(isPaper || std::abs(v - paint) < 1e-4 * paint) << x << " " << y << " " << v;
      // Diagonal squares hold the same material.
      EXPECT_EQ(isPaper, (x < 16) == (y < 16)) << x << " " << y;
      (isPaper ? onPaper : onPaint) += 1;
    }
  EXPECT_EQ(onPaper, onPaint);
  // A textured weight of 0.3 everywhere: the weighted mean, as the constant weight gives.
  RenderResult third = renderIn(scene(R"({"checkerboard": [0.3, 0.3]})"), "full:5");
  expectHeroMean(third, 0.3 * paper + 0.7 * paint);
}

// The lecture's integrators stop at reflection: they render a fluorescent material as its
// diagonal, in every representation, and say so.
TEST(Fluorescence, LocalAndWhittedRenderTheDiagonalAndSaySo) {
  SceneDescription f = litPlane(R"({"type": "fluorescent", "matrix": "ciba12"})", R"("d65")");
  SceneDescription twin =
      litPlane(R"({"type": "fluorescent", "matrix": "ciba12", "diagonal_only": true})", R"("d65")");
  for (const char* integrator : {"local", "whitted"})
    for (const char* repr : {"full:5", "hero:4"}) {
      RenderOptions o;
      o.integrator = integrator;
      o.representation = repr;
      RenderResult a = render(f, o), b = render(twin, o);
      EXPECT_NE(a.droppedEffects.find("fluorescence"), std::string::npos) << integrator << repr;
      EXPECT_EQ(b.droppedEffects.find("fluorescence"), std::string::npos) << integrator << repr;
      EXPECT_NEAR(meanY(a), meanY(b), 1e-6 * meanY(b)) << integrator << " " << repr;
    }
}

}  // namespace
}  // namespace prisme
