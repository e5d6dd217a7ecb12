// An emissive tessellated sphere radiates over the area of its triangles: a Lambert plane
// under it receives, at each point, L times the projected solid angle of the sphere's
// front-facing triangles (Lambert's polygon formula, E = L/2 sum over edges of the edge's
// angle times n . the edge plane's unit normal), not that of the round sphere (pi L
// (r/d)^2 cos psi). Whole render through the path tracer, against that closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "geometry/shapes.h"
#include "integrators/render.h"
#include "sample_stats.h"

namespace prisme {
namespace {

constexpr double kKd = 0.5, kRadiance = 2.0;
const Vec3d kCenter(0.0, 2.5, 0.0);

// Irradiance at p (normal +y) from the front-facing triangles of `sphere`, all above p's
// horizon; a convex mesh's front faces do not overlap as seen from p.
double polygonIrradiance(const TriangleMesh& sphere, const Vec3d& p) {
  double sum = 0.0;
  for (const glm::uvec3& t : sphere.indices) {
    Vec3d v[3] = {Vec3d(sphere.positions[t.x]) - p, Vec3d(sphere.positions[t.y]) - p,
                  Vec3d(sphere.positions[t.z]) - p};
    Vec3d ng = glm::cross(v[1] - v[0], v[2] - v[0]);
    if (glm::dot(ng, -v[0]) <= 0.0) continue;  // faces away from p
    double tri = 0.0;
    for (int i = 0; i < 3; ++i) {
      Vec3d a = glm::normalize(v[i]), b = glm::normalize(v[(i + 1) % 3]);
      Vec3d c = glm::cross(a, b);
      double angle = std::atan2(glm::length(c), glm::dot(a, b));
      tri += angle * glm::normalize(c).y;
    }
    sum += std::abs(tri) / 2.0;
  }
  return kRadiance * sum;
}

TEST(TessellatedEmitter, LambertPlaneReceivesThePolygonsIrradianceNotTheRoundSpheres) {
  SceneDescription s;
  s.file = "<tessellated emitter>";
  s.camera.position = Vec3(0, 1.0f, -5);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 30.0f;
  s.camera.width = s.camera.height = 24;
  MaterialDescription white;
  white.name = "white";
  white.kd = std::make_shared<ConstantCurve>(kKd);
  s.materials = {white};
  ShapeDescription plane;
  plane.mesh = makeQuad(Vec3(-50, 0, -50), Vec3(-50, 0, 50), Vec3(50, 0, 50), Vec3(50, 0, -50));
  plane.material = 0;
  s.shapes.push_back(plane);
  ShapeDescription light;
  light.mesh = makeUvSphere(Vec3(kCenter), 1.0f, 4, 8);
  light.emission = EmissionDescription{std::make_shared<ConstantCurve>(kRadiance), false};
  s.shapes.push_back(light);
  s.render.spp = 256;
  s.render.representation = "rgb";
  s.render.maxDepth = 3;

  RenderOptions o;
  RenderResult r = render(s, o);
  EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
  // Pixel centres that see the plane well below the sphere's image.
  const Vec3d origin(s.camera.position);
  const Vec3d forward = glm::normalize(Vec3d(s.camera.lookAt) - origin);
  const Vec3d right = glm::normalize(glm::cross(forward, Vec3d(0, 1, 0)));
  const Vec3d up = glm::cross(right, forward);
  const double tanHalf = std::tan(glm::radians(15.0));
  std::vector<double> ratios;
  double roundOverPolygon = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      // The irradiance varies slowly across a pixel here; its centre stands for it.
      double sx = (2.0 * (x + 0.5) / 24 - 1.0) * tanHalf,
             sy = (1.0 - 2.0 * (y + 0.5) / 24) * tanHalf;
      Vec3d d = glm::normalize(forward + sx * right + sy * up);
      if (d.y > -0.15) continue;
      Vec3d p = origin + d * (-origin.y / d.y);
      double exact = kKd / kPi * polygonIrradiance(light.mesh, p);
      ratios.push_back(r.film.xyz(x, y).y / exact);
      Vec3d toCenter = kCenter - p;
      double d2 = glm::dot(toCenter, toCenter);
      double round = kKd / kPi * kRadiance * kPi / d2 * toCenter.y / std::sqrt(d2);
      roundOverPolygon += round / exact;
    }
  ASSERT_GT(ratios.size(), 100u);
  roundOverPolygon /= static_cast<double>(ratios.size());
  testing::MeanAndError m = testing::meanAndError(ratios);
  RecordProperty("rendered_over_polygon", std::to_string(m.mean));
  RecordProperty("round_over_polygon", std::to_string(roundOverPolygon));
  EXPECT_NEAR(m.mean, 1.0, 5.0 * m.stderror + 5e-3) << "stderror " << m.stderror;
  // The test can tell the polygon from the round sphere: they differ by far more.
  EXPECT_GT(roundOverPolygon - 1.0, 2.0 * (5.0 * m.stderror + 5e-3));
}

}  // namespace
}  // namespace prisme
