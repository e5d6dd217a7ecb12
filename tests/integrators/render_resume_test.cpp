// Passes, cancellation and resumption of the image loop: a render continued from the sums
// an interrupted one stored (through the EXR) is bit-identical to one never interrupted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>

#include "image/exr_io.h"
#include "image/render_output.h"
#include "image/resume_data.h"
#include "integrators/render_loop.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"
#include "spectral/rgb_representation.h"

namespace fs = std::filesystem;

namespace prisme {
namespace {

bool sameBits(const Film& a, const Film& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (std::memcmp(&a.xyz(x, y), &b.xyz(x, y), sizeof(Vec3d)) != 0) return false;
      for (int c = 0; c < a.spectralChannels(); ++c) {
        double u = a.spectral(x, y, c), v = b.spectral(x, y, c);
        if (std::memcmp(&u, &v, sizeof u) != 0) return false;
      }
    }
  return true;
}

SceneDescription smallCornell() {
  SceneDescription s = loadScene(PRISME_SOURCE_DIR "/scenes/cornell_box.json");
  s.camera.width = 24;
  s.camera.height = 16;
  return s;
}

TEST(RenderResume, ContinuedThroughTheExrIsBitIdenticalToAnUninterruptedRender) {
  SceneDescription scene = smallCornell();
  SceneGeometry geometry(scene);
  RenderOptions o;
  o.representation = "full:10";
  o.spectralChannels = true;
  o.seed = 7;
  o.spp = 6;
  RenderResult whole = render(scene, geometry, o);
  ASSERT_TRUE(whole.complete());

  o.spp = 2;  // what an interruption after two samples per pixel leaves
  RenderResult part = render(scene, geometry, o);
  part.sppTarget = 6;
  ExrImage image = makeExr(part, scene, OutputOptions{});
  addResumeData(image, part.sums, part.sppTarget, "digest");
  const fs::path file =
      fs::temp_directory_path() / ("prisme_resume_" + std::to_string(::getpid()) + ".exr");
  writeExr(file.string(), image);
  ResumeHeader header;
  FilmSums sums = readResumeData(readExr(file.string()), file.string(), header);
  fs::remove(file);
  EXPECT_EQ(header.sppDone, 2);
  EXPECT_EQ(header.sppTarget, 6);
  EXPECT_EQ(header.representation, "full:10");

  o.spp = 6;
  o.resume = &sums;
  RenderResult resumed = render(scene, geometry, o);
  EXPECT_EQ(resumed.spp, 6);
  EXPECT_GT(resumed.film.spectralChannels(), 0);
  EXPECT_TRUE(sameBits(resumed.film, whole.film));
  EXPECT_EQ(resumed.stats.nonFiniteSamples, whole.stats.nonFiniteSamples);
  // Sanity of the comparison itself: two samples fewer is a different image.
  EXPECT_FALSE(sameBits(part.film, whole.film));
}

TEST(RenderResume, AResumeOfAnotherResolutionIsRefused) {
  SceneDescription scene = smallCornell();
  SceneGeometry geometry(scene);
  FilmSums wrong(8, 8, 0);
  RenderOptions o;
  o.representation = "rgb";
  o.resume = &wrong;
  EXPECT_THROW(render(scene, geometry, o), Error);
}

// Radiance 1 always; cancels the render after a given number of samples, mid-pass.
struct CancellingTracer {
  using Spectrum = RgbRepresentation::Spectrum;
  std::atomic<int>* flag;
  std::atomic<int>* calls;
  int cancelAfter;
  Spectrum radiance(Ray, Wavelengths<3>&, const Sampler&, PathStats&) const {
    if (++*calls == cancelAfter) flag->store(2);
    return Spectrum(1.0f);
  }
};

TEST(RenderResume, CancellationDropsTheUnfinishedPassSoEveryPixelHasTheSameCount) {
  SceneDescription s;
  s.camera.width = 40;
  s.camera.height = 40;
  s.render.spp = 1 << 20;
  SceneGeometry geometry(s);
  RgbRepresentation repr;
  std::atomic<int> flag{0}, calls{0};
  RenderOptions o;
  o.cancel = &flag;
  // Partway into a later pass (passes are 1, 2, 4, ... spp while they are fast).
  const int cancelAfter = 40 * 40 * 9 + 700;
  RenderResult r = renderImage(repr, s, geometry, o, CancellingTracer{&flag, &calls, cancelAfter},
                               std::chrono::steady_clock::now());
  EXPECT_FALSE(r.complete());
  EXPECT_GE(r.spp, 1);
  EXPECT_LT(static_cast<long>(r.spp) * 40 * 40, cancelAfter);
  for (uint32_t k : r.sums.kept) ASSERT_EQ(k, static_cast<uint32_t>(r.spp));
  const double white =
      repr.toXyz(RgbRepresentation::Spectrum(1.0f), repr.sampleWavelengths(0.5f)).y;
  EXPECT_NEAR(r.film.xyz(3, 5).y, white, 1e-12);
}

TEST(RenderResume, ACancelBeforeTheFirstPassRendersNothing) {
  SceneDescription s;
  s.camera.width = 8;
  s.camera.height = 8;
  SceneGeometry geometry(s);
  std::atomic<int> flag{15}, calls{0};
  RenderOptions o;
  o.cancel = &flag;
  RenderResult r =
      renderImage(RgbRepresentation{}, s, geometry, o, CancellingTracer{&flag, &calls, -1},
                  std::chrono::steady_clock::now());
  EXPECT_EQ(r.spp, 0);
  EXPECT_EQ(calls.load(), 0);
}

}  // namespace
}  // namespace prisme
