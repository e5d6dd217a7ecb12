// Textured materials through the whole render path: a constant texture renders as the
// constant colour, and a texture-mapped plane under a uniform environment shows each texel's
// closed-form radiance kd E / π = kd Le.
#include <gtest/gtest.h>

#include <cmath>

#include "../textures/texture_files.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"
#include "textures/tile_cache.h"

namespace prisme {
namespace {

// A unit environment (Le = 1, Y = 1 in every representation) around one shape.
std::string scene(const std::string& kd, const std::string& shape, int size, int spp) {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [)" +
         std::to_string(size) + ", " + std::to_string(size) + R"(]},
  "render": {"spp": )" +
         std::to_string(spp) +
         R"(, "max_depth": 4, "seed": 7},
  "materials": {"m": {"type": "lambert", "kd": )" +
         kd + R"(}},
  "shapes": [)" +
         shape +
         R"(],
  "lights": [{"type": "environment", "radiance": 1}]
})";
}

const char* const kSphere =
    R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})";
// uv (0, 0) at (1, -1): from the camera on -z that corner is the image's bottom left.
const char* const kQuad =
    R"({"type": "quad", "material": "m", "vertices": [[1, -1, 0], [-1, -1, 0], [-1, 1, 0], [1, 1, 0]]})";

class TextureRender : public ::testing::TestWithParam<const char*> {};

TEST_P(TextureRender, ConstantTextureRendersAsTheConstantColour) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "c.exr", 1, 1, 3, {0.6f, 0.3f, 0.2f}, StoredAs::Float);
  const std::string file = (dir / "scene.json").string();
  RenderOptions o;
  o.representation = GetParam();
  RenderResult textured =
      render(parseScene(scene(R"({"texture": "c.exr"})", kSphere, 24, 8), file), o);
  RenderResult constant = render(parseScene(scene("[0.6, 0.3, 0.2]", kSphere, 24, 8), file), o);
  ASSERT_EQ(textured.stats.nonFiniteSamples, 0u);
  // Same samples, same paths: the two differ only by float rounding of the texel lookup (and
  // for spectral representations the sigmoid in float against the curve in double).
  double worst = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      Vec3d a = textured.film.xyz(x, y), b = constant.film.xyz(x, y);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / (1e-3 + b[i]));
    }
  EXPECT_LT(worst, 1e-4) << GetParam();
}

TEST_P(TextureRender, TexelRegionsOfALitPlaneHaveRadianceKdTimesEOverPi) {
  auto dir = testing::textureTestDir();
  // Greys, top row first as files store them: (0, 1) = 0.6, (1, 1) = 0.8, (0, 0) = 0.2,
  // (1, 0) = 0.4. Grey reflectances are flat, so Y = kd Le exactly in every representation.
  testing::writeImage(dir / "g.exr", 2, 2, 1, {0.6f, 0.8f, 0.2f, 0.4f}, StoredAs::Float);
  const int size = 64;
  RenderOptions o;
  o.representation = GetParam();
  RenderResult r =
      render(parseScene(scene(R"({"texture": "g.exr", "filter": "nearest"})", kQuad, size, 64),
                        (dir / "scene.json").string()),
             o);
  ASSERT_EQ(r.stats.nonFiniteSamples, 0u);
  // The quad spans tan(atan(1/4)) / tan(20°) = 0.687 of the image: its quadrants' centres lie
  // 11 pixels from the image centre; a 7 x 7 block there is well inside one texel.
  struct Region {
    int cx, cy;  // film pixel (y down)
    double kd;
  };
  const Region regions[] = {{21, 43, 0.2}, {43, 43, 0.4}, {21, 21, 0.6}, {43, 21, 0.8}};
  for (const Region& region : regions) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = region.cy - 3; y <= region.cy + 3; ++y)
      for (int x = region.cx - 3; x <= region.cx + 3; ++x) {
        double v = r.film.xyz(x, y).y;
        sum += v;
        sum2 += v * v;
        ++n;
      }
    double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1));
    // E = π Le from the unit environment over the hemisphere: L = kd E / π = kd.
    EXPECT_NEAR(mean, region.kd, 5 * se + 2e-3)
        << GetParam() << " region at (" << region.cx << ", " << region.cy << ")";
    // The bound must be tight enough to tell the texels apart (they are 0.2 apart).
    EXPECT_LT(5 * se + 2e-3, 0.05) << GetParam();
  }
}

TEST_P(TextureRender, TextureTiledUnderASmallBudgetRendersBitIdenticalToTheResidentOne) {
  auto dir = testing::textureTestDir();
  const int w = 150, h = 97;
  std::vector<float> texels(static_cast<size_t>(w) * h * 3);
  uint32_t state = 5;
  for (float& v : texels) {
    state = state * 1664525u + 1013904223u;
    v = static_cast<float>(state >> 24);
  }
  testing::writeImage(dir / "n.png", w, h, 3, texels, StoredAs::Uint8);
  // A lambert plane with the colour texture, and in front of it a cook_torrance sphere with a
  // roughness from the same file: a scalar image, tiled too.
  const std::string text =
      R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [32, 32]},
  "render": {"spp": 4, "max_depth": 4, "seed": 7},
  "materials": {
    "m": {"type": "lambert", "kd": {"texture": "n.png", "uv_scale": [3, 2], "filter": "trilinear"}},
    "g": {"type": "cook_torrance", "kd": 0, "ks": 1, "fresnel": "none",
          "roughness": {"texture": "n.png", "scale": 0.5}}},
  "shapes": [)" +
      std::string(kQuad) +
      R"(, {"type": "sphere", "center": [0, 0, -1], "radius": 0.4, "material": "g"}],
  "lights": [{"type": "environment", "radiance": 1}]
})";
  const std::string file = (dir / "scene.json").string();
  RenderOptions o;
  o.representation = GetParam();
  auto run = [&](size_t budget) {
    TileCache& cache = TileCache::textures();
    const size_t old = cache.budget();
    cache.setBudget(budget);
    SceneDescription s = parseScene(text, file);
    EXPECT_EQ(s.materials[0].kdTexture->image->tiled(), budget < old) << budget;
    EXPECT_EQ(s.materials[1].alphaXTexture->image->tiled(), budget < old) << budget;
    RenderResult r = render(s, o);
    cache.setBudget(old);
    return r;
  };
  RenderResult resident = run(TileCache::textures().budget());
  RenderResult tiled = run(32 << 10);  // under one colour tile, two scalar ones
  int differ = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) differ += resident.film.xyz(x, y) != tiled.film.xyz(x, y);
  EXPECT_EQ(differ, 0) << GetParam();
  EXPECT_GT(resident.film.xyz(16, 16).y, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Representations, TextureRender,
                         ::testing::Values("rgb", "hero:4", "full:10"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace prisme
