// Scalar textures through the whole render path. A glossy plane lit only by a point light:
// each pixel is the sum over its camera samples of f(wo, wi) I cos / r² (the bounce rays
// escape to black), which for an isotropic lobe does not depend on the tangent frame or on
// any further random number. So a render with a scalar texture equals, pixel for pixel, the
// render of the constant material that the texture holds there, up to float rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

constexpr int kSize = 64;

std::string scene(const std::string& material) {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [64, 64]},
  "render": {"spp": 4, "max_depth": 3, "seed": 11},
  "materials": {"m": )" +
         material + R"(},
  "shapes": [{"type": "quad", "material": "m",
              "vertices": [[1, -1, 0], [-1, -1, 0], [-1, 1, 0], [1, 1, 0]]}],
  "lights": [{"type": "point", "position": [0.3, 0.2, -3], "intensity": 10}]
})";
}

std::string cookTorrance(const std::string& roughness) {
  return R"({"type": "cook_torrance", "kd": 0, "ks": 1, "fresnel": "none", "roughness": )" +
         roughness + "}";
}

RenderResult run(const std::string& material, const char* representation) {
  RenderOptions o;
  o.representation = representation;
  RenderResult r = render(parseScene(scene(material), "scalar_texture.json"), o);
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
  return r;
}

double relativeDifference(const RenderResult& a, const RenderResult& b, int x, int y) {
  double worst = 0.0;
  Vec3d p = a.film.xyz(x, y), q = b.film.xyz(x, y);
  for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(p[i] - q[i]) / (1e-4 + q[i]));
  return worst;
}

// The quad covers pixels 10 to 53; its uv (0, 0) corner is the image's bottom left. With
// uv_scale [2, 2] the checkerboard's squares are the quadrants, split at pixel 32; pixels
// within 2 of a split or the edge see samples (and the filter) of both sides.
bool insideOneSquare(int x, int y) {
  auto ok = [](int c) { return (c >= 12 && c <= 29) || (c >= 35 && c <= 51); };
  return ok(x) && ok(y);
}
// Square `a` (floor(s) + floor(t) even): bottom left and top right. Film y runs down.
bool onSquareA(int x, int y) {
  return (x < 32) == (y >= 32);
}

class ScalarTextureRender : public ::testing::TestWithParam<const char*> {};

TEST_P(ScalarTextureRender, RoughnessCheckerboardRendersEachSquareAsItsConstant) {
  RenderResult textured =
      run(cookTorrance(R"({"checkerboard": [0.08, 0.35], "uv_scale": [2, 2]})"), GetParam());
  RenderResult smooth = run(cookTorrance("0.08"), GetParam());
  RenderResult rough = run(cookTorrance("0.35"), GetParam());
  double worst = 0.0, contrast = 0.0;
  int pixels = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (!insideOneSquare(x, y)) continue;
      const RenderResult& expected = onSquareA(x, y) ? smooth : rough;
      const RenderResult& other = onSquareA(x, y) ? rough : smooth;
      worst = std::max(worst, relativeDifference(textured, expected, x, y));
      contrast = std::max(contrast, relativeDifference(textured, other, x, y));
      ++pixels;
    }
  EXPECT_GT(pixels, 1000);
  EXPECT_LT(worst, 1e-4) << GetParam();
  // The two roughnesses must render far apart, or the comparison above proves nothing.
  EXPECT_GT(contrast, 0.5) << GetParam();
}

TEST_P(ScalarTextureRender, ConstantScalarTextureRendersExactlyAsTheConstant) {
  struct Case {
    std::string textured, constant;
  };
  const Case cases[] = {
      {cookTorrance(R"({"checkerboard": [0.2, 0.2]})"), cookTorrance("0.2")},
      {cookTorrance(R"([0.2, {"checkerboard": [0.2, 0.2]}])"), cookTorrance("0.2")},
      {R"({"type": "blinn_phong", "kd": 0.1, "ks": 0.8, "n": {"checkerboard": [40, 40]}})",
       R"({"type": "blinn_phong", "kd": 0.1, "ks": 0.8, "n": 40})"},
      {R"({"type": "ward", "kd": 0, "ks": 0.9, "roughness": {"checkerboard": [0.15, 0.15]}})",
       R"({"type": "ward", "kd": 0, "ks": 0.9, "roughness": 0.15})"},
  };
  for (const Case& c : cases) {
    RenderResult a = run(c.textured, GetParam()), b = run(c.constant, GetParam());
    double worst = 0.0, peak = 0.0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        worst = std::max(worst, relativeDifference(a, b, x, y));
        peak = std::max(peak, b.film.xyz(x, y).y);
      }
    EXPECT_LT(worst, 1e-4) << GetParam() << " " << c.textured;
    EXPECT_GT(peak, 0.01) << c.constant;  // the light reaches the camera
  }
}

INSTANTIATE_TEST_SUITE_P(Representations, ScalarTextureRender, ::testing::Values("rgb", "hero:4"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace prisme
