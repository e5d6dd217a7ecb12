// Whitted ray tracing against geometry and optics in closed form, and against the local
// model where the two must agree:
// - a square occluder between a point light and a plane: the local integrator is blind to
//   it (the image is unchanged), Whitted shows its hard shadow, whose footprint is the
//   square projected from the light; pixels wholly inside it are ambient only, pixels
//   wholly outside it equal the local image;
// - a mirror facing a Lambert wall shows the wall's closed-form radiance times the
//   mirror's reflectance, at the reflected point of each pixel's camera ray;
// - a glass slab of thickness t offsets a ray laterally by d = t sin(i - r)/cos r: a small
//   emitter is seen through it exactly where the offset line meets it, with radiance
//   (1 - F_in)(1 - F_out) Le, and not where the unrefracted line points;
// - a glass sphere under a uniform sky is invisible: both Fresnel branches are followed
//   and together carry all the incident energy.
#include <gtest/gtest.h>

#include "geometry/shapes.h"
#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "integrators/whitted_integrator.h"
#include "materials/fresnel.h"
#include "spectral/representation_dispatch.h"

namespace prisme {
namespace {

using testing::channels;
using testing::firstSample;
using testing::flat;

constexpr const char* kRepresentations[] = {"rgb", "meyer", "hero:4", "full:5"};

// The plane y = 0 (Lambert, kd = ka = 0.5) seen from (0, 3, 0) looking down, a point light
// at (2, 2, 0) and a black square 0.75 <= x <= 1.25, |z| <= 0.25 at height 1. Its shadow is
// the square scaled by 2 about the light's foot: |x|, |z| <= 0.5. The camera sees the
// square over 1.125 <= x <= 1.875, |z| <= 0.375 of the plane (scaled by 1.5 from above).
SceneDescription shadowScene(bool occluder) {
  SceneDescription s;
  s.file = "<shadow>";
  s.camera.position = Vec3(0, 3, 0);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.verticalFovDegrees = 60.0f;
  s.camera.width = s.camera.height = 32;
  MaterialDescription white, black;
  white.kd = white.ka = flat(0.5);
  black.kd = black.ka = flat(0.0);
  s.materials = {white, black};
  ShapeDescription plane;
  plane.mesh = makeQuad(Vec3(-50, 0, -50), Vec3(50, 0, -50), Vec3(50, 0, 50), Vec3(-50, 0, 50));
  plane.material = 0;
  s.shapes.push_back(plane);
  if (occluder) {
    ShapeDescription square;
    square.mesh = makeQuad(Vec3(0.75f, 1, -0.25f), Vec3(1.25f, 1, -0.25f), Vec3(1.25f, 1, 0.25f),
                           Vec3(0.75f, 1, 0.25f));
    square.material = 1;
    s.shapes.push_back(square);
  }
  LightDescription light;
  light.kind = LightDescription::Kind::Point;
  light.position = Vec3(2, 2, 0);
  light.spectrum = flat(20.0);
  s.lights.push_back(light);
  s.ambient = flat(0.1);
  s.render.spp = 2;
  return s;
}

// Where a film position's ray meets the plane y = 0.
Vec2 onPlane(const Camera& camera, float fx, float fy) {
  Ray r = camera.generateRay(fx, fy);
  float t = -r.origin.y / r.direction.y;
  return {r.origin.x + t * r.direction.x, r.origin.z + t * r.direction.z};
}

// Whether the footprint of pixel (x, y) on the plane (the quad of its corners) is wholly
// inside, or wholly outside, the box |p - centre| <= half.
enum class Footprint { Inside, Outside, Straddles };
Footprint footprint(const Camera& camera, int x, int y, Vec2 lo, Vec2 hi) {
  int inside = 0;
  Vec2 mn(1e9f), mx(-1e9f);
  for (int corner = 0; corner < 4; ++corner) {
    Vec2 p = onPlane(camera, float(x + (corner & 1)), float(y + (corner >> 1)));
    inside += p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
    mn = glm::min(mn, p);
    mx = glm::max(mx, p);
  }
  if (inside == 4) return Footprint::Inside;  // the box is convex
  bool disjoint = mx.x < lo.x || mn.x > hi.x || mx.y < lo.y || mn.y > hi.y;
  return disjoint ? Footprint::Outside : Footprint::Straddles;
}

TEST(LocalAndWhitted, AnOccluderChangesNothingLocallyAndCastsTheAnalyticHardShadowInWhitted) {
  for (const char* repr : kRepresentations) {
    RenderOptions o;
    o.representation = repr;
    o.integrator = "local";
    RenderResult localFree = render(shadowScene(false), o);
    RenderResult localBlocked = render(shadowScene(true), o);
    o.integrator = "whitted";
    RenderResult whitted = render(shadowScene(true), o);
    SceneDescription ambientOnly = shadowScene(true);
    ambientOnly.lights.clear();
    o.integrator = "local";
    RenderResult ambient = render(ambientOnly, o);
    EXPECT_GT(whitted.stats.shadowRays, 0u);

    Camera camera(shadowScene(true).camera);
    int shadowed = 0, lit = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        auto seesOccluder = footprint(camera, x, y, {1.125f, -0.375f}, {1.875f, 0.375f});
        if (seesOccluder != Footprint::Outside) continue;
        double free = localFree.film.xyz(x, y).y;
        EXPECT_EQ(localBlocked.film.xyz(x, y).y, free) << repr << " " << x << "," << y;
        auto shadow = footprint(camera, x, y, {-0.5f, -0.5f}, {0.5f, 0.5f});
        double got = whitted.film.xyz(x, y).y;
        if (shadow == Footprint::Inside) {
          ++shadowed;
          double want = ambient.film.xyz(x, y).y;
          ASSERT_GT(want, 0.0);
          EXPECT_NEAR(got, want, 1e-6 * want) << repr << " in shadow " << x << "," << y;
        } else if (shadow == Footprint::Outside) {
          ++lit;
          EXPECT_NEAR(got, free, 1e-6 * free) << repr << " lit " << x << "," << y;
          EXPECT_GT(free, 1.5 * ambient.film.xyz(x, y).y) << "the light must matter here";
        }
      }
    EXPECT_GT(shadowed, 30) << repr;
    EXPECT_GT(lit, 500) << repr;
  }
}

constexpr double kWallKd = 0.5, kMirrorR = 0.7, kLampI = 2.0;
const Vec3 kLamp(0.3f, 0.2f, -1.0f);

// A mirror z = 0 seen from (0, 0, -3); behind the camera a Lambert wall z = -5, lit by a
// point light between the two.
SceneDescription mirrorScene() {
  SceneDescription s;
  s.file = "<mirror>";
  s.camera.position = Vec3(0, 0, -3);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 50.0f;
  s.camera.width = s.camera.height = 24;
  MaterialDescription mirror, wall;
  mirror.type = MaterialType::Mirror;
  mirror.reflectance = flat(kMirrorR);
  wall.kd = flat(kWallKd);
  s.materials = {mirror, wall};
  ShapeDescription m, w;
  m.mesh = makeQuad(Vec3(-20, -20, 0), Vec3(20, -20, 0), Vec3(20, 20, 0), Vec3(-20, 20, 0));
  m.material = 0;
  w.mesh = makeQuad(Vec3(-40, -40, -5), Vec3(40, -40, -5), Vec3(40, 40, -5), Vec3(-40, 40, -5));
  w.material = 1;
  s.shapes = {m, w};
  LightDescription light;
  light.kind = LightDescription::Kind::Point;
  light.position = kLamp;
  light.spectrum = flat(kLampI);
  s.lights.push_back(light);
  s.render.spp = 1;
  s.render.seed = 5;
  s.render.integrator = "whitted";
  return s;
}

TEST(Whitted, AMirrorShowsTheLambertWallBehindTheCameraScaledByItsReflectance) {
  SceneDescription s = mirrorScene();
  for (const char* name : kRepresentations) {
    RenderOptions o;
    o.representation = name;
    RenderResult r = render(s, o);
    // One reflected ray per pixel, and one shadow ray at the wall.
    EXPECT_EQ(r.stats.extensionRays, 24u * 24u) << name;
    EXPECT_EQ(r.stats.shadowRays, 24u * 24u) << name;
    double worst = 0.0;
    withRepresentation(RepresentationSpec::parse(name), [&](const auto& repr) {
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
          auto sample = firstSample(repr, s, x, y);
          Vec3d o0(sample.ray.origin), d(sample.ray.direction);
          Vec3d pm = o0 + d * (-o0.z / d.z);            // on the mirror
          Vec3d dr(d.x, d.y, -d.z);                     // reflected
          Vec3d pw = pm + dr * ((-5.0 - pm.z) / dr.z);  // on the wall
          Vec3d toLamp = Vec3d(kLamp) - pw;
          double d2 = glm::dot(toLamp, toLamp), cosTheta = toLamp.z / std::sqrt(d2);
          auto r0 = channels(repr, flat(kMirrorR), CurveRole::Reflectance, sample.wl);
          auto kd = channels(repr, flat(kWallKd), CurveRole::Reflectance, sample.wl);
          auto ip = channels(repr, flat(kLampI), CurveRole::Emission, sample.wl);
          using R = std::decay_t<decltype(repr)>;
          typename R::Spectrum L(0.0f);
          for (int c = 0; c < R::kCapacity; ++c)
            L[c] = static_cast<float>(r0[c] * kd[c] / kPi * ip[c] * cosTheta / d2);
          double want = repr.toXyz(L, sample.wl).y;
          worst = std::max(worst, std::abs(r.film.xyz(x, y).y - want) / want);
        }
    });
    EXPECT_LT(worst, 1e-4) << name;
  }
}

