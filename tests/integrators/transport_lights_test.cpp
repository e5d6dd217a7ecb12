// Whole-transport tests of every light kind over a Lambert plane, with and without an
// occluder, through the full render path against closed forms:
// - point and spot: E = I cos θ / d² (spot: pbrt-v4's smoothstep falloff), zero in the
//   occluder's shadow;
// - directional: E = E⊥ cos θ, zero in the shadow;
// - environment of radiance Le over the plane with a black sphere above it: the sphere
//   hides the cosine-weighted fraction F = (R/d)² cos ψ of the sky (the form factor from a
//   surface element to a sphere wholly above its horizon, d the distance to the centre,
//   ψ its angle from the normal), so L = kd Le (1 - F);
// - a rectangular area light of radiance Le facing the plane: E = Le (1/2) Σ Θ_i (n · Γ_i)
//   over the edges of the part of the rectangle a point sees (Lambert's polygon formula,
//   Θ_i the angle edge i subtends, Γ_i the unit normal of the plane through the point and
//   the edge); the occluder's shadow on the light's plane is a rectangle too, so the part
//   seen is the light minus one rectangle.
// The exact image is integrated per pixel over a 16 x 16 grid of film positions. Pixels
// whose every position is in shadow must be exactly black; pixels wholly lit are grouped by
// their exact value, and in each group the mean of rendered / exact must be 1 within five
// standard errors (from the group's scatter); pixels on a shadow edge must lie between 0
// and their brightest position.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "geometry/shapes.h"
#include "integrators/render.h"
#include "sample_stats.h"

