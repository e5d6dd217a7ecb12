#include "geometry/shape_sampler.h"

#include <algorithm>

#include "core/error.h"
#include "core/frame.h"
#include "core/warp.h"
#include "geometry/ray_offset.h"

namespace prisme {
namespace {

// Two triangles that share an edge and whose two other corners sum to the shared edge's
// ends form a parallelogram (the caller checks that they turn the same way). On success, origin is
// t0's corner off the shared edge and e1, e2 lead from it to the shared corners in t0's winding
// order, so cross(e1, e2) is t0's normal and origin + e1 + e2 is t1's far corner.
bool asParallelogram(const TriangleMesh& mesh, uint32_t t0, uint32_t t1, Vec3& origin, Vec3& e1,
                     Vec3& e2) {
  const glm::uvec3 a = mesh.indices[t0], b = mesh.indices[t1];
  const auto contains = [](const glm::uvec3& t, uint32_t v) {
    return t.x == v || t.y == v || t.z == v;
  };
  // t0's corners in its winding order, rotated so that the one not shared comes first.
  uint32_t c[3] = {a.x, a.y, a.z};
  int lone = -1, shared = 0;
  for (int i = 0; i < 3; ++i) {
    if (contains(b, c[i]))
      ++shared;
    else
      lone = i;
  }
  if (shared != 2 || lone < 0) return false;
  const uint32_t o = c[lone], s1 = c[(lone + 1) % 3], s2 = c[(lone + 2) % 3];
  uint32_t far = b.x;
  for (uint32_t v : {b.x, b.y, b.z})
    if (v != s1 && v != s2) far = v;
  const Vec3 &po = mesh.positions[o], &p1 = mesh.positions[s1], &p2 = mesh.positions[s2],
             &pf = mesh.positions[far];
  // The far corner must be o + (s1 - o) + (s2 - o) to within rounding of the coordinates,
  // so that every sampled point lies on the mesh to a few ULPs.
  const float scale = std::max({glm::length(po), glm::length(p1), glm::length(p2), glm::length(pf),
                                glm::length(p1 - po), glm::length(p2 - po)});
  if (glm::length(pf - (p1 + p2 - po)) > 1e-6f * scale) return false;
  origin = po;
  e1 = p1 - po;
  e2 = p2 - po;
  return true;
}

}  // namespace

ShapeSampler::ShapeSampler(const TriangleMesh& mesh) : mesh_(&mesh) {
  validateMesh(mesh);
  double total = 0.0;
  for (size_t f = 0; f < mesh.indices.size(); ++f) {
    const glm::uvec3& t = mesh.indices[f];
    const Vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    // Degenerate triangles have no usable normal; leaving them out of the CDF (rather
    // than giving them a zero-width bin) means rounding can never select one.
    if (isDegenerateTriangle(a, b, c)) continue;
    total += 0.5 * glm::length(glm::cross(Vec3d(b - a), Vec3d(c - a)));
    triangles_.push_back(static_cast<uint32_t>(f));
    cdf_.push_back(total);
    // faceCross is in double: for edges longer than ~4e9 a float product's length overflows,
    // and the light would emit nowhere.
    normals_.push_back(Vec3(glm::normalize(faceCross(a, b, c))));
  }
  if (!(total > 0.0)) throw Error("emitting mesh '" + mesh.name + "' has no area to sample");
  area_ = static_cast<float>(total);
  // Both triangles must turn the same way (equal normals), else their sides of emission
  // differ and one normal cannot stand for both.
  if (triangles_.size() == 2 && glm::dot(normals_[0], normals_[1]) > 1.0f - 1e-6f)
    parallelogram_ = asParallelogram(mesh, triangles_[0], triangles_[1], origin_, edge1_, edge2_);
  // The corners, and the far one, bound what the sum origin + u e1 + v e2 is computed from.
  if (parallelogram_)
    error_ = glm::max(triangleErrorBound(origin_, origin_ + edge1_, origin_ + edge2_),
                      pointErrorBound(glm::abs(origin_ + edge1_ + edge2_)));
}

ShapeSampler::ShapeSampler(Vec3 center, float radius) : center_(center), radius_(radius) {
  if (!(radius > 0.0f) || !std::isfinite(radius) || !isFinite(center))
    throw Error("emitting sphere needs a finite center and a positive radius");
  area_ = 4.0f * kPi * radius * radius;
  error_ = sphereErrorBound(center, radius);
}

ShapeSample ShapeSampler::sample(Vec2 u, float uComponent) const {
  ShapeSample s;
  s.pdfArea = pdfArea();
  if (isSphere()) {
    s.n = warp::squareToUniformSphere(u);
    s.p = center_ + radius_ * s.n;
    s.pError = error_;
    return s;
  }
  if (parallelogram_) {
    s.p = origin_ + u.x * edge1_ + u.y * edge2_;
    s.pError = error_;
    const bool first = u.x + u.y <= 1.0f;
    s.primId = triangles_[first ? 0 : 1];
    s.n = normals_[0];
    return s;
  }
  double target = static_cast<double>(uComponent) * cdf_.back();
  // Most emitters are a quad: two triangles need no search.
  size_t i =
      cdf_.size() <= 2
          ? (target < cdf_[0] ? 0 : 1)
          : static_cast<size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin());
  i = std::min(i, cdf_.size() - 1);  // uComponent == 1 or rounding at the top end
  s.primId = triangles_[i];
  const glm::uvec3& t = mesh_->indices[s.primId];
  const Vec3 &a = mesh_->positions[t.x], &b = mesh_->positions[t.y], &c = mesh_->positions[t.z];
  Vec2 bary = warp::squareToUniformTriangle(u);
  s.p = bary.x * a + bary.y * b + (1.0f - bary.x - bary.y) * c;
  s.pError = triangleErrorBound(a, b, c);
  s.n = normals_[i];  // precomputed: the same expression, once per triangle
  return s;
}