// A slab 0 <= z <= t of glass (eta 1.5) between the origin and the plane z = 3, made of its
// two faces with outward normals.
constexpr float kSlabT = 1.0f, kEta = 1.5f, kEmitterZ = 3.0f, kEmitterRadius = 0.02f;

SceneDescription slabScene(float emitterX) {
  SceneDescription s;
  s.file = "<slab>";
  MaterialDescription glass;
  glass.type = MaterialType::Dielectric;
  glass.eta = flat(kEta);
  s.materials = {glass};
  ShapeDescription front, back, emitter;
  // Wound so that the front's normal faces -z and the back's +z: out of the glass.
  front.mesh = makeQuad(Vec3(-50, -50, 0), Vec3(-50, 50, 0), Vec3(50, 50, 0), Vec3(50, -50, 0));
  back.mesh = makeQuad(Vec3(-50, -50, kSlabT), Vec3(50, -50, kSlabT), Vec3(50, 50, kSlabT),
                       Vec3(-50, 50, kSlabT));
  front.material = back.material = 0;
  emitter.kind = ShapeDescription::Kind::Sphere;
  emitter.center = Vec3(emitterX, 0, kEmitterZ);
  emitter.radius = kEmitterRadius;
  emitter.emission = EmissionDescription{flat(1.0), false};
  s.shapes = {front, back, emitter};
  s.render.maxDepth = 8;
  return s;
}

