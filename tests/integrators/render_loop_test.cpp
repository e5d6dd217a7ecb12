// The image loop: how samples become pixels, independently of any light transport.
#include <gtest/gtest.h>

#include <limits>

#include "integrators/render_loop.h"
#include "integrators/scene_geometry.h"
#include "spectral/rgb_representation.h"

namespace prisme {
namespace {

// Every other sample of a pixel is NaN, the others radiance 1 in every channel.
struct HalfNanTracer {
  using Spectrum = RgbRepresentation::Spectrum;
  Spectrum radiance(Ray, Wavelengths<3>&, const Sampler& sampler, PathStats&) const {
    // A dimension of its own decides, so which samples fail differs from pixel to pixel.
    return sampler.get1D(sample_dim::bounce(0, sample_dim::Use::Roulette)) < 0.5f
               ? Spectrum(std::numeric_limits<float>::quiet_NaN())
               : Spectrum(1.0f);
  }
};

TEST(RenderLoop, DroppedNonFiniteSamplesAreCountedAndDoNotDarkenTheirPixel) {
  SceneDescription s;
  s.camera.width = 8;
  s.camera.height = 4;
  s.render.spp = 16;
  SceneGeometry geometry(s);
  RgbRepresentation repr;
  RenderOptions o;
  RenderResult r =
      renderImage(repr, s, geometry, o, HalfNanTracer{}, std::chrono::steady_clock::now());
  EXPECT_GT(r.stats.nonFiniteSamples, 8u * 4u * 16u / 4u);
  EXPECT_LT(r.stats.nonFiniteSamples, 8u * 4u * 16u * 3u / 4u);
  // A kept sample has Y = 1 (rgb (1,1,1) is the D65 white of luminance 1): each pixel is
  // the mean of the samples it kept, whatever share of them was dropped.
  const double white =
      repr.toXyz(RgbRepresentation::Spectrum(1.0f), repr.sampleWavelengths(0.5f)).y;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_NEAR(r.film.xyz(x, y).y, white, 1e-12) << x << "," << y;
}

}  // namespace
}  // namespace prisme
