// A rough dielectric sphere through the full render path: the path tracer (next-event
// estimation through the surface, MIS, roulette, η² bookkeeping) against an independent
// random walk that only samples the BSDF; and nearly smooth rough glass against smooth glass.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/frame.h"
#include "core/rng.h"
#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "materials/models/rough_dielectric.h"
#include "scene/camera.h"

namespace prisme {
namespace {

CurvePtr constant(double v) {
  return std::make_shared<ConstantCurve>(v);
}

MaterialDescription roughGlass(float alpha, MaterialDescription::Distribution ndf) {
  MaterialDescription m;
  m.name = "rough_glass";
  m.type = MaterialType::Dielectric;
  m.eta = constant(1.5);
  m.alphaX = m.alphaY = alpha;
  m.rough = alpha > 0.0f;
  m.distribution = ndf;
  return m;
}

// A unit sphere at the origin filling the whole 20x20 frame, in a uniform environment of
// radiance 1.
SceneDescription furnace(const MaterialDescription& material) {
  SceneDescription s = testing::sphereFurnace(material, 20, 19.0f);
  s.render.spp = 64;
  s.render.maxDepth = 32;
  return s;
}

struct Mean {
  double mean = 0.0, stderror = 0.0;
};

Mean imageMean(const RenderResult& r) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = 0; y < r.film.height(); ++y)
    for (int x = 0; x < r.film.width(); ++x) {
      double v = r.film.xyz(x, y).y;
      sum += v, sum2 += v * v, ++n;
    }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1))};
}

// Nearest hit of the unit sphere after t > 0, or a negative value.
float hitSphere(const Ray& ray) {
  float b = glm::dot(ray.origin, ray.direction);
  float c = glm::dot(ray.origin, ray.origin) - 1.0f;
  float disc = b * b - c;
  if (disc < 0.0f) return -1.0f;
  float root = std::sqrt(disc);
  if (-b - root > 0.0f) return -b - root;
  return -b + root;
}

// The furnace radiance seen along `ray`, by BSDF sampling alone: the walk ends in the
// environment (radiance 1) or after maxDepth scattering events, as the path tracer's does.
double walk(const models::RoughDielectric<1>& m, Ray ray, int maxDepth, Rng& rng) {
  double beta = 1.0;
  for (int depth = 0;; ++depth) {
    float t = hitSphere(ray);
    if (!(t > 0.0f)) return beta;
    if (depth == maxDepth) return 0.0;
    Vec3 p = ray.origin + t * ray.direction;
    Vec3 n = glm::normalize(p);
    Frame frame(n);  // outward: two-sided models see inside as wo.z < 0
    auto s = m.sample(frame.toLocal(-ray.direction), rng.nextFloat(),
                      {rng.nextFloat(), rng.nextFloat()});
    if (!s) return 0.0;
    beta *= s->weight[0];
    Vec3 wi = frame.toWorld(s->wi);
    ray.origin = p + (glm::dot(wi, n) > 0.0f ? 1e-4f : -1e-4f) * n;
    ray.direction = wi;
  }
}

Mean walkMean(const SceneDescription& s, const models::RoughDielectric<1>& m, int raysPerPixel) {
  Camera camera(s.camera);
  Rng rng(42, 7);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x)
      for (int i = 0; i < raysPerPixel; ++i) {
        Ray ray = camera.generateRay(x + rng.nextFloat(), y + rng.nextFloat());
        double v = walk(m, ray, s.render.maxDepth, rng);
        sum += v, sum2 += v * v, ++n;
      }
  double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

TEST(RoughGlassRender, PathTracerAgreesWithABsdfOnlyWalkInAFurnace) {
  // Single scattering loses energy inside rough glass, so the furnace sphere is darker than
  // the environment by an amount no closed form gives; the walk measures it independently.
  // Light sampling through the surface is what the path tracer adds: were it refused, the
  // MIS weights of the sampled transmissions would leave that share missing.
  using D = MaterialDescription::Distribution;
  for (auto [alpha, ndf] :
       {std::pair{0.5f, D::Ggx}, std::pair{1.0f, D::Ggx}, std::pair{0.5f, D::Beckmann}}) {
    SceneDescription s = furnace(roughGlass(alpha, ndf));
    RenderOptions o;
    o.representation = "rgb";
    RenderResult r = render(s, o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    Mean image = imageMean(r);
    models::RoughDielectric<1> m;
    m.eta = 1.5f;
    m.alphaX = m.alphaY = alpha;
    m.ndf = ndf == D::Ggx ? MicrofacetDistribution::Ggx : MicrofacetDistribution::Beckmann;
    Mean reference = walkMean(s, m, 400);
    double sigma = std::hypot(image.stderror, reference.stderror);
    EXPECT_NEAR(image.mean, reference.mean, 5.0 * sigma + 1e-3)
        << "alpha " << alpha << ": path " << image.mean << " ± " << image.stderror << ", walk "
        << reference.mean << " ± " << reference.stderror;
    EXPECT_LE(image.mean, 1.0 + 5.0 * image.stderror) << alpha;
    EXPECT_LT(reference.mean, 0.995) << "single scattering should lose some energy";
    std::printf("rough glass alpha %g %s: path %.4f ± %.4f, walk %.4f ± %.4f\n", alpha,
                ndf == D::Ggx ? "ggx" : "beckmann", image.mean, image.stderror, reference.mean,
                reference.stderror);
  }
}

// Rough glass in front of an emitting wall: what it shows is the refracted wall.
SceneDescription window(const MaterialDescription& material) {
  SceneDescription s = testing::sphereScene(material, 24, 40.0f, "<rough glass window>");
  ShapeDescription wall;
  wall.mesh.positions = {{-1.5f, -3, 3}, {-1.5f, 3, 3}, {3, 3, 3}, {3, -3, 3}};
  wall.mesh.indices = {{0, 1, 2}, {0, 2, 3}};
  wall.emission = EmissionDescription{constant(1.0), true};
  s.shapes.push_back(wall);
  s.render.spp = 64;
  s.render.maxDepth = 16;
  return s;
}

TEST(RoughGlassRender, NearlySmoothRoughGlassRendersAsSmoothGlass) {
  MaterialDescription smooth = roughGlass(0.0f, MaterialDescription::Distribution::Beckmann);
  RenderOptions o;
  o.representation = "rgb";
  RenderResult reference = render(window(smooth), o);
  for (auto ndf :
       {MaterialDescription::Distribution::Beckmann, MaterialDescription::Distribution::Ggx}) {
    RenderResult r = render(window(roughGlass(1e-3f, ndf)), o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    // 4x4 blocks: the silhouette of the refracted wall edge agrees block by block.
    double worst = 0.0;
    for (int by = 0; by < 6; ++by)
      for (int bx = 0; bx < 6; ++bx) {
        double a = 0.0, b = 0.0;
        for (int y = 4 * by; y < 4 * by + 4; ++y)
          for (int x = 4 * bx; x < 4 * bx + 4; ++x) {
            a += r.film.xyz(x, y).y / 16.0;
            b += reference.film.xyz(x, y).y / 16.0;
          }
        worst = std::max(worst, std::abs(a - b));
      }
    EXPECT_LT(worst, 0.03) << "largest 4x4 block difference";
    Mean ma = imageMean(r), mb = imageMean(reference);
    EXPECT_NEAR(ma.mean, mb.mean, 5e-3) << ma.mean << " against smooth " << mb.mean;
  }
}

}  // namespace
}  // namespace prisme
