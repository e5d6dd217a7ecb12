// Scalar textures: which texels a lookup reads, the checkerboard's squares, the remap, and the
// range bounds that the scene's checks rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "textures/float_texture.h"

namespace prisme {
namespace {

// 2 x 2, bottom row first: (0, 0) = 1, (1, 0) = 2, (0, 1) = 3, (1, 1) = 4.
FloatTexture image(TextureFilter filter, TextureWrap wrap = TextureWrap::Repeat) {
  FloatTexture t;
  t.kind = FloatTexture::Kind::Image;
  t.image = std::make_shared<const ScalarImage>(2, 2, std::vector<float>{1, 2, 3, 4},
                                                filter == TextureFilter::Trilinear);
  t.filter = filter;
  t.wrap = wrap;
  return t;
}

TEST(FloatTexture, NearestReadsTheTexelUnderUv) {
  FloatTexture t = image(TextureFilter::Nearest);
  EXPECT_EQ(t.eval(Vec2(0.25f, 0.25f)), 1.0f);
  EXPECT_EQ(t.eval(Vec2(0.75f, 0.25f)), 2.0f);
  EXPECT_EQ(t.eval(Vec2(0.25f, 0.75f)), 3.0f);
  EXPECT_EQ(t.eval(Vec2(0.75f, 0.75f)), 4.0f);
  EXPECT_EQ(t.eval(Vec2(1.25f, -0.25f)), 3.0f);  // repeat
}

TEST(FloatTexture, BilinearIsExactAtTexelCentresAndTheMeanBetweenThem) {
  FloatTexture t = image(TextureFilter::Bilinear, TextureWrap::Clamp);
  EXPECT_FLOAT_EQ(t.eval(Vec2(0.25f, 0.25f)), 1.0f);
  EXPECT_FLOAT_EQ(t.eval(Vec2(0.75f, 0.75f)), 4.0f);
  EXPECT_FLOAT_EQ(t.eval(Vec2(0.5f, 0.25f)), 1.5f);
  EXPECT_FLOAT_EQ(t.eval(Vec2(0.5f, 0.5f)), 2.5f);
}

TEST(FloatTexture, CheckerboardAlternatesItsTwoNumbers) {
  FloatTexture t;
  t.kind = FloatTexture::Kind::Checkerboard;
  t.a = 0.05f;
  t.b = 0.5f;
  t.mapping.scale = Vec2(4.0f);
  EXPECT_EQ(t.eval(Vec2(0.1f, 0.1f)), 0.05f);
  EXPECT_EQ(t.eval(Vec2(0.3f, 0.1f)), 0.5f);
  EXPECT_EQ(t.eval(Vec2(0.3f, 0.3f)), 0.05f);
  EXPECT_EQ(t.minValue(), 0.05f);
  EXPECT_EQ(t.maxValue(), 0.5f);
}

TEST(FloatTexture, SqrtRemapAppliesAfterFiltering) {
  FloatTexture t = image(TextureFilter::Bilinear, TextureWrap::Clamp);
  t.remap = FloatRemap::Sqrt;
  // sqrt of the filtered 2.5, not the mean of the texels' square roots (1.573).
  EXPECT_FLOAT_EQ(t.eval(Vec2(0.5f, 0.5f)), std::sqrt(2.5f));
  EXPECT_FLOAT_EQ(t.minValue(), 1.0f);
  EXPECT_FLOAT_EQ(t.maxValue(), 2.0f);
}

TEST(FloatTexture, BoundsHoldEverywhereAndIncludeZeroForABlackBorder) {
  for (TextureFilter f :
       {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear})
    for (TextureWrap w : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Black}) {
      FloatTexture t = image(f, w);
      for (int i = -20; i <= 40; ++i)
        for (int j = -20; j <= 40; ++j) {
          float v = t.eval(Vec2(i / 20.0f + 0.013f, j / 20.0f + 0.007f));
          EXPECT_GE(v, t.minValue() - 1e-6f);
          EXPECT_LE(v, t.maxValue() + 1e-6f);
        }
      EXPECT_EQ(t.minValue(), w == TextureWrap::Black ? 0.0f : 1.0f);
      EXPECT_EQ(t.maxValue(), 4.0f);
    }
}

TEST(FloatTexture, TrilinearCoarseLevelIsTheBoxMean) {
  ScalarImage im(2, 2, {1, 2, 3, 4}, true);
  ASSERT_EQ(im.levels(), 2);
  EXPECT_FLOAT_EQ(im.level(1).values[0], 2.5f);
  EXPECT_EQ(im.minTexel(), 0u);
  EXPECT_EQ(im.maxTexel(), 3u);
  EXPECT_DOUBLE_EQ(im.mean(), 2.5);
}

}  // namespace
}  // namespace prisme
