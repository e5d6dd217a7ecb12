// The local integrator against the lecture's formula, I = Ia ka + Ip/r² (kd cos θ + ks cos^n α),
// evaluated in closed form per pixel at the exact camera ray the render loop traced (same
// seed, same stream, 1 spp: integrator_test_scenes.h), per channel with the renderer's
// own channel values and converted by the representation's own toXyz. So the comparison is
// exact up to float rounding in every representation, hero included, whose wavelengths
// differ from pixel to pixel.
#include <gtest/gtest.h>

#include "geometry/shapes.h"
#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "spectral/representation_dispatch.h"

namespace prisme {
namespace {

using testing::channels;
using testing::firstSample;
using testing::flat;

struct Terms {
  const char* name;
  double ka, kd, ks, exponent, ambient;
};

const Vec3 kLight(1.5f, 2.0f, -4.0f);
constexpr double kIntensity = 3.0;

// A phong_classic unit sphere at the origin seen from (0, 0, -4), lit by one point light.
SceneDescription litSphere(const Terms& t) {
  SceneDescription s;
  s.file = "<lit sphere>";
  s.camera.position = Vec3(0, 0, -4);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 40.0f;
  s.camera.width = s.camera.height = 32;
  MaterialDescription m;
  m.type = MaterialType::PhongClassic;
  m.ka = flat(t.ka);
  m.kd = flat(t.kd);
  m.ks = flat(t.ks);
  m.exponent = static_cast<float>(t.exponent);
  s.materials.push_back(m);
  ShapeDescription sphere;
  sphere.kind = ShapeDescription::Kind::Sphere;
  sphere.material = 0;
  s.shapes.push_back(sphere);
  LightDescription light;
  light.kind = LightDescription::Kind::Point;
  light.position = kLight;
  light.spectrum = flat(kIntensity);
  s.lights.push_back(light);
  s.ambient = flat(t.ambient);
  s.render.integrator = "local";
  s.render.spp = 1;
  s.render.seed = 11;
  return s;
}

// The lecture's formula at the sphere point the ray hits, converted to Y; nullopt if the
// ray misses the sphere.
template <class R>
std::optional<double> lectureY(const R& repr, const SceneDescription& s, const Terms& t, int x,
                               int y) {
  auto sample = firstSample(repr, s, x, y);
  Vec3d o(sample.ray.origin), d(sample.ray.direction);
  double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
  if (disc <= 0.0) return std::nullopt;
  Vec3d p = o + d * (-b - std::sqrt(disc)), n = p, wo = -d;
  Vec3d toLight = Vec3d(kLight) - p;
  double r2 = glm::dot(toLight, toLight);
  Vec3d wi = toLight / std::sqrt(r2);
  double cosTheta = glm::dot(n, wi);
  double cosAlpha = glm::dot(2.0 * glm::dot(n, wo) * n - wo, wi);  // mirror of wo vs wi
  const auto& wl = sample.wl;
  auto ka = channels(repr, flat(t.ka), CurveRole::Reflectance, wl);
  auto kd = channels(repr, flat(t.kd), CurveRole::Reflectance, wl);
  auto ks = channels(repr, flat(t.ks), CurveRole::Reflectance, wl);
  auto ia = channels(repr, flat(t.ambient), CurveRole::Emission, wl);
  auto ip = channels(repr, flat(kIntensity), CurveRole::Emission, wl);
  typename R::Spectrum I(0.0f);
  for (int c = 0; c < R::kCapacity; ++c) {
    double v = double(ka[c]) * ia[c];
    if (cosTheta > 0.0)
      v += ip[c] / r2 * (kd[c] * cosTheta + ks[c] * std::pow(std::max(cosAlpha, 0.0), t.exponent));
    I[c] = static_cast<float>(v);
  }
  return repr.toXyz(I, wl).y;
}

class LocalLectureFormula : public ::testing::TestWithParam<const char*> {};

TEST_P(LocalLectureFormula, SpherePixelsMatchTheClosedFormForEachTermAndTheirSum) {
  const Terms cases[] = {{"ka only", 0.4, 0, 0, 1, 0.25},
                         {"kd only", 0, 0.6, 0, 1, 0},
                         {"Phong only", 0, 0, 0.5, 20, 0},
                         {"sum", 0.3, 0.5, 0.4, 20, 0.2}};
  for (const Terms& t : cases) {
    SceneDescription s = litSphere(t);
    RenderOptions o;
    o.representation = GetParam();
    RenderResult r = render(s, o);
    EXPECT_EQ(r.stats.cameraRays, 32u * 32u);
    EXPECT_EQ(r.stats.shadowRays + r.stats.extensionRays, 0u);  // no visibility, no bounce
    // Pixels wholly inside the silhouette (1.5 pixels of margin, as in analytic_scenes_test).
    double rad = std::tan(std::asin(0.25)) / std::tan(glm::radians(20.0)) * 16.0;
    std::vector<std::pair<double, double>> pairs;  // (rendered, expected)
    double peak = 0.0;
    withRepresentation(RepresentationSpec::parse(GetParam()), [&](const auto& repr) {
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          if (std::hypot(x + 0.5 - 16.0, y + 0.5 - 16.0) > rad - 1.5) continue;
          auto expected = lectureY(repr, s, t, x, y);
          ASSERT_TRUE(expected) << x << "," << y;
          pairs.emplace_back(r.film.xyz(x, y).y, *expected);
          peak = std::max(peak, *expected);
        }
    });
    ASSERT_GT(pairs.size(), 300u);
    ASSERT_GT(peak, 0.0) << t.name;
    // 1e-4 relative on every pixel above 1e-2 of the image's peak, 1e-6 of the peak below:
    // there cos^n α underflows float, and near the light's terminator (cos θ -> 0) the
    // float hit point's rounding (~1e-7) is a large share of a small cos θ.
    double worst = 0.0;
    for (auto [got, want] : pairs) {
      double scale = std::max(want, 1e-2 * peak);
      worst = std::max(worst, std::abs(got - want) / scale);
    }
    EXPECT_LT(worst, 1e-4) << GetParam() << " " << t.name;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRepresentation, LocalLectureFormula,
                         ::testing::Values("rgb", "meyer", "hero:4", "full:5"),
                         testing::representationParamName);

}  // namespace
}  // namespace prisme
