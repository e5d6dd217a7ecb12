// Whole-transport furnaces: a camera inside a closed, uniformly emitting enclosure, through
// the full render path (scene, Embree, light sampling, MIS, roulette, film), against the
// closed form of the radiance. Every surface emits Le (two-sided) and reflects with albedo
// a; a path that bounces k times carries Le a^k, so with max depth d
//   L = Le (1 + a + ... + a^d),   and Le / (1 - a) without a limit.
// For specular materials seen from the centre of a sphere every bounce is at normal
// incidence (the reflected ray passes through the centre again), so a is the normal-
// incidence reflectance: the mirror's r, ((η-1)/(η+1))² for glass (the transmitted part
// leaves the sphere into black space), ((n-1)²+k²)/((n+1)²+k²) for a conductor.
// The rough Cook-Torrance lobe has no closed-form albedo: it is checked on a convex sphere
// in a uniform environment against the albedo integrated numerically from its BRDF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/shapes.h"
#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "materials/models/cook_torrance.h"
#include "sample_stats.h"

namespace prisme {
namespace {

constexpr const char* kRepresentations[] = {"rgb", "meyer", "hero:4", "full:5"};

CurvePtr constant(double v) {
  return std::make_shared<ConstantCurve>(v);
}

enum class Enclosure { Sphere, Box };

// A camera at the centre of a closed sphere of radius 1 or of the cube [-1, 1]^3 whose
// every surface is `material` and emits Le on both sides.
SceneDescription enclosure(Enclosure kind, const MaterialDescription& material, double le) {
  SceneDescription s;
  s.file = "<furnace>";
  s.camera.position = Vec3(0.0f);
  s.camera.lookAt = Vec3(0.3f, 0.2f, 1.0f);
  s.camera.verticalFovDegrees = 90.0f;
  s.camera.width = s.camera.height = 16;
  s.materials.push_back(material);
  EmissionDescription emission{constant(le), true};
  if (kind == Enclosure::Sphere) {
    ShapeDescription sphere;
    sphere.kind = ShapeDescription::Kind::Sphere;
    sphere.radius = 1.0f;
    sphere.material = 0;
    sphere.emission = emission;
    s.shapes.push_back(sphere);
  } else {
    // Six faces of the cube, each facing inwards.
    const Vec3 c[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {5, 4, 7, 6}, {4, 0, 3, 7},
                             {1, 5, 6, 2}, {4, 5, 1, 0}, {3, 2, 6, 7}};
    for (const auto& f : faces) {
      ShapeDescription quad;
      quad.mesh = makeQuad(c[f[0]], c[f[1]], c[f[2]], c[f[3]]);
      quad.material = 0;
      quad.emission = emission;
      s.shapes.push_back(quad);
    }
  }
  return s;
}

MaterialDescription lambert(double kd) {
  MaterialDescription m;
  m.name = "lambert";
  m.kd = constant(kd);
  return m;
}

double geometricSum(double a, int depth) {
  double sum = 0.0, term = 1.0;
  for (int k = 0; k <= depth; ++k, term *= a) sum += term;
  return sum;
}

struct Setting {
  int maxDepth;
  int rouletteDepth;  // >= maxDepth: no roulette
  const char* label;
};

// Max depth 0, 1, 2, 5 without and with roulette, and "no limit": 64 bounces (a^64 is
// below 1e-19) without roulette, 1024 with it.
constexpr Setting kSettings[] = {
    {0, 1024, "depth 0"},        {1, 1024, "depth 1"},
    {2, 1024, "depth 2"},        {5, 1024, "depth 5"},
    {2, 0, "depth 2, roulette"}, {5, 1, "depth 5, roulette"},
    {64, 1024, "unlimited"},     {1024, 2, "unlimited, roulette"},
};

// The bound: 5 standard errors of the image mean plus 2e-3 relative for the
// representation's projection of a flat spectrum (Meyer's and hero's weights).
void expectRadiance(const SceneDescription& scene, const char* repr, double expected,
                    const std::string& what) {
  RenderOptions o;
  o.representation = repr;
  RenderResult r = render(scene, o);
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << what << " " << repr;
  testing::MeanAndError s = testing::imageMeanY(r.film);
  EXPECT_NEAR(s.mean, expected, 5.0 * s.stderror + 2e-3 * expected)
      << what << " in " << repr << ": mean Y " << s.mean << " +- " << s.stderror << ", exact "
      << expected;
}

class TransportFurnace : public ::testing::TestWithParam<Enclosure> {};

TEST_P(TransportFurnace, LambertEnclosureGivesTheGeometricSeriesAtEveryDepth) {
  const double le = 0.5, kd = 0.5;
  for (const Setting& setting : kSettings)
    for (const char* repr : kRepresentations) {
      SceneDescription s = enclosure(GetParam(), lambert(kd), le);
      s.render.spp = 32;
      s.render.maxDepth = setting.maxDepth;
      s.render.rouletteDepth = setting.rouletteDepth;
      expectRadiance(s, repr, le * geometricSum(kd, setting.maxDepth), setting.label);
    }
}

TEST_P(TransportFurnace, NearlyWhiteLambertEnclosureConvergesToLeOverOneMinusAlbedo) {
  // Albedo 0.9: paths of tens of bounces matter, so roulette's reweighting is exercised.
  const double le = 0.1, kd = 0.9;
  for (const char* repr : kRepresentations) {
    SceneDescription s = enclosure(GetParam(), lambert(kd), le);
    s.render.spp = 32;
    s.render.maxDepth = 1024;
    s.render.rouletteDepth = 3;
    expectRadiance(s, repr, le / (1.0 - kd), "kd 0.9, roulette");
  }
}

// Albedo 0.99: a path carries Le for about a hundred bounces. Roulette may end a path only
// once its throughput has fallen below 1, so a survivor's weight stays at most 1 and every
// pixel is a mean of bounded, light-tailed path lengths. (A floor of 5% on the termination
// probability reweighted survivors by 1/0.95 per bounce: above albedo 0.975 the variance
// was infinite, and this image came out about 25% dark with pixels at 6x the mean.)
TEST_P(TransportFurnace, AlmostWhiteLambertEnclosureHasNoFirefliesUnderRoulette) {
  const double le = 0.01, kd = 0.99;
  for (const char* repr : {"rgb", "full:5"}) {
    SceneDescription s = enclosure(GetParam(), lambert(kd), le);
    s.render.spp = 32;
    s.render.maxDepth = 1024;
    s.render.rouletteDepth = 3;
    const double expected = le / (1.0 - kd) * (1.0 - std::pow(kd, 1025));
    RenderOptions o;
    o.representation = repr;
    RenderResult r = render(s, o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << repr;
    testing::MeanAndError m = testing::imageMeanY(r.film);
    EXPECT_NEAR(m.mean, expected, 5.0 * m.stderror + 2e-3 * expected) << repr;
    // A pixel is the mean of 32 path lengths of relative spread about 1: 0.18 relative,
    // so over 256 pixels none should be 2.5x the mean (over 8 standard deviations).
    double brightest = 0.0;
    for (int y = 0; y < r.film.height(); ++y)
      for (int x = 0; x < r.film.width(); ++x) brightest = std::max(brightest, r.film.xyz(x, y).y);
    EXPECT_LT(brightest, 2.5 * expected) << repr;
  }
}

TEST_P(TransportFurnace, MirrorEnclosureGivesTheGeometricSeriesOfItsReflectance) {
  const double le = 0.5, r = 0.7;
  MaterialDescription m;
  m.name = "mirror";
  m.type = MaterialType::Mirror;
  m.reflectance = constant(r);
  for (const Setting& setting : kSettings)
    for (const char* repr : kRepresentations) {
      SceneDescription s = enclosure(GetParam(), m, le);
      s.render.spp = 16;
      s.render.maxDepth = setting.maxDepth;
      s.render.rouletteDepth = setting.rouletteDepth;
      expectRadiance(s, repr, le * geometricSum(r, setting.maxDepth),
                     std::string("mirror, ") + setting.label);
    }
}

INSTANTIATE_TEST_SUITE_P(ClosedSphereAndBox, TransportFurnace,
                         ::testing::Values(Enclosure::Sphere, Enclosure::Box), [](const auto& p) {
                           return p.param == Enclosure::Sphere ? "Sphere" : "Box";
                         });

TEST(TransportFurnace, GlassSphereSeenFromItsCentreReflectsTheNormalIncidenceFresnelSeries) {
  const double le = 0.5, eta = 1.5;
  const double f0 = std::pow((eta - 1.0) / (eta + 1.0), 2.0);
  MaterialDescription m;
  m.name = "glass";
  m.type = MaterialType::Dielectric;
  m.eta = constant(eta);
  for (const Setting& setting : kSettings)
    for (const char* repr : kRepresentations) {
      SceneDescription s = enclosure(Enclosure::Sphere, m, le);
      s.render.spp = 64;
      s.render.maxDepth = setting.maxDepth;
      s.render.rouletteDepth = setting.rouletteDepth;
      expectRadiance(s, repr, le * geometricSum(f0, setting.maxDepth),
                     std::string("glass, ") + setting.label);
    }
}

TEST(TransportFurnace, ConductorSphereSeenFromItsCentreReflectsTheNormalIncidenceSeries) {
  const double le = 0.5, n = 0.5, k = 2.0;
  const double f0 = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
  MaterialDescription m;
  m.name = "metal";
  m.type = MaterialType::Conductor;
  m.eta = constant(n);
  m.k = constant(k);
  m.reflectance = constant(1.0);
  for (const Setting& setting : kSettings)
    for (const char* repr : kRepresentations) {
      SceneDescription s = enclosure(Enclosure::Sphere, m, le);
      s.render.spp = 16;
      s.render.maxDepth = setting.maxDepth;
      s.render.rouletteDepth = setting.rouletteDepth;
      expectRadiance(s, repr, le * geometricSum(f0, setting.maxDepth),
                     std::string("conductor, ") + setting.label);
    }
}

// Directional albedo of a Cook-Torrance lobe by midpoint quadrature over the hemisphere in
// (cos θ, φ): independent of the lobe's importance sampling, which the render uses.
double cookTorranceAlbedo(const models::CookTorrance<1>& lobe, double cosThetaO) {
  const Vec3 wo(static_cast<float>(std::sqrt(1.0 - cosThetaO * cosThetaO)), 0.0f,
                static_cast<float>(cosThetaO));
  const int nu = 1024, nphi = 1024;
  double sum = 0.0;
  for (int i = 0; i < nu; ++i) {
    double c = (i + 0.5) / nu, sinTheta = std::sqrt(1.0 - c * c);
    for (int j = 0; j < nphi; ++j) {
      double phi = 2.0 * kPi * (j + 0.5) / nphi;
      Vec3 wi(static_cast<float>(sinTheta * std::cos(phi)),
              static_cast<float>(sinTheta * std::sin(phi)), static_cast<float>(c));
      // evalCos = f cos θi; dω = d(cos θ) dφ.
      sum += lobe.evalCos(wo, wi)[0];
    }
  }
  return sum * (1.0 / nu) * (2.0 * kPi / nphi);
}

TEST(TransportFurnace, CookTorranceSphereInUniformLightReflectsItsNumericalAlbedo) {
  for (auto fresnel : {MaterialDescription::Fresnel::One, MaterialDescription::Fresnel::Dielectric})
    for (double thetaO : {0.0, 60.0}) {
      const float alpha = 0.3f;
      MaterialDescription m;
      m.name = "cook_torrance";
      m.type = MaterialType::CookTorrance;
      m.kd = constant(0.0);
      m.ks = constant(1.0);
      m.alphaX = m.alphaY = alpha;
      m.fresnel = fresnel;
      m.eta = constant(1.5);
      models::CookTorrance<1> lobe;
      lobe.alphaX = lobe.alphaY = alpha;
      lobe.fresnel = fresnel == MaterialDescription::Fresnel::One
                         ? models::FresnelTerm<1>::one()
                         : models::FresnelTerm<1>::dielectric(1.5f);
      const double albedo = cookTorranceAlbedo(lobe, std::cos(glm::radians(thetaO)));

      // A narrow camera aimed at the point of the unit sphere whose normal makes θo with
      // the view direction: the 0.1° field covers ±0.6° of θo, where the albedo is flat.
      SceneDescription s = testing::sphereFurnace(m, 1, 40.0f, "<cook-torrance furnace>");
      const Vec3 p(0.0f, 0.0f, -1.0f);
      const float t = glm::radians(static_cast<float>(thetaO));
      const Vec3 toCamera(std::sin(t), 0.0f, -std::cos(t));
      s.camera.position = p + 10.0f * toCamera;
      s.camera.lookAt = p;
      s.camera.verticalFovDegrees = 0.1f;
      s.camera.width = s.camera.height = 8;
      s.render.spp = 512;
      s.render.maxDepth = 8;
      for (const char* repr : kRepresentations)
        expectRadiance(s, repr, albedo,
                       "cook-torrance, theta_o " + std::to_string(thetaO) + ", albedo " +
                           std::to_string(albedo));
    }
}

}  // namespace
}  // namespace prisme
