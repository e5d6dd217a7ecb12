// Scalar textures (and a textured mix weight or ambient coefficient) through the whole render
// path. A glossy plane lit only by a point light:
// each pixel is the sum over its camera samples of f(wo, wi) I cos / r² (the bounce rays
// escape to black), which for an isotropic lobe does not depend on the tangent frame or on
// any further random number. So a render with a scalar texture equals, pixel for pixel, the
// render of the constant material that the texture holds there, up to float rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "../textures/texture_files.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

constexpr int kSize = 64;

// `more`: further materials (`"name": {...}, `), for a mix to name.
std::string scene(const std::string& material, const std::string& more = "",
                  const std::string& integrator = "path") {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [64, 64]},
  "render": {"spp": 4, "max_depth": 3, "seed": 11, "integrator": ")" +
         integrator + R"("},
  "ambient": 0.5,
  "materials": {)" +
         more + R"("m": )" + material + R"(},
  "shapes": [{"type": "quad", "material": "m",
              "vertices": [[1, -1, 0], [-1, -1, 0], [-1, 1, 0], [1, 1, 0]]}],
  "lights": [{"type": "point", "position": [0.3, 0.2, -3], "intensity": 10}]
})";
}

std::string cookTorrance(const std::string& roughness) {
  return R"({"type": "cook_torrance", "kd": 0, "ks": 1, "fresnel": "none", "roughness": )" +
         roughness + "}";
}

// `file`: where the scene is taken to be (texture files are relative to it).
RenderResult run(const std::string& material, const char* representation,
                 const std::string& more = "", const std::string& integrator = "path",
                 const std::string& file = "scalar_texture.json") {
  RenderOptions o;
  o.representation = representation;
  RenderResult r = render(parseScene(scene(material, more, integrator), file), o);
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
  return r;
}

double relativeDifference(const RenderResult& a, const RenderResult& b, int x, int y) {
  double worst = 0.0;
  Vec3d p = a.film.xyz(x, y), q = b.film.xyz(x, y);
  for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(p[i] - q[i]) / (1e-4 + q[i]));
  return worst;
}

// The worst relative difference of `a` to `b` over the image, and b's brightest Y (that the
// light reaches the camera at all).
struct ImageMatch {
  double worst = 0.0, peak = 0.0;
};
ImageMatch matchImages(const RenderResult& a, const RenderResult& b) {
  ImageMatch m;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      m.worst = std::max(m.worst, relativeDifference(a, b, x, y));
      m.peak = std::max(m.peak, b.film.xyz(x, y).y);
    }
  return m;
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

// Each pixel inside a square against the render of `a` (square a) or `b`: the worst relative
// difference, and the least difference to the other material (how far apart the two are).
struct SquareMatch {
  double worst = 0.0, contrast = 0.0;
  int pixels = 0;
};
SquareMatch matchSquares(const RenderResult& textured, const RenderResult& a,
                         const RenderResult& b) {
  SquareMatch m;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (!insideOneSquare(x, y)) continue;
      const bool onA = onSquareA(x, y);
      m.worst = std::max(m.worst, relativeDifference(textured, onA ? a : b, x, y));
      m.contrast = std::max(m.contrast, relativeDifference(textured, onA ? b : a, x, y));
      ++m.pixels;
    }
  return m;
}

// Every pixel inside a square of `textured` renders as the constant that square holds (`a` or
// `b`), and the two constants render far apart, or the comparison proves nothing.
void expectEachSquareRendersAsItsConstant(const RenderResult& textured, const RenderResult& a,
                                          const RenderResult& b, double minContrast,
                                          const std::string& label) {
  SquareMatch m = matchSquares(textured, a, b);
  EXPECT_GT(m.pixels, 1000);
  EXPECT_LT(m.worst, 1e-4) << label;
  EXPECT_GT(m.contrast, minContrast) << label;
}

class ScalarTextureRender : public ::testing::TestWithParam<const char*> {};

TEST_P(ScalarTextureRender, RoughnessCheckerboardRendersEachSquareAsItsConstant) {
  RenderResult textured =
      run(cookTorrance(R"({"checkerboard": [0.08, 0.35], "uv_scale": [2, 2]})"), GetParam());
  RenderResult smooth = run(cookTorrance("0.08"), GetParam());
  RenderResult rough = run(cookTorrance("0.35"), GetParam());
  expectEachSquareRendersAsItsConstant(textured, smooth, rough, 0.5, GetParam());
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
    ImageMatch m = matchImages(a, b);
    EXPECT_LT(m.worst, 1e-4) << GetParam() << " " << c.textured;
    EXPECT_GT(m.peak, 0.01) << c.constant;  // the light reaches the camera
  }
}

