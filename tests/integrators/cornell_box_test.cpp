// The measured Cornell box: full:5 and hero:4 estimate the same image; rgb does not.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"

namespace prisme {
namespace {

struct RegionDifference {
  Vec3d mean{0.0}, stderror{0.0};
};

// Mean of (a - b) over a region and its standard error. Both renders are unbiased
// estimates of the same image iff E[a - b] = 0 in every pixel; pixels are independent.
RegionDifference difference(const Film& a, const Film& b, int x0, int y0, int x1, int y1) {
  RegionDifference d;
  Vec3d sum2(0.0);
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Vec3d v = a.xyz(x, y) - b.xyz(x, y);
      d.mean += v;
      sum2 += v * v;
      ++n;
    }
  d.mean /= n;
  for (int c = 0; c < 3; ++c)
    d.stderror[c] = std::sqrt((sum2[c] / n - d.mean[c] * d.mean[c]) / (n - 1));
  return d;
}

class CornellBox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new SceneDescription(loadScene(PRISME_SOURCE_DIR "/scenes/cornell_box.json"));
    scene_->camera.width = scene_->camera.height = 48;
    geometry_ = new SceneGeometry(*scene_);
  }
  static void TearDownTestSuite() {
    delete geometry_;
    delete scene_;
  }
  static RenderResult renderAs(const char* repr, uint64_t seed) {
    RenderOptions o;
    o.representation = repr;
    o.spp = 256;
    o.seed = seed;
    return render(*scene_, *geometry_, o);
  }
  static SceneDescription* scene_;
  static SceneGeometry* geometry_;
};
SceneDescription* CornellBox::scene_ = nullptr;
SceneGeometry* CornellBox::geometry_ = nullptr;

TEST_F(CornellBox, FullAndHeroAgreeWithinNoiseInEveryQuadrant) {
  RenderResult full = renderAs("full:5", 1);
  RenderResult hero = renderAs("hero:4", 2);
  EXPECT_EQ(full.stats.nonFiniteSamples, 0u);
  EXPECT_EQ(hero.stats.nonFiniteSamples, 0u);
  for (int q = 0; q < 4; ++q) {
    int x0 = (q % 2) * 24, y0 = (q / 2) * 24;
    RegionDifference d = difference(full.film, hero.film, x0, y0, x0 + 24, y0 + 24);
    for (int c = 0; c < 3; ++c)
      // 4.5 sigma: 12 checks, false-alarm probability below 1e-4 in all.
      EXPECT_LT(std::abs(d.mean[c]), 4.5 * d.stderror[c] + 1e-6)
          << "quadrant " << q << " channel " << c << " diff " << d.mean[c] << " stderr "
          << d.stderror[c];
  }
}

TEST_F(CornellBox, RgbDiffersMeasurablyFromFullSpectral) {
  RenderResult full = renderAs("full:5", 3);
  RenderResult rgb = renderAs("rgb", 4);
  // Regions of 8x8 pixels: the coloured walls are where rgb's projection differs.
  double worstZ = 0.0;
  for (int y0 = 0; y0 < 48; y0 += 8)
    for (int x0 = 0; x0 < 48; x0 += 8) {
      RegionDifference d = difference(full.film, rgb.film, x0, y0, x0 + 8, y0 + 8);
      for (int c = 0; c < 3; ++c) worstZ = std::max(worstZ, std::abs(d.mean[c]) / d.stderror[c]);
    }
  Vec3d white = full.film.meanXyz() / full.film.meanXyz().y;
  double de = color::deltaE2000(color::xyzToLab(full.film.meanXyz(), white),
                                color::xyzToLab(rgb.film.meanXyz(), white));
  std::cout << "Cornell box, rgb vs full:5: largest regional difference " << worstZ
            << " standard errors; dE2000 of the image means " << de << "\n";
  EXPECT_GT(worstZ, 6.0) << "rgb should differ from the spectral render beyond noise";
}

TEST_F(CornellBox, ScenesAtMillimetreAndKilometreScaleRenderTheSameImage) {
  // Radiance does not depend on the unit of length, so scaling the whole scene must not
  // change the image: self-intersection (acne) would darken it, leaks would brighten it.
  RenderResult reference = renderAs("rgb", 10);
  for (float scale : {1e-3f, 1e5f}) {
    SceneDescription scaled = *scene_;
    Mat4 m = glm::scale(Mat4(1.0f), Vec3(scale));
    for (ShapeDescription& shape : scaled.shapes) transformMesh(shape.mesh, m);
    scaled.camera.position *= scale;
    scaled.camera.lookAt *= scale;
    SceneGeometry geometry(scaled);
    RenderOptions o;
    o.representation = "rgb";
    o.spp = 256;
    o.seed = 11;
    RenderResult r = render(scaled, geometry, o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    for (int q = 0; q < 4; ++q) {
      int x0 = (q % 2) * 24, y0 = (q / 2) * 24;
      RegionDifference d = difference(reference.film, r.film, x0, y0, x0 + 24, y0 + 24);
      for (int c = 0; c < 3; ++c)
        EXPECT_LT(std::abs(d.mean[c]), 4.5 * d.stderror[c] + 1e-6)
            << "scale " << scale << " quadrant " << q << " channel " << c;
    }
  }
}

}  // namespace
}  // namespace prisme