namespace prisme {
namespace {

constexpr const char* kRepresentations[] = {"rgb", "meyer", "hero:4", "full:5"};
constexpr double kKd = 0.5;

CurvePtr constant(double v) {
  return std::make_shared<ConstantCurve>(v);
}

// The plane y = 0 seen from (0, 3, 0) looking down (up = +z), 60° field of view.
SceneDescription planeScene(int resolution) {
  SceneDescription s;
  s.file = "<lit plane>";
  s.camera.position = Vec3(0, 3, 0);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.verticalFovDegrees = 60.0f;
  s.camera.width = s.camera.height = resolution;
  MaterialDescription white, black;
  white.name = "white";
  white.kd = constant(kKd);
  black.name = "black";
  black.kd = constant(0.0);
  s.materials = {white, black};
  ShapeDescription plane;
  plane.mesh = makeQuad(Vec3(-50, 0, -50), Vec3(50, 0, -50), Vec3(50, 0, 50), Vec3(-50, 0, 50));
  plane.material = 0;
  s.shapes.push_back(plane);
  s.render.spp = 64;
  s.render.maxDepth = 5;  // nothing can be reflected twice: the occluders are black
  return s;
}

// A black square |x|, |z| <= 0.5 at height 0.5 (both sides block shadow rays).
void addSquareOccluder(SceneDescription& s) {
  ShapeDescription square;
  square.mesh = makeQuad(Vec3(-0.5f, 0.5f, -0.5f), Vec3(-0.5f, 0.5f, 0.5f), Vec3(0.5f, 0.5f, 0.5f),
                         Vec3(0.5f, 0.5f, -0.5f));
  square.material = 1;
  s.shapes.push_back(square);
}

// Whether the segment from p towards q (or along the direction q if `direction`) crosses
// the square occluder.
bool crossesSquare(const Vec3d& p, const Vec3d& q, bool direction) {
  Vec3d d = direction ? q : q - p;
  if (std::abs(d.y) < 1e-12) return false;
  double t = (0.5 - p.y) / d.y;
  if (t <= 0.0 || (!direction && t >= 1.0)) return false;
  Vec3d x = p + t * d;
  return std::abs(x.x) <= 0.5 && std::abs(x.z) <= 0.5;
}

// Exact radiance along a camera ray, or a negative value where the ray is not on the plane.
using Radiance = std::function<double(const Vec3d& origin, const Vec3d& dir)>;

struct PixelTruth {
  double mean = 0.0, max = 0.0;
  bool allZero = true, allLit = true;
};

std::vector<PixelTruth> exactImage(const SceneDescription& s, const Radiance& radiance) {
  const int n = s.camera.width;
  const Vec3d origin(s.camera.position);
  const Vec3d forward = glm::normalize(Vec3d(s.camera.lookAt) - origin);
  const Vec3d right = glm::normalize(glm::cross(forward, Vec3d(s.camera.up)));
  const Vec3d up = glm::cross(right, forward);
  const double t = std::tan(glm::radians(double(s.camera.verticalFovDegrees)) / 2.0);
  std::vector<PixelTruth> out(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      PixelTruth& p = out[static_cast<size_t>(y) * n + x];
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          double sx = (2.0 * (x + (i + 0.5) / 16) / n - 1.0) * t;
          double sy = (1.0 - 2.0 * (y + (j + 0.5) / 16) / n) * t;
          double v = radiance(origin, glm::normalize(forward + sx * right + sy * up));
          p.mean += v / 256.0;
          p.max = std::max(p.max, v);
          (v > 0.0 ? p.allZero : p.allLit) = false;
        }
    }
  return out;
}

void expectMatchesExact(const SceneDescription& s, const Radiance& radiance,
                        const std::string& what) {
  std::vector<PixelTruth> truth = exactImage(s, radiance);
  for (const char* repr : kRepresentations) {
    RenderOptions o;
    o.representation = repr;
    RenderResult r = render(s, o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << what << " " << repr;
    const int n = s.camera.width;
    std::vector<std::pair<double, double>> lit;  // (exact, rendered / exact)
    int shadowed = 0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const PixelTruth& p = truth[static_cast<size_t>(y) * n + x];
        double got = r.film.xyz(x, y).y;
        if (p.allZero) {
          ++shadowed;
          EXPECT_EQ(got, 0.0) << what << " " << repr << ": light leaks into the shadow at pixel "
                              << x << "," << y;
        } else if (p.allLit) {
          lit.emplace_back(p.mean, got / p.mean);
        } else {
          EXPECT_GE(got, 0.0) << what << " " << repr;
          EXPECT_LE(got, p.max * 1.5) << what << " " << repr << " edge pixel " << x << "," << y;
        }
      }
    ASSERT_GE(lit.size(), 64u) << what;
    // Groups of equal size in order of the exact value: a wrong falloff or occlusion
    // fraction shows as a ratio away from 1 in the groups it affects.
    std::stable_sort(lit.begin(), lit.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const size_t groups = 6, per = lit.size() / groups;
    for (size_t g = 0; g < groups; ++g) {
      std::vector<double> ratios;
      for (size_t i = g * per; i < (g + 1) * per; ++i) ratios.push_back(lit[i].second);
      testing::MeanAndError group = testing::meanAndError(ratios);
      EXPECT_NEAR(group.mean, 1.0, 5.0 * group.stderror + 3e-3)
          << what << " " << repr << ": rendered / exact in group " << g << " (exact "
          << lit[g * per].first << " to " << lit[(g + 1) * per - 1].first << ")";
    }
    if (what.find("occluded") != std::string::npos) {
      EXPECT_GT(shadowed, 0) << what << ": the test must contain a shadow";
    }
  }
}

// The plane point a camera ray hits, if it hits the plane before the square occluder.
std::optional<Vec3d> planeHit(const Vec3d& o, const Vec3d& d, bool occluder) {
  if (occluder && crossesSquare(o, d, true)) return std::nullopt;
  if (d.y >= 0.0) return std::nullopt;
  return o + d * (-o.y / d.y);
}

void pointLikeLight(LightDescription::Kind kind, bool occluder) {
  SceneDescription s = planeScene(24);
  if (occluder) addSquareOccluder(s);
  LightDescription light;
  light.kind = kind;
  const Vec3d pos(0.3, 1.0, 0.2);
  const double intensity = 5.0;
  light.position = Vec3(pos);
  light.spectrum = constant(intensity);
  const double cosTotal = std::cos(glm::radians(75.0)), cosFalloff = std::cos(glm::radians(40.0));
  const Vec3d axis = glm::normalize(Vec3d(0.2, -1.0, 0.1));
  if (kind == LightDescription::Kind::Spot) {
    light.direction = Vec3(axis);
    light.cosTotalWidth = static_cast<float>(cosTotal);
    light.cosFalloffStart = static_cast<float>(cosFalloff);
  }
  s.lights.push_back(light);
  Radiance radiance = [&](const Vec3d& o, const Vec3d& d) {
    auto p = planeHit(o, d, occluder);
    if (!p) return 0.0;
    if (occluder && crossesSquare(*p, pos, false)) return 0.0;
    Vec3d toLight = pos - *p;
    double d2 = glm::dot(toLight, toLight);
    double cosTheta = toLight.y / std::sqrt(d2);
    double falloff = 1.0;
    if (kind == LightDescription::Kind::Spot) {
      double c = glm::dot(-toLight / std::sqrt(d2), axis);
      if (c <= cosTotal) return 0.0;
      if (c < cosFalloff) {
        double u = (c - cosTotal) / (cosFalloff - cosTotal);
        falloff = u * u * (3.0 - 2.0 * u);
      }
    }
    return kKd / kPi * intensity * falloff * cosTheta / d2;
  };
  expectMatchesExact(s, radiance,
                     std::string(kind == LightDescription::Kind::Spot ? "spot" : "point") +
                         (occluder ? ", occluded" : ""));
}

TEST(LightTransport, PointLightOverAPlaneFollowsInverseSquareCosineAndCastsAnExactShadow) {
  pointLikeLight(LightDescription::Kind::Point, false);
  pointLikeLight(LightDescription::Kind::Point, true);
}

// A point has no surface a shadow ray must stop short of: an occluder 2e-5 below the light
// (a lampshade against its bulb) still casts its shadow. With the light 1e-5 inside the
// square's edge, the plane is in shadow up to x = 0.75 and lit beyond. Shadow rays to points
// used to stop 1e-4 of their length early, and the whole plane was lit.
TEST(LightTransport, APointLightJustAboveAnOccluderIsHiddenByIt) {
  SceneDescription s = planeScene(24);
  addSquareOccluder(s);
  LightDescription light;
  light.kind = LightDescription::Kind::Point;
  const Vec3d pos(0.5 - 1e-5, 0.5 + 2e-5, 0.0);
  light.position = Vec3(pos);
  light.spectrum = constant(5.0);
  s.lights.push_back(light);
  Radiance radiance = [&](const Vec3d& o, const Vec3d& d) {
    auto p = planeHit(o, d, true);
    if (!p || crossesSquare(*p, pos, false)) return 0.0;
    Vec3d toLight = pos - *p;
    double d2 = glm::dot(toLight, toLight);
    return kKd / kPi * 5.0 * (toLight.y / std::sqrt(d2)) / d2;
  };
  expectMatchesExact(s, radiance, "point 2e-5 above the occluder");
}

TEST(LightTransport, SpotLightOverAPlaneFollowsItsFalloffAndCastsAnExactShadow) {
  pointLikeLight(LightDescription::Kind::Spot, false);
  pointLikeLight(LightDescription::Kind::Spot, true);
}

TEST(LightTransport, DirectionalLightOverAPlaneGivesIrradianceTimesCosineAndAnExactShadow) {
  for (bool occluder : {false, true}) {
    SceneDescription s = planeScene(24);
    if (occluder) addSquareOccluder(s);
    LightDescription light;
    light.kind = LightDescription::Kind::Directional;
    const Vec3d travel = glm::normalize(Vec3d(0.4, -1.0, 0.3));
    light.direction = Vec3(travel);
    const double irradiance = 3.0;
    light.spectrum = constant(irradiance);
    s.lights.push_back(light);
    Radiance radiance = [&](const Vec3d& o, const Vec3d& d) {
      auto p = planeHit(o, d, occluder);
      if (!p) return 0.0;
      if (occluder && crossesSquare(*p, -travel, true)) return 0.0;
      return kKd / kPi * irradiance * -travel.y;
    };
    expectMatchesExact(s, radiance, occluder ? "directional, occluded" : "directional");
  }
}

TEST(LightTransport, EnvironmentOverAPlaneUnderABlackSphereGivesTheSphereFormFactor) {
  const Vec3d center(0.4, 1.2, -0.3);
  const double radius = 0.6, le = 1.0;
  for (bool occluder : {false, true}) {
    SceneDescription s = planeScene(24);
    s.render.spp = 128;
    if (occluder) {
      ShapeDescription sphere;
      sphere.kind = ShapeDescription::Kind::Sphere;
      sphere.center = Vec3(center);
      sphere.radius = static_cast<float>(radius);
      sphere.material = 1;
      s.shapes.push_back(sphere);
    }
    LightDescription env;
    env.kind = LightDescription::Kind::Environment;
    env.spectrum = constant(le);
    s.lights.push_back(env);
    Radiance radiance = [&](const Vec3d& o, const Vec3d& d) {
      if (occluder) {
        // The camera ray meets the black sphere first: black.
        Vec3d oc = o - center;
        double b = glm::dot(oc, d), c = glm::dot(oc, oc) - radius * radius;
        if (b * b - c >= 0.0 && -b - std::sqrt(b * b - c) > 0.0) return 0.0;
      }
      Vec3d p = o + d * (-o.y / d.y);
      if (!occluder) return kKd * le;
      Vec3d toCenter = center - p;
      double dist = glm::length(toCenter);
      double formFactor = (radius / dist) * (radius / dist) * (toCenter.y / dist);
      return kKd * le * (1.0 - formFactor);
    };
    expectMatchesExact(s, radiance, occluder ? "environment, occluded by a sphere" : "environment");
  }
}

// Irradiance at p, normal +y, from a polygon of unit radiance wholly above p's horizon
// (Lambert 1760; Arvo 1995, "Applications of irradiance tensors").
double polygonIrradiance(const Vec3d& p, const std::vector<Vec3d>& corners) {
  double sum = 0.0;
  for (size_t i = 0; i < corners.size(); ++i) {
    Vec3d a = glm::normalize(corners[i] - p);
    Vec3d b = glm::normalize(corners[(i + 1) % corners.size()] - p);
    double theta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
    sum += theta * glm::normalize(glm::cross(a, b)).y;
  }
  return 0.5 * std::abs(sum);
}

// An axis-aligned rectangle [x0, x1] x [z0, z1] at height y.
struct Rect {
  double x0, x1, z0, z1, y;
  bool empty() const { return !(x1 > x0 && z1 > z0); }
  Rect intersect(const Rect& o) const {
    return {std::max(x0, o.x0), std::min(x1, o.x1), std::max(z0, o.z0), std::min(z1, o.z1), y};
  }
  double irradianceAt(const Vec3d& p) const {
    if (empty()) return 0.0;
    return polygonIrradiance(p, {{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}});
  }
  // Whether the ray o + t d meets it at some t > 0.
  bool hitBy(const Vec3d& o, const Vec3d& d) const {
    if (std::abs(d.y) < 1e-12) return false;
    double t = (y - o.y) / d.y;
    Vec3d x = o + t * d;
    return t > 0.0 && x.x >= x0 && x.x <= x1 && x.z >= z0 && x.z <= z1;
  }
};

TEST(LightTransport, RectangleLightOverAPlaneGivesLambertsPolygonIrradianceAndAnExactShadow) {
  // Off-centre and not square, so that a wrong orientation or a swapped edge shows.
  const Rect light{-0.6, 0.4, -0.3, 0.5, 1.5};
  const Rect occluderRect{-0.5, 0.5, -0.5, 0.5, 0.5};  // addSquareOccluder's square
  const double le = 4.0;
  for (bool occluder : {false, true}) {
    SceneDescription s = planeScene(24);
    if (occluder) addSquareOccluder(s);
    ShapeDescription emitter;
    // The winding makes its one emitting side face down, towards the plane.
    emitter.mesh = makeQuad(Vec3(light.x1, light.y, light.z0), Vec3(light.x1, light.y, light.z1),
                            Vec3(light.x0, light.y, light.z1), Vec3(light.x0, light.y, light.z0));
    emitter.emission = EmissionDescription{constant(le), false};
    s.shapes.push_back(emitter);
    Radiance radiance = [&](const Vec3d& o, const Vec3d& d) {
      // The camera sees the light's back (black) and the black occluder before the plane.
      if (light.hitBy(o, d) || (occluder && occluderRect.hitBy(o, d))) return 0.0;
      if (d.y >= 0.0) return 0.0;
      Vec3d p = o + d * (-o.y / d.y);
      double e = light.irradianceAt(p);
      if (occluder) {
        // The occluder seen from p, projected onto the light's plane: a rectangle scaled
        // about p by the ratio of the heights.
        const double k = light.y / occluderRect.y;
        Rect shadow{p.x + (occluderRect.x0 - p.x) * k, p.x + (occluderRect.x1 - p.x) * k,
                    p.z + (occluderRect.z0 - p.z) * k, p.z + (occluderRect.z1 - p.z) * k, light.y};
        const Rect hidden = light.intersect(shadow);
        const bool umbra = hidden.x0 == light.x0 && hidden.x1 == light.x1 &&
                           hidden.z0 == light.z0 && hidden.z1 == light.z1;
        e = umbra ? 0.0 : e - hidden.irradianceAt(p);
      }
      return kKd / kPi * le * std::max(e, 0.0);
    };
    expectMatchesExact(s, radiance, occluder ? "rectangle light, occluded" : "rectangle light");
  }
}

}  // namespace
}  // namespace prisme