namespace {
struct Cone {
  float sin2Max, oneMinusCosMax;
};
// Cone sampling applies only to points clearly outside the sphere. A point on the sphere
// itself (a hit on an emitting sphere, whose distance to the centre rounds to either side
// of the radius) sees the whole inner hemisphere, not a cone around the outward axis:
// there, and inside, area sampling is used, and sample() and pdf agree because both ask
// this one test. The margin costs nothing in accuracy: area sampling is unbiased
// everywhere, only noisier than the cone for a distant sphere.
constexpr float kConeMaxSin2 = 0.99f;

// 1 - cos(thetaMax) computed as sin^2 / (1 + cos): the direct form cancels to 0 for a
// small or distant sphere and would make the pdf infinite.
bool coneOf(const Vec3& ref, const Vec3& center, float radius, Cone& cone) {
  Vec3 d = ref - center;
  float dist2 = glm::dot(d, d);
  if (!(dist2 * kConeMaxSin2 > radius * radius)) return false;
  cone.sin2Max = radius * radius / dist2;
  float cosMax = safeSqrt(1.0f - cone.sin2Max);
  cone.oneMinusCosMax = cone.sin2Max / (1.0f + cosMax);
  return cone.oneMinusCosMax > 0.0f;
}
}  // namespace

bool ShapeSampler::sampleSphereCone(const Vec3& ref, Vec2 u, ConeSample& out) const {
  Cone cone;
  if (!isSphere() || !coneOf(ref, center_, radius_, cone)) return false;
  const Vec3 axis = glm::normalize(ref - center_);
  float x = u.x * cone.oneMinusCosMax;  // 1 - cos(theta), kept small without cancellation
  float cosTheta = 1.0f - x;
  float sin2Theta = x * (2.0f - x);
  // Angle alpha at the centre between the axis and the hit point: by the law of sines in
  // the triangle (ref, centre, p), taking the near intersection of the sampled ray.
  float ratio = std::min(1.0f, sin2Theta / cone.sin2Max);
  float cosAlpha = sin2Theta / std::sqrt(cone.sin2Max) + cosTheta * safeSqrt(1.0f - ratio);
  cosAlpha = std::clamp(cosAlpha, -1.0f, 1.0f);
  float sinAlpha = safeSqrt(1.0f - cosAlpha * cosAlpha);
  float phi = 2.0f * kPi * u.y;
  Frame frame(axis);
  out.n = glm::normalize(
      frame.toWorld(Vec3(sinAlpha * std::cos(phi), sinAlpha * std::sin(phi), cosAlpha)));
  out.p = center_ + radius_ * out.n;
  out.pError = error_;
  Vec3 w = out.p - ref;
  out.distance = glm::length(w);
  out.wi = w / out.distance;
  out.pdfSolidAngle = 1.0f / (2.0f * kPi * cone.oneMinusCosMax);
  return true;
}

float ShapeSampler::sphereConePdf(const Vec3& ref) const {
  Cone cone;
  if (!isSphere() || !coneOf(ref, center_, radius_, cone)) return 0.0f;
  return 1.0f / (2.0f * kPi * cone.oneMinusCosMax);
}

}  // namespace prisme
