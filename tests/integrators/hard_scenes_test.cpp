// The hard-case suite, scenes/hard/: grazing view and light, total internal reflection,
// index-matched and very high-index glass, near-mirror roughness, a Phong exponent of 1e6,
// 1:1000 anisotropy, degenerate meshes, a closed mesh seen from inside at three scales, and
// spectra with narrow lines, a zero part and reflectances of exactly 0 and 1. Each scene is
// rendered at 16x16 in every representation; no sample may be NaN or Inf, and the mean
// luminance must match the scene's analytic value (or full:5's) within five standard errors
// plus a stated bias bound; where it is analytic, no pixel may stray from it by more than
// eight pixel standard deviations plus that bias (fireflies).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

const std::string kDir = std::string(PRISME_SOURCE_DIR) + "/scenes/hard/";

enum class Expect {
  Exactly,    // the mean equals `value` (analytic)
  AtMost,     // energy conservation only: the mean does not exceed `value`
  LikeFull5,  // the mean equals full:5's (no closed form for the spectrum)
};

struct Case {
  const char* file;
  Expect expect;
  double value;  // analytic mean Y, or the upper bound
  double bias;   // allowed deviation beyond five standard errors (depth cut-off, tessellation)
};

const Case kCases[] = {
    // L = Le / (1 - albedo) = 1 in a closed diffuse box; 0.5^64 of it is lost to max_depth.
    {"enclosure.json", Expect::Exactly, 1.0, 1e-3},
    {"enclosure_milli.json", Expect::Exactly, 1.0, 1e-3},
    {"enclosure_1e5.json", Expect::Exactly, 1.0, 1e-3},
    {"enclosure_inverted.json", Expect::Exactly, 1.0, 1e-3},
    {"enclosure_black.json", Expect::Exactly, 1.0, 1e-4},
    {"enclosure_f11.json", Expect::LikeFull5, 0.0, 0.01},
    {"enclosure_partial_illuminant.json", Expect::LikeFull5, 0.0, 0.01},
    // White furnaces: lossless materials in a uniform environment of radiance 1.
    {"glass_index_matched.json", Expect::Exactly, 1.0, 1e-4},
    {"glass_total_internal_reflection.json", Expect::Exactly, 1.0, 0.01},
    {"mirror.json", Expect::Exactly, 1.0, 1e-4},
    {"rough_1e-6.json", Expect::Exactly, 1.0, 1e-3},
    {"rough_1e-4.json", Expect::Exactly, 1.0, 0.01},
    {"reflectance_one.json", Expect::Exactly, 1.0, 0.01},
    {"degenerate_mesh.json", Expect::Exactly, 1.0, 0.01},
    {"grazing_view.json", Expect::Exactly, 1.0, 0.01},
    {"grazing_light.json", Expect::Exactly, 1.0, 0.01},
    // Lossy by construction or trapping light past max_depth: only bounded.
    {"glass_eta_1000.json", Expect::AtMost, 1.0, 1e-3},
    {"phong_1e6.json", Expect::AtMost, 1.0, 1e-3},
    {"anisotropic_1000.json", Expect::AtMost, 1.0, 1e-3},
};

struct Measured {
  double mean = 0.0, standardError = 0.0, largestDeviation = 0.0;
};

Measured measure(const RenderResult& r, double around) {
  const Film& f = r.film;
  double sum = 0.0, sum2 = 0.0, worst = 0.0;
  int n = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      double v = f.xyz(x, y).y;
      EXPECT_TRUE(std::isfinite(v));
      sum += v;
      sum2 += v * v;
      worst = std::max(worst, std::abs(v - around));
      ++n;
    }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1)), worst};
}

// The bare uniform environment of radiance 1: what a representation makes of a flat spectrum
// (Meyer's weights give 0.9991 rather than 1, since they keep D65, not E, exactly white).
SceneDescription bareEnvironment() {
  SceneDescription scene = loadScene(kDir + "glass_index_matched.json");
  scene.shapes.clear();
  scene.materials.clear();
  return scene;
}

TEST(HardScenes, EveryRepresentationIsFiniteAndMatchesTheAnalyticOrFull5Mean) {
  for (const Case& c : kCases) {
    SceneDescription scene = loadScene(kDir + c.file);
    std::optional<Measured> full5;  // rendered first: the reference without a closed form
    for (const char* repr : {"full:5", "rgb", "meyer", "hero:4", "full:10"}) {
      RenderOptions o;
      o.representation = repr;
      RenderResult r = render(scene, o);
      std::string what = std::string(c.file) + " in " + repr;
      EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << what;
      Measured m = measure(r, c.value);
      if (!full5) full5 = m;
      // The analytic value in this representation's units: c.value times its flat response.
      Measured flat = measure(render(bareEnvironment(), o), 1.0);
      double target = c.value * flat.mean;
      double bound = 5.0 * std::hypot(m.standardError, c.value * flat.standardError) + c.bias;
      switch (c.expect) {
        case Expect::Exactly: {
          EXPECT_NEAR(m.mean, target, bound) << what;
          // Fireflies: every pixel estimates the same value, so none may stray further from
          // it than eight pixel standard deviations (a Gaussian's 1e-15 tail) plus the bias.
          double pixelSigma = m.standardError * std::sqrt(double(r.film.width() * r.film.height()));
          EXPECT_LE(measure(r, target).largestDeviation, 8.0 * pixelSigma + c.bias + 1e-6)
              << what << ": a pixel strays like a firefly";
          break;
        }
        case Expect::AtMost:
          EXPECT_LE(m.mean, target + bound) << what;
          break;
        case Expect::LikeFull5:
          // Meyer's four fixed samples miss narrow lines and sharp edges (README: 14.6 dE2000
          // under F11); only their finiteness is asserted.
          if (std::string(repr) != "meyer") {
            EXPECT_NEAR(
                m.mean, full5->mean,
                5.0 * std::hypot(m.standardError, full5->standardError) + c.bias * full5->mean)
                << what;
          }
          break;
      }
    }
  }
}

