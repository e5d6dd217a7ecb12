// Flat and Phong shading of a low-polygon Lambert sphere through the whole path tracer,
// under a directional light from the camera's side, against the closed form per pixel:
// L = kd / pi * E * cos, with the cosine taken with the face normal (flat) or with the
// interpolated vertex normal (Phong) of the facet each film position sees. Gouraud renders
// as Phong in the path tracer, and the loader says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/embree_scene.h"
#include "geometry/shapes.h"
#include "integrators/render.h"
#include "integrators/render_plan.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

constexpr double kKd = 0.5, kIrradiance = 2.0;
constexpr int kResolution = 32;

SceneDescription sphereScene(ShadingMode mode) {
  SceneDescription s;
  s.file = "<shaded sphere>";
  s.camera.position = Vec3(0, 0, 5);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 28.0f;
  s.camera.width = s.camera.height = kResolution;
  MaterialDescription white;
  white.name = "white";
  white.kd = std::make_shared<ConstantCurve>(kKd);
  s.materials = {white};
  ShapeDescription sphere;
  sphere.mesh = makeUvSphere(Vec3(0.0f), 1.0f, 4, 8);
  sphere.mesh.shading = mode;
  sphere.material = 0;
  s.shapes.push_back(sphere);
  LightDescription light;
  light.kind = LightDescription::Kind::Directional;
  light.direction = Vec3(0, 0, -1);
  light.spectrum = std::make_shared<ConstantCurve>(kIrradiance);
  s.lights.push_back(light);
  s.render.spp = 64;
  return s;
}

struct PixelTruth {
  double mean = 0.0;
  bool allLit = true;          // every film position hits a facet facing the light
  bool oneFacet = true;        // ... and the same facet
  double lo = 1e30, hi = 0.0;  // over the film positions
};

// The exact image over a 16 x 16 grid of film positions per pixel, from the facet each
// position's camera ray hits.
std::vector<PixelTruth> exactImage(const SceneDescription& s) {
  EmbreeScene geometry;
  geometry.addMesh(s.shapes[0].mesh);
  geometry.commit();
  const Vec3 toLight = -s.lights[0].direction;
  const double t = std::tan(glm::radians(double(s.camera.verticalFovDegrees)) / 2.0);
  std::vector<PixelTruth> out(kResolution * kResolution);
  for (int y = 0; y < kResolution; ++y)
    for (int x = 0; x < kResolution; ++x) {
      PixelTruth& p = out[y * kResolution + x];
      uint32_t firstPrim = kInvalidShapeId;
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          double sx = (2.0 * (x + (i + 0.5) / 16) / kResolution - 1.0) * t;
          double sy = (1.0 - 2.0 * (y + (j + 0.5) / 16) / kResolution) * t;
          Ray ray;
          ray.origin = s.camera.position;
          ray.direction = glm::normalize(Vec3(float(sx), float(sy), -1.0f));
          Hit hit;
          if (!geometry.intersect(ray, hit)) {
            p.allLit = false;
            continue;
          }
          SurfaceInteraction si = geometry.interaction(ray, hit, false);
          if (glm::dot(si.ng, toLight) < 0.05f) p.allLit = false;
          if (firstPrim == kInvalidShapeId) firstPrim = si.primId;
          if (si.primId != firstPrim) p.oneFacet = false;
          double v = kKd / kPi * kIrradiance * std::max(0.0f, glm::dot(si.ns, toLight));
          p.mean += v / 256.0;
          p.lo = std::min(p.lo, v);
          p.hi = std::max(p.hi, v);
        }
    }
  return out;
}

TEST(ShadingRender, FlatAndPhongLambertSphereMatchTheirClosedFormsPerPixel) {
  std::vector<double> flatImage, phongImage;
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Phong}) {
    SceneDescription s = sphereScene(mode);
    std::vector<PixelTruth> truth = exactImage(s);
    RenderResult r = render(s, RenderOptions{});
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    int compared = 0;
    for (int y = 0; y < kResolution; ++y)
      for (int x = 0; x < kResolution; ++x) {
        const PixelTruth& p = truth[y * kResolution + x];
        double got = r.film.xyz(x, y).y;
        (mode == ShadingMode::Flat ? flatImage : phongImage).push_back(got);
        if (!p.allLit) continue;
        if (mode == ShadingMode::Flat && !p.oneFacet) continue;
        // Phong: where the cosine changes fast across a pixel (towards the silhouette) the
        // random film positions of the render scatter around the mean; keep pixels that
        // vary by less than 10% so that scatter stays below the tolerance.
        if (mode == ShadingMode::Phong && p.hi - p.lo > 0.1 * p.mean) continue;
        ++compared;
        // Flat: one facet, one cosine, so the pixel is exact up to float rounding. Phong:
        // within 10% / sqrt(12 spp) ~ 0.4% (a uniform spread) of the mean.
        double tolerance = mode == ShadingMode::Flat ? 1e-4 : 1.5e-2;
        EXPECT_NEAR(got / p.mean, 1.0, tolerance)
            << shadingModeName(mode) << " pixel " << x << "," << y;
      }
    EXPECT_GT(compared, 150) << shadingModeName(mode);
  }
  // Same sphere, same light: the facets must show.
  double largest = 0.0;
  for (size_t i = 0; i < flatImage.size(); ++i)
    if (phongImage[i] > 0.05)
      largest = std::max(largest, std::abs(flatImage[i] / phongImage[i] - 1));
  EXPECT_GT(largest, 0.05);
}

TEST(ShadingRender, GouraudWarnsOnceUnderThePathTracerAndRendersLikePhong) {
  std::string text = R"({"camera": {"position": [1.5, 0, 6], "look_at": [1.5, 0, 0], "fov": 40,
                           "resolution": [16, 16]},
    "materials": {"white": {"type": "lambert", "kd": 0.5}},
    "shapes": [
      {"type": "sphere", "radius": 1, "tessellation": 8, "shading": "SHADING", "material": "white"},
      {"type": "sphere", "center": [3, 0, 0], "radius": 1, "tessellation": 8, "shading": "SHADING",
       "material": "white"}],
    "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 2}],
    "render": {"spp": 4}})";
  auto withShading = [&](const std::string& mode) {
    std::string t = text;
    for (size_t at; (at = t.find("SHADING")) != std::string::npos;) t.replace(at, 7, mode);
    return parseScene(t, "gouraud.json");
  };
  SceneDescription gouraud = withShading("gouraud"), phong = withShading("phong");
  EXPECT_EQ(gouraudWarning(gouraud, "path"),
            "gouraud shading is a local-model technique; path shades it per hit like phong");
  EXPECT_EQ(gouraudWarning(phong, "path"), "");
  RenderResult a = render(gouraud, RenderOptions{}), b = render(phong, RenderOptions{});
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(a.film.xyz(x, y).y, b.film.xyz(x, y).y);
}

}  // namespace
}  // namespace prisme