// The mix's two materials, far apart in look: a glossy lobe and a diffuse one.
const char* const kMixed =
    R"("glossy": {"type": "cook_torrance", "kd": 0, "ks": 1, "fresnel": "none", "roughness": 0.1},
       "matte": {"type": "lambert", "kd": [0.7, 0.4, 0.2]}, )";
std::string mixWith(const std::string& weight) {
  return R"({"type": "mix", "materials": ["glossy", "matte"], "weight": )" + weight + "}";
}

// A weight of 1 on square a and 0 on square b: each square is one material alone. Between 0
// and 1 the shares at each hit are those of the constant weight the square holds.
TEST_P(ScalarTextureRender, MixWeightCheckerboardRendersEachSquareAsItsConstantWeight) {
  struct Case {
    const char *a, *b;
    double contrast;
  };
  for (const Case& c : {Case{"1", "0", 0.5}, Case{"0.25", "0.8", 0.2}}) {
    const std::string board =
        std::string(R"({"checkerboard": [)") + c.a + ", " + c.b + R"(], "uv_scale": [2, 2]})";
    expectEachSquareRendersAsItsConstant(run(mixWith(board), GetParam(), kMixed),
                                         run(mixWith(c.a), GetParam(), kMixed),
                                         run(mixWith(c.b), GetParam(), kMixed), c.contrast,
                                         std::string(GetParam()) + " weights " + c.a + ", " + c.b);
  }
}

// The lecture's local model adds Ia ka; with kd = ks = 0 that is all a pixel holds, so a
// textured ka shows each square's Ia ka.
TEST_P(ScalarTextureRender, AmbientCoefficientCheckerboardGivesEachSquareIaKa) {
  auto phong = [](const std::string& ka) {
    return R"({"type": "phong", "kd": 0, "ks": 0, "ka": )" + ka + "}";
  };
  RenderResult textured =
      run(phong(R"({"checkerboard": [0.2, [0.9, 0.6, 0.1]], "uv_scale": [2, 2]})"), GetParam(), "",
          "local");
  RenderResult a = run(phong("0.2"), GetParam(), "", "local");
  RenderResult b = run(phong("[0.9, 0.6, 0.1]"), GetParam(), "", "local");
  expectEachSquareRendersAsItsConstant(textured, a, b, 0.5, GetParam());
  // Ia ka, with Ia = 0.5 (Y of a flat spectrum is its value): square a's Y is 0.1 (hero's
  // few random wavelengths per pixel estimate it).
  EXPECT_NEAR(a.film.xyz(20, 40).y, 0.1, std::string(GetParam()) == "rgb" ? 1e-3 : 0.03);
}

// A glossy conductor: the Fresnel factor of its complex index scales the lobe.
std::string conductor(const std::string& eta, const std::string& k) {
  return R"({"type": "cook_torrance", "kd": 0, "ks": 1, "roughness": 0.2, "fresnel": "conductor",
             "eta": )" +
         eta + R"(, "k": )" + k + "}";
}

TEST_P(ScalarTextureRender, ConductorIndexCheckerboardRendersEachSquareAsItsConstantIndex) {
  RenderResult textured = run(conductor(R"({"checkerboard": [0.2, 1.2], "uv_scale": [2, 2]})",
                                        R"({"checkerboard": [3.5, 0.3], "uv_scale": [2, 2]})"),
                              GetParam());
  RenderResult metal = run(conductor("0.2", "3.5"), GetParam());
  RenderResult dull = run(conductor("1.2", "0.3"), GetParam());
  expectEachSquareRendersAsItsConstant(textured, metal, dull, 0.5, GetParam());
}

TEST_P(ScalarTextureRender, GreyIndexImageRendersAsTheConstantIndex) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "eta.exr", 1, 1, 3, {1.5f, 1.5f, 1.5f}, StoredAs::Float);
  testing::writeImage(dir / "k.exr", 1, 1, 3, {2.0f, 2.0f, 2.0f}, StoredAs::Float);
  const std::string file = (dir / "scene.json").string();
  RenderResult textured = run(conductor(R"({"texture": "eta.exr"})", R"({"texture": "k.exr"})"),
                              GetParam(), "", "path", file);
  RenderResult constant = run(conductor("1.5", "2"), GetParam(), "", "path", file);
  ImageMatch m = matchImages(textured, constant);
  EXPECT_LT(m.worst, 1e-4) << GetParam();
  EXPECT_GT(m.peak, 0.01);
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
