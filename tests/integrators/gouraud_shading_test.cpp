// Gouraud shading through the local integrator: at every pixel the rendered value equals
// the lecture's formula evaluated at the hit triangle's three corners (each with its vertex
// normal and its own direction to the eye) and interpolated with the hit's barycentrics,
// all recomputed here in double from the mesh and the camera ray the render loop traced.
// A corner just behind the outline (facing away from the eye) keeps its own normal: lit if
// it faces the light, dark if not, whichever way the eye is.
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

// Near the eye, and to the side: with the light beside the view, the corners behind the
// outline face towards the light on one side and away from it on the other.
const Vec3 kLight(1.5f, 2.0f, -4.0f), kSideLight(4.0f, 0.0f, 0.0f);
constexpr double kIntensity = 3.0, kKa = 0.2, kKd = 0.5, kKs = 0.4, kExponent = 20.0,
                 kAmbient = 0.3;

SceneDescription gouraudSphere(ShadingMode mode, Vec3 lightPosition = kLight) {
  SceneDescription s;
  s.file = "<gouraud sphere>";
  s.camera.position = Vec3(0, 0, -4);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 40.0f;
  s.camera.width = s.camera.height = 32;
  MaterialDescription m;
  m.type = MaterialType::PhongClassic;
  m.ka = flat(kKa);
  m.kd = flat(kKd);
  m.ks = flat(kKs);
  m.exponent = static_cast<float>(kExponent);
  s.materials.push_back(m);
  ShapeDescription sphere;
  sphere.mesh = makeUvSphere(Vec3(0.0f), 1.0f, 6, 12);
  sphere.mesh.shading = mode;
  sphere.material = 0;
  s.shapes.push_back(sphere);
  LightDescription light;
  light.kind = LightDescription::Kind::Point;
  light.position = lightPosition;
  light.spectrum = flat(kIntensity);
  s.lights.push_back(light);
  s.ambient = flat(kAmbient);
  s.render.integrator = "local";
  s.render.spp = 1;
  s.render.seed = 5;
  return s;
}

struct TriangleHit {
  int triangle = -1;
  double t = 1e300;
  Vec3d b;  // barycentrics of the corners in index order
};

// Möller-Trumbore over every triangle, in double.
TriangleHit intersect(const TriangleMesh& mesh, const Ray& ray) {
  TriangleHit best;
  Vec3d o(ray.origin), d(ray.direction);
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    const glm::uvec3& tri = mesh.indices[i];
    Vec3d p0(mesh.positions[tri.x]), p1(mesh.positions[tri.y]), p2(mesh.positions[tri.z]);
    Vec3d e1 = p1 - p0, e2 = p2 - p0, q = glm::cross(d, e2);
    double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-14) continue;
    Vec3d s = o - p0;
    double u = glm::dot(s, q) / det;
    Vec3d r = glm::cross(s, e1);
    double v = glm::dot(d, r) / det, t = glm::dot(e2, r) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || t <= 0.0 || t >= best.t) continue;
    best = {static_cast<int>(i), t, Vec3d(1.0 - u - v, u, v)};
  }
  return best;
}

// The lecture's formula at a corner: Ia ka + Ip/r² (kd cos θ + ks cos^n α), per channel.
// `n` is the corner's normal on the side of the triangle the eye sees. At a corner facing
// away from the eye, the direction to the eye is mirrored in its tangent plane (the diffuse
// term does not depend on it).
template <class R>
typename R::Spectrum lectureAt(const R& repr, const Wavelengths<R::kCapacity>& wl, Vec3d p, Vec3d n,
                               Vec3d eye, Vec3d light) {
  Vec3d wo = glm::normalize(eye - p), toLight = light - p;
  double r2 = glm::dot(toLight, toLight);
  Vec3d wi = toLight / std::sqrt(r2);
  if (glm::dot(n, wo) < 0.0) wo -= 2.0 * glm::dot(n, wo) * n;
  double cosTheta = glm::dot(n, wi), cosAlpha = glm::dot(2.0 * glm::dot(n, wo) * n - wo, wi);
  auto ka = channels(repr, flat(kKa), CurveRole::Reflectance, wl);
  auto kd = channels(repr, flat(kKd), CurveRole::Reflectance, wl);
  auto ks = channels(repr, flat(kKs), CurveRole::Reflectance, wl);
  auto ia = channels(repr, flat(kAmbient), CurveRole::Emission, wl);
  auto ip = channels(repr, flat(kIntensity), CurveRole::Emission, wl);
  typename R::Spectrum I(0.0f);
  for (int c = 0; c < R::kCapacity; ++c) {
    double v = double(ka[c]) * ia[c];
    if (cosTheta > 0.0)
      v += ip[c] / r2 * (kd[c] * cosTheta + ks[c] * std::pow(std::max(cosAlpha, 0.0), kExponent));
    I[c] = static_cast<float>(v);
  }
  return I;
}

