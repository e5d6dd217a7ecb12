// Spectral texels against their curves: nearest and bilinear lookups return a texel's and
// the mean spectrum in every representation (as its project() of that curve), MIP levels are
// box means, the envelope is the per-wavelength maximum, and the tap rule is TextureImage's.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/bins_representation.h"
#include "spectral/hero_representation.h"
#include "spectral/meyer_representation.h"
#include "spectral/rgb_representation.h"
#include "textures/texture_param.h"

namespace prisme {
namespace {

const std::vector<double> kNm = {400.0, 500.0, 600.0, 700.0};
// Two texels, bottom row first: a rising and a falling spectrum.
const std::vector<float> kRising = {0.1f, 0.3f, 0.6f, 0.9f}, kFalling = {0.8f, 0.5f, 0.2f, 0.05f};

std::vector<float> concat(const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<float> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

TexturePtr twoTexels(TextureFilter filter) {
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::SpectralImage;
  t->spectral = std::make_shared<SpectralImage>(2, 1, kNm, concat(kRising, kFalling), false);
  t->wrap = TextureWrap::Clamp;
  t->filter = filter;
  return t;
}

CurvePtr curveOf(const std::vector<float>& v) {
  return std::make_shared<PiecewiseLinearCurve>(kNm, std::vector<double>(v.begin(), v.end()),
                                                "texel");
}

// The texture at uv against repr.project(expected curve), channel by channel.
template <class R>
void expectProjects(const R& repr, const TexturePtr& t, Vec2 uv, const SpectralCurve& expected,
                    const Wavelengths<R::kCapacity>& wl, float tolerance = 2e-6f) {
  TextureParam<R> p(repr, t);
  auto got = p(repr, uv, wl);
  auto want = repr.project(expected, CurveRole::Reflectance, wl);
  for (int j = 0; j < repr.channelCount(); ++j)
    EXPECT_NEAR(got[j], want[j], tolerance) << repr.name() << " channel " << j << " at u " << uv.x;
}

template <class R>
void expectEveryTexelAndTheMean(const R& repr, const Wavelengths<R::kCapacity>& wl) {
  expectProjects(repr, twoTexels(TextureFilter::Nearest), {0.2f, 0.5f}, *curveOf(kRising), wl);
  expectProjects(repr, twoTexels(TextureFilter::Nearest), {0.8f, 0.5f}, *curveOf(kFalling), wl);
  std::vector<float> mean(4);
  for (int i = 0; i < 4; ++i) mean[i] = 0.5f * (kRising[i] + kFalling[i]);
  expectProjects(repr, twoTexels(TextureFilter::Bilinear), {0.5f, 0.5f}, *curveOf(mean), wl);
}

TEST(SpectralTexture, NearestGivesEachTexelsSpectrumAndBilinearHalfwayTheMeanInHero) {
  HeroRepresentation<4> repr;
  for (float u : {0.0f, 0.13f, 0.5f, 0.99f})
    expectEveryTexelAndTheMean(repr, repr.sampleWavelengths(u));
  // And the values themselves: hero point-samples the piecewise-linear curve.
  Wavelengths<4> wl = repr.sampleWavelengths(0.0f);
  wl.nm = {450.0f, 380.0f, 700.0f, 760.0f};
  TextureParam<HeroRepresentation<4>> p(repr, twoTexels(TextureFilter::Nearest));
  auto s = p(repr, {0.2f, 0.5f}, wl);
  EXPECT_NEAR(s[0], 0.2f, 1e-6f);  // halfway between 0.1 at 400 and 0.3 at 500
  EXPECT_NEAR(s[1], 0.1f, 1e-6f);  // constant below the first wavelength
  EXPECT_NEAR(s[2], 0.9f, 1e-6f);
  EXPECT_NEAR(s[3], 0.9f, 1e-6f);  // and beyond the last
}

TEST(SpectralTexture, NearestGivesEachTexelsSpectrumAndBilinearHalfwayTheMeanInMeyer) {
  MeyerRepresentation repr;
  expectEveryTexelAndTheMean(repr, repr.sampleWavelengths(0.5f));
}

TEST(SpectralTexture, NearestGivesEachTexelsSpectrumAndBilinearHalfwayTheMeanInFull) {
  BinsRepresentation<96> repr(5.0);
  expectEveryTexelAndTheMean(repr, repr.sampleWavelengths(0.5f));
}

TEST(SpectralTexture, RgbIsTheColourUnderD65OfTheTexelSpectrum) {
  RgbRepresentation repr;
  expectEveryTexelAndTheMean(repr, repr.sampleWavelengths(0.5f));
  // A flat texel is the grey of its value.
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::SpectralImage;
  t->spectral = std::make_shared<SpectralImage>(1, 1, kNm, std::vector<float>(4, 0.4f), false);
  TextureParam<RgbRepresentation> p(repr, t);
  auto c = p(repr, {0.5f, 0.5f}, repr.sampleWavelengths(0.5f));
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(c[j], 0.4f, 2e-3f) << j;
}

// Knots 1 nm apart, finer than full:5's bins: each bin is the mean of the curve over it, as
// for a measured table of that resolution, not its value at the bin centre.
TEST(SpectralTexture, FullAveragesTexelsWithKnotsFinerThanABinOverEachBin) {
  std::vector<double> nm;
  std::vector<float> v;
  for (int x = 500; x <= 520; ++x) {
    nm.push_back(x);
    v.push_back(x == 510 ? 1.0f : 0.0f);  // a 2 nm wide line at 510 nm
  }
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::SpectralImage;
  t->spectral = std::make_shared<SpectralImage>(1, 1, nm, v, false);
  BinsRepresentation<96> repr(5.0);
  TextureParam<BinsRepresentation<96>> p(repr, t);
  auto wl = repr.sampleWavelengths(0.5f);
  auto s = p(repr, {0.5f, 0.5f}, wl);
  int bin510 = -1;
  for (int j = 0; j < repr.channelCount(); ++j)
    if (wl.nm[j] == 510.0f) bin510 = j;
  ASSERT_GE(bin510, 0);
  EXPECT_NEAR(s[bin510], 1.0f / 5.0f, 1e-6f);  // a triangle of area 1 over a 5 nm bin
  EXPECT_NEAR(s[bin510 + 1], 0.0f, 1e-6f);
  double total = 0.0;
  for (int j = 0; j < repr.channelCount(); ++j) total += s[j] * 5.0;
  EXPECT_NEAR(total, 1.0, 1e-5);  // the line keeps its energy
}

TEST(SpectralTexture, MipLevelIsTheBoxOverItsFootprintAndKeepsTheMean) {
  // 3 x 1 texels r, f, h under 2 x 1: each coarser texel covers 1.5 finer ones, (2r + f) / 3
  // and (f + 2h) / 3, and the 1 x 1 level is the mean of all three (a 2 x 2 block mean gave
  // h, alone in its block, half of it).
  std::vector<float> v = concat(concat(kRising, kFalling), std::vector<float>(4, 0.5f));
  SpectralImage image(3, 1, kNm, v, true);
  ASSERT_EQ(image.levels(), 3);
  EXPECT_EQ(image.level(1).width, 2);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FLOAT_EQ(image.texel(1, 0)[i], (2.0f * kRising[i] + kFalling[i]) / 3.0f) << i;
    EXPECT_FLOAT_EQ(image.texel(1, 1)[i], (kFalling[i] + 2.0f * 0.5f) / 3.0f) << i;
    EXPECT_FLOAT_EQ(image.texel(2, 0)[i], (kRising[i] + kFalling[i] + 0.5f) / 3.0f) << i;
  }
  EXPECT_EQ(image.bytes(), SpectralImage::bytesFor(3, 1, 4, true));
  EXPECT_EQ(image.bytes(), (3u + 2u + 1u) * 4u * sizeof(float));
}

TEST(SpectralTexture, EnvelopeIsTheLargestSampleAtEachWavelengthAndBoundsKdPlusKs) {
  auto t = twoTexels(TextureFilter::Bilinear);
  EXPECT_DOUBLE_EQ(t->maxReflectance(), 0.9f);
  CurvePtr e = t->upperEnvelope();
  for (size_t i = 0; i < kNm.size(); ++i)
    EXPECT_DOUBLE_EQ(e->eval(kNm[i]), std::max(kRising[i], kFalling[i])) << kNm[i];
  // Between knots the envelope is above both texels' curves.
  for (double nm = 380.0; nm <= 720.0; nm += 1.0) {
    EXPECT_GE(e->eval(nm) + 1e-12, curveOf(kRising)->eval(nm)) << nm;
    EXPECT_GE(e->eval(nm) + 1e-12, curveOf(kFalling)->eval(nm)) << nm;
  }
}

}  // namespace
}  // namespace prisme
