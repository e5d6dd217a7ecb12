// Texture lookups with a pixel footprint: its width in texels (pbrt-v3's MIPMap::Lookup
// width through the mapping's scale), trilinear reading the level it selects, and nearest
// and bilinear ignoring it bit for bit.
#include "textures/uv_footprint.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/rng.h"
#include "spectral/rgb_representation.h"
#include "textures/float_texture.h"
#include "textures/texture_param.h"

namespace prisme {
namespace {

TEST(UvFootprint, TexelsAreTwiceTheLargestChangePerPixelInEachAxisTexels) {
  const UvFootprint f(Vec2(0.3f), Vec2(0.01f, -0.001f), Vec2(0.0005f, 0.002f));
  // u: max(0.01, 0.0005) * 512 = 5.12; v: max(0.001, 0.002) * 256 = 0.512.
  EXPECT_FLOAT_EQ(f.texels(Vec2(1.0f), 512, 256), 10.24f);
  // The mapping's scale multiplies each axis, whatever its sign: v is now the larger.
  EXPECT_FLOAT_EQ(f.texels(Vec2(0.1f, -20.0f), 512, 256), 2.0f * 0.002f * 20.0f * 256.0f);
  EXPECT_EQ(UvFootprint(Vec2(0.5f)).texels(Vec2(1.0f), 512, 512), 0.0f);
}

// 512 x 512 alternating 0 and 1 texels: every coarser level is exactly 0.5.
std::vector<float> alternating(int size) {
  std::vector<float> v(static_cast<size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) v[static_cast<size_t>(y) * size + x] = float((x + y) % 2);
  return v;
}

FloatTexture alternatingScalar(TextureFilter filter) {
  FloatTexture t;
  t.image = std::make_shared<const ScalarImage>(512, 512, alternating(512), true);
  t.filter = filter;
  return t;
}

TEST(UvFootprint, TrilinearReadsTheMeanOfAlternatingTexelsOnceAPixelSpansTwo) {
  FloatTexture t = alternatingScalar(TextureFilter::Trilinear);
  Rng rng(2, 2);
  double spread = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv(rng.nextFloat(), rng.nextFloat());
    // 2 texels a pixel: a 4-texel footprint, level 2 and up.
    const UvFootprint f(uv, Vec2(2.0f / 512.0f, 0.0f), Vec2(0.0f, 2.0f / 512.0f));
    // Exactly 0.5 texels under bilinear weights that sum to 1 up to rounding.
    ASSERT_NEAR(t.eval(f), 0.5f, 1e-6f) << uv.x << ", " << uv.y;
    spread = std::max(spread, std::abs(double(t.eval(uv)) - 0.5));
  }
  // Without a footprint it reads level 0 bilinearly, which swings towards 0 and 1.
  EXPECT_GT(spread, 0.4);
}

TEST(UvFootprint, NearestAndBilinearIgnoreTheFootprintBitForBit) {
  const UvFootprint wide(Vec2(0.0f), Vec2(0.3f, 0.1f), Vec2(-0.2f, 0.4f));
  for (TextureFilter filter : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
    FloatTexture scalar = alternatingScalar(filter);
    auto colour = std::make_shared<SpectrumTexture>();
    std::vector<Vec3> rgb;
    for (float v : alternating(64)) rgb.push_back(Vec3(v, 0.5f * v, 0.25f));
    colour->image = std::make_shared<const TextureImage>(64, 64, std::move(rgb), false);
    colour->filter = filter;
    RgbRepresentation repr;
    TextureParam<RgbRepresentation> p(repr, colour);
    auto wl = repr.sampleWavelengths(0.5f);
    Rng rng(3, 4);
    for (int i = 0; i < 500; ++i) {
      const Vec2 uv(rng.nextFloat(), rng.nextFloat());
      UvFootprint f = wide;
      f.uv = uv;
      ASSERT_EQ(scalar.eval(f), scalar.eval(uv));
      for (int c = 0; c < 3; ++c) ASSERT_EQ(p(repr, f, wl)[c], p(repr, uv, wl)[c]);
    }
  }
}

}  // namespace
}  // namespace prisme