class GouraudShading : public ::testing::TestWithParam<const char*> {};

// Per-pixel comparison with the formula; returns the number of pixels on the sphere whose
// three corners all face away from the light (their value is the ambient term alone).
int expectCornerValuesInterpolated(const char* representation, Vec3 lightPosition) {
  SceneDescription s = gouraudSphere(ShadingMode::Gouraud, lightPosition);
  RenderOptions o;
  o.representation = representation;
  RenderResult r = render(s, o);
  const TriangleMesh& mesh = s.shapes[0].mesh;
  int compared = 0, unlit = 0;
  double worst = 0.0, peak = 0.0;
  withRepresentation(RepresentationSpec::parse(representation), [&](const auto& repr) {
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        auto sample = firstSample(repr, s, x, y);
        TriangleHit hit = intersect(mesh, sample.ray);
        if (hit.triangle < 0) continue;
        // Skip rays within rounding of a triangle edge: Embree may pick the neighbour.
        if (std::min({hit.b.x, hit.b.y, hit.b.z}) < 1e-4) continue;
        const glm::uvec3& tri = mesh.indices[hit.triangle];
        typename std::decay_t<decltype(repr)>::Spectrum I(0.0f);
        const unsigned corner[3] = {tri.x, tri.y, tri.z};
        const Vec3d p0(mesh.positions[tri.x]), p1(mesh.positions[tri.y]), p2(mesh.positions[tri.z]);
        Vec3d ng = glm::cross(p1 - p0, p2 - p0);
        if (glm::dot(ng, Vec3d(sample.ray.direction)) > 0.0) ng = -ng;
        bool facesLight = false;
        for (int k = 0; k < 3; ++k) {
          const Vec3d p(mesh.positions[corner[k]]);
          Vec3d n(mesh.normals[corner[k]]);
          if (glm::dot(n, ng) < 0.0) n = -n;
          facesLight |= glm::dot(n, Vec3d(lightPosition) - p) > 0.0;
          auto c = lectureAt(repr, sample.wl, p, n, Vec3d(s.camera.position), Vec3d(lightPosition));
          for (int ch = 0; ch < repr.kCapacity; ++ch) I[ch] += static_cast<float>(hit.b[k] * c[ch]);
        }
        double want = repr.toXyz(I, sample.wl).y, got = r.film.xyz(x, y).y;
        unlit += facesLight ? 0 : 1;
        peak = std::max(peak, want);
        worst = std::max(worst, std::abs(got - want) / std::max(want, 1e-6));
        ++compared;
      }
  });
  EXPECT_GT(compared, 300);
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(worst, 1e-4) << representation;
  return unlit;
}

TEST_P(GouraudShading, EveryPixelIsTheCornerValuesInterpolatedBarycentrically) {
  expectCornerValuesInterpolated(GetParam(), kLight);
}

// Lit from the side, the outline has corners behind it on both sides of the terminator: the
// unlit side's stay dark (they used to be lit as if turned towards the eye, a bright rim on
// the dark side of the sphere).
TEST_P(GouraudShading, CornersBehindTheOutlineAreLitByTheirOwnNormalsUnderASideLight) {
  EXPECT_GT(expectCornerValuesInterpolated(GetParam(), kSideLight), 50);
}

// The artefact the lecture shows: a highlight inside a facet is lost when light is only
// computed at the corners, and Phong shading (normals interpolated, light per hit) keeps it.
TEST_P(GouraudShading, MissesTheHighlightThatPhongShadingKeeps) {
  RenderOptions o;
  o.representation = GetParam();
  RenderResult gouraud = render(gouraudSphere(ShadingMode::Gouraud), o);
  RenderResult phong = render(gouraudSphere(ShadingMode::Phong), o);
  double peakG = 0.0, peakP = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      peakG = std::max(peakG, gouraud.film.xyz(x, y).y);
      peakP = std::max(peakP, phong.film.xyz(x, y).y);
    }
  EXPECT_LT(peakG, 0.8 * peakP) << "Gouraud peak " << peakG << ", Phong peak " << peakP;
}

INSTANTIATE_TEST_SUITE_P(EveryRepresentation, GouraudShading,
                         ::testing::Values("rgb", "meyer", "hero:4", "full:5"),
                         testing::representationParamName);

}  // namespace
}  // namespace prisme