// The radiance (channel 0, rgb) along a ray from (0, 0, -2) at `incidence` from the slab's
// normal, in the xz plane.
float throughSlab(float emitterX, float incidence, PathStats& stats) {
  SceneDescription s = slabScene(emitterX);
  SceneGeometry geometry(s);
  RgbRepresentation repr;
  PreparedScene<RgbRepresentation> prepared(repr, s, geometry);
  WhittedIntegrator<RgbRepresentation> whitted(prepared);
  Ray ray{Vec3(0, 0, -2), Vec3(std::sin(incidence), 0, std::cos(incidence))};
  auto wl = repr.sampleWavelengths(0.5f);
  Sampler sampler(SamplerKind::Sobol, 1, 2, 0);
  return whitted.radiance(ray, wl, sampler, stats)[0];
}

TEST(Whitted, AGlassSlabOffsetsTheRayByTheAnalyticLateralDisplacement) {
  for (float degreesI : {20.0f, 40.0f, 60.0f}) {
    float i = glm::radians(degreesI), r = std::asin(std::sin(i) / kEta);
    float d = kSlabT * std::sin(i - r) / std::cos(r);
    // Without the slab the ray would cross z = 3 at x0; the offset moves it back (towards
    // the normal) by d / cos i along the plane.
    float x0 = (kEmitterZ + 2.0f) * std::tan(i), x = x0 - d / std::cos(i);
    ASSERT_GT(d / std::cos(i), 3 * kEmitterRadius);  // the unrefracted line misses clearly
    PathStats stats;
    float seen = throughSlab(x, i, stats);
    float fIn = fresnelDielectric(std::cos(i), kEta), fOut = fresnelDielectric(-std::cos(r), kEta);
    RgbRepresentation rgb;
    float le = channels(rgb, flat(1.0), CurveRole::Emission, rgb.sampleWavelengths(0.5f))[0];
    EXPECT_NEAR(seen, (1.0f - fIn) * (1.0f - fOut) * le, 1e-4f * le) << degreesI;
    EXPECT_GT(stats.extensionRays, 2u);  // both branches at each face
    EXPECT_EQ(throughSlab(x0, i, stats), 0.0f) << "the unrefracted line misses " << degreesI;
    EXPECT_EQ(throughSlab(x + 2.5f * kEmitterRadius, i, stats), 0.0f) << degreesI;
    EXPECT_EQ(throughSlab(x - 2.5f * kEmitterRadius, i, stats), 0.0f) << degreesI;
  }
}

TEST(Whitted, AGlassSphereUnderAUniformSkyIsInvisibleBecauseBothBranchesKeepAllEnergy) {
  MaterialDescription glass;
  glass.type = MaterialType::Dielectric;
  glass.eta = flat(1.5);
  SceneDescription s = testing::sphereFurnace(glass, 24, 40.0f, "<glass furnace>");
  s.render.spp = 1;
  s.render.maxDepth = 16;
  s.render.integrator = "whitted";
  for (const char* name : {"rgb", "full:5"}) {  // fixed wavelengths: the sky's Y is one value
    RenderOptions o;
    o.representation = name;
    RenderResult r = render(s, o);
    double sky0 = r.film.xyz(0, 0).y;
    double rad = std::tan(std::asin(0.25)) / std::tan(glm::radians(20.0)) * 12.0;
    int n = 0;
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x)
        if (std::hypot(x + 0.5 - 12.0, y + 0.5 - 12.0) < rad - 1.5) {
          ++n;
          EXPECT_NEAR(r.film.xyz(x, y).y / sky0, 1.0, 1e-3) << name << " " << x << "," << y;
        }
    EXPECT_GT(n, 50);
  }
}

}  // namespace
}  // namespace prisme
