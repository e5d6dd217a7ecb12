// Trilinear filtering by the pixel footprint through the whole render path, for every
// integrator: a far plane with a texture of alternating black and white texels renders at
// 1 spp as its mean (no aliasing) where bilinear aliases, and a magnified plane renders
// identically with bilinear and trilinear.
//
// The scenes are lit by one directional light along the view axis, which every integrator
// evaluates exactly with its one sample (the path tracer's BSDF-sampled rays escape into
// black), so each pixel's value is kd E cos / π at the texture value its sample reads: all
// the variation between pixels is the texture's.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "../textures/texture_files.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

// A camera at distance `distance` from a square plane of half-size `half`, 32 x 32 pixels,
// fov 40°.
std::string scene(const std::string& kd, float distance, float half) {
  const std::string d = std::to_string(distance), h = std::to_string(half);
  return R"({
  "camera": {"position": [0, 0, -)" +
         d + R"(], "look_at": [0, 0, 0], "fov": 40, "resolution": [32, 32]},
  "render": {"spp": 1, "max_depth": 4, "seed": 3},
  "materials": {"m": {"type": "lambert", "kd": )" +
         kd + R"(}},
  "shapes": [{"type": "quad", "material": "m", "vertices": [[)" +
         h + ", -" + h + ", 0], [-" + h + ", -" + h + ", 0], [-" + h + ", " + h + ", 0], [" + h +
         ", " + h + R"(, 0]]}],
  "lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": 1}]
})";
}

// `size` x `size` texels alternating 0 and 1, so that every MIP level above 0 is 0.5.
void writeAlternating(const std::filesystem::path& path, int size) {
  std::vector<float> v(static_cast<size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) v[static_cast<size_t>(y) * size + x] = float((x + y) % 2);
  testing::writeImage(path, size, size, 1, v, StoredAs::Float);
}

std::string texture(const char* file, const char* filter) {
  return std::string(R"({"texture": ")") + file + R"(", "filter": ")" + filter + R"("})";
}

using Case = std::tuple<const char*, const char*>;  // integrator, representation

class TextureFootprintRender : public ::testing::TestWithParam<Case> {
 protected:
  RenderResult run(const std::string& json, const std::filesystem::path& dir) const {
    RenderOptions o;
    o.integrator = std::get<0>(GetParam());
    o.representation = std::get<1>(GetParam());
    RenderResult r = render(parseScene(json, (dir / "scene.json").string()), o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    return r;
  }
};

struct PixelStats {
  double mean = 0.0, stddev = 0.0, worst = 0.0;  // worst: largest |Y / reference - 1|
};

PixelStats compare(const RenderResult& r, const RenderResult& reference) {
  PixelStats s;
  double sum = 0.0, sum2 = 0.0;
  const int n = r.film.width() * r.film.height();
  for (int y = 0; y < r.film.height(); ++y)
    for (int x = 0; x < r.film.width(); ++x) {
      const double v = r.film.xyz(x, y).y, ref = reference.film.xyz(x, y).y;
      sum += v / ref;
      sum2 += sqr(v / ref);
      s.worst = std::max(s.worst, std::abs(v / ref - 1.0));
    }
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - sqr(s.mean)));
  return s;
}

TEST_P(TextureFootprintRender, FarPlaneRendersAsTheTextureMeanWithTrilinearAndAliasesWithBilinear) {
  auto dir = testing::textureTestDir();
  writeAlternating(dir / "alt.exr", 512);
  // At distance 10 a pixel is 2 * 10 tan(20°) / 32 = 0.23 wide on the plane, which carries
  // 512 texels over 10: 11.6 texels a pixel, a footprint of 23 (at 1 spp, scale 1), so
  // trilinear reads levels 4 and 5, where every texel is exactly 0.5.
  RenderResult constant = run(scene("0.5", 10.0f, 5.0f), dir);
  RenderResult trilinear = run(scene(texture("alt.exr", "trilinear"), 10.0f, 5.0f), dir);
  RenderResult bilinear = run(scene(texture("alt.exr", "bilinear"), 10.0f, 5.0f), dir);
  // Relative to kd = 0.5 pixel by pixel: trilinear reads 0.5 itself, up to the float
  // rounding of the lookup and of the sigmoid (1e-3 leaves room for both; a single level-0
  // texel would be off by 100%).
  PixelStats t = compare(trilinear, constant);
  EXPECT_LT(t.worst, 1e-3) << "mean " << t.mean << ", std " << t.stddev;
  // Bilinear at level 0: a sample at a uniform position within its texel reads
  // 0.5 + 0.5 (1 - 2 fx)(1 - 2 fy) or its mirror, relative std 1/3 over the 1024 pixels
  // (sample std within a few percent of it); the mean stays 0.5 (relative error 1/3 / 32).
  PixelStats b = compare(bilinear, constant);
  EXPECT_GT(b.stddev, 0.25) << "mean " << b.mean;
  EXPECT_NEAR(b.mean, 1.0, 0.05);
}

TEST_P(TextureFootprintRender, MagnifiedPlaneRendersIdenticallyWithBilinearAndTrilinear) {
  auto dir = testing::textureTestDir();
  writeAlternating(dir / "alt.exr", 8);
  // At distance 2 a pixel is 0.045 wide: 8 texels over 2 give 0.18 texels a pixel, a
  // footprint below 1 texel even at the image's corners, so trilinear reads level 0 with
  // the bilinear taps and weights, bit for bit.
  RenderResult bilinear = run(scene(texture("alt.exr", "bilinear"), 2.0f, 1.0f), dir);
  RenderResult trilinear = run(scene(texture("alt.exr", "trilinear"), 2.0f, 1.0f), dir);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Vec3d a = bilinear.film.xyz(x, y), b = trilinear.film.xyz(x, y);
      ASSERT_EQ(a.x, b.x) << x << ", " << y;
      ASSERT_EQ(a.y, b.y) << x << ", " << y;
      ASSERT_EQ(a.z, b.z) << x << ", " << y;
    }
  // The texture is visible: the pixels are not all alike.
  double lo = 1e30, hi = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      lo = std::min(lo, bilinear.film.xyz(x, y).y);
      hi = std::max(hi, bilinear.film.xyz(x, y).y);
    }
  EXPECT_LT(lo, 0.2 * hi);
}

INSTANTIATE_TEST_SUITE_P(Integrators, TextureFootprintRender,
                         ::testing::Combine(::testing::Values("path", "whitted", "local"),
                                            ::testing::Values("rgb", "hero:4")),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           std::string n = std::string(std::get<0>(param.param)) + "_" +
                                           std::get<1>(param.param);
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace prisme