// The grazing scenes with the plane's material replaced by `material` (JSON text).
SceneDescription grazingWith(const std::string& file, const std::string& material) {
  std::ifstream in(kDir + file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  size_t key = text.find("\"materials\"");
  size_t open = text.find('{', key), close = open;
  for (int depth = 0; close < text.size(); ++close) {
    depth += text[close] == '{' ? 1 : text[close] == '}' ? -1 : 0;
    if (depth == 0) break;
  }
  text.replace(open, close - open + 1, "{\"m\": " + material + "}");
  return parseScene(text, kDir + file);
}

// Grazing view (cos ~ 1e-6 at the far pixels, under a uniform environment of radiance 1)
// and grazing light (a directional light at cos 1e-6, E cos = pi) on every reflection model:
// no sample may be NaN or Inf, and a model that conserves energy reflects no more than it
// receives (at most 1 in both scenes). Phong classic and Ward 1992 do not conserve energy
// by construction (README), so only their finiteness is asserted.
TEST(HardScenes, GrazingViewAndLightStayFiniteAndBoundedOnEveryModel) {
  struct Model {
    const char* json;
    bool conserves;
  };
  const Model models[] = {
      {R"({"type": "lambert", "kd": 1})", true},
      {R"({"type": "phong", "kd": 0.5, "ks": 0.5, "n": 50})", true},
      {R"({"type": "phong_classic", "kd": 0.5, "ks": 0.5, "n": 50})", false},
      {R"({"type": "blinn_phong", "kd": 0.5, "ks": 0.5, "n": 50})", true},
      {R"({"type": "mirror"})", true},
      {R"({"type": "dielectric", "eta": 1.5})", true},
      {R"({"type": "conductor", "metal": "gold"})", true},
      {R"({"type": "cook_torrance", "kd": 0.2, "ks": 0.8, "roughness": 0.3})", true},
      {R"({"type": "cook_torrance", "roughness": 1e-4, "fresnel": "conductor", "metal": "au"})",
       true},
      {R"({"type": "cook_torrance", "roughness": 1, "shadowing": "torrance_sparrow"})", true},
      {R"({"type": "ward", "kd": 0.2, "ks": 0.8, "roughness": [0.05, 0.5]})", true},
      {R"({"type": "ward", "ks": 1, "roughness": 0.2, "form": "ward1992"})", false},
  };
  for (const char* file : {"grazing_view.json", "grazing_light.json"})
    for (const Model& model : models) {
      SceneDescription scene = grazingWith(file, model.json);
      for (const char* repr : {"rgb", "meyer", "hero:4", "full:5"}) {
        RenderOptions o;
        o.representation = repr;
        RenderResult r = render(scene, o);
        std::string what = std::string(file) + " " + model.json + " in " + repr;
        EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << what;
        Measured m = measure(r, 0.0);
        EXPECT_TRUE(std::isfinite(m.mean)) << what;
        if (model.conserves) {
          EXPECT_LE(m.mean, 1.0 + 5.0 * m.standardError + 0.01) << what;
        }
      }
    }
}

TEST(HardScenes, IndexMatchedGlassIsInvisible) {
  // eta = 1: no interface. Every pixel equals the scene without the sphere, rendered with the
  // same seed (the same wavelengths per sample), in every representation.
  SceneDescription scene = loadScene(kDir + "glass_index_matched.json");
  for (const char* repr : {"rgb", "meyer", "hero:4", "full:10"}) {
    RenderOptions o;
    o.representation = repr;
    RenderResult with = render(scene, o), without = render(bareEnvironment(), o);
    double worst = 0.0;
    for (int y = 0; y < with.film.height(); ++y)
      for (int x = 0; x < with.film.width(); ++x)
        worst = std::max(worst, std::abs(with.film.xyz(x, y).y - without.film.xyz(x, y).y));
    EXPECT_LT(worst, 1e-5) << repr;
  }
}

// The closed box seen from inside, every point scaled by `s`: the camera, the walls (which
// are its emitters) and so the spawned rays' offsets and the light samples' normals.
SceneDescription enclosureAtScale(float s) {
  SceneDescription scene = loadScene(kDir + "enclosure.json");
  scene.camera.position *= s;
  scene.camera.lookAt *= s;
  for (ShapeDescription& shape : scene.shapes)
    for (Vec3& p : shape.mesh.positions) p *= s;
  return scene;
}

TEST(HardScenes, TheClosedBoxRendersTheSameFromAHundredMillionthToThreeBillionUnits) {
  // L = 1 everywhere inside at every scale. Offsets that did not scale with the geometry let
  // paths leak out of a small box (0.56 at 1e-6); a light normal computed in float was zero
  // for walls longer than ~4e9 (3e9 lost every light sample). Same seed, same samples: the
  // scaled renders may differ from scale 1 only by rounding.
  for (const char* integrator : {"path", "whitted"}) {
    RenderOptions o;
    o.representation = "rgb";
    o.integrator = integrator;
    const Measured one = measure(render(enclosureAtScale(1.0f), o), 1.0);
    for (float s : {1e-8f, 1e-6f, 1e-3f, 1e5f, 3e9f}) {
      RenderResult r = render(enclosureAtScale(s), o);
      EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
      EXPECT_NEAR(measure(r, 1.0).mean, one.mean, 1e-3) << integrator << " at scale " << s;
    }
  }
}

}  // namespace
}  // namespace prisme
