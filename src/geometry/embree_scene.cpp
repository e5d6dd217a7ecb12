#include "geometry/embree_scene.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/frame.h"
#include "geometry/ray_offset.h"
#include "geometry/surface_partials.h"

namespace prisme {

namespace {

const char* errorName(RTCError code) {
  static const char* const kNames[] = {"no error",          "unknown error", "invalid argument",
                                       "invalid operation", "out of memory", "unsupported CPU",
                                       "cancelled"};
  unsigned i = static_cast<unsigned>(code);
  return i < std::size(kNames) ? kNames[i] : "unknown error";
}

RTCRay toEmbreeRay(const Ray& ray) {
  const Vec3 &o = ray.origin, &d = ray.direction;
  return {o.x,      o.y,        o.z, ray.tMin, d.x, d.y, d.z, /*time*/ 0.0f, ray.tMax, /*mask*/ ~0u,
          /*id*/ 0, /*flags*/ 0};
}

// What Embree asserts on in debug builds (RTCRay::valid) and may crash on otherwise: a ray
// with a NaN or infinite origin or direction, or an empty or NaN interval.
bool traceable(const Ray& ray) {
  return isFinite(ray.origin) && isFinite(ray.direction) && ray.tMin >= 0.0f &&
         !(ray.tMax < ray.tMin) && !std::isnan(ray.tMax);
}

// A tangent for surfaces whose parameterisation gives none (degenerate uvs, poles).
Vec3 fallbackTangent(const Vec3& n) {
  return Frame(n).s;
}

}  // namespace

struct EmbreeScene::State {
  struct Shape {
    ShapeKind kind;
    std::unique_ptr<TriangleMesh> mesh;
    Sphere sphere;
    // Unit geometric normal per triangle (zero for a degenerate one), computed once: every
    // hit needs it, and the cross product and square root were a visible share of a hit.
    std::vector<Vec3> faceNormals;
  };

  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Shape> shapes;
  std::atomic<uint64_t> untraceableRays{0};
  std::mutex errorMutex;
  std::string firstError;  // recorded by the callback, thrown by check()

  ~State() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // Exceptions must not unwind through Embree's C API, so the callback only records the
  // error and the EmbreeScene method that triggered it throws afterwards.
  static void onError(void* user, RTCError code, const char* message) {
    auto* self = static_cast<State*>(user);
    std::lock_guard<std::mutex> lock(self->errorMutex);
    if (self->firstError.empty())
      self->firstError = std::string(errorName(code)) + ": " + (message ? message : "");
  }

  void check(const char* during) {
    std::string message;
    {
      std::lock_guard<std::mutex> lock(errorMutex);
      message = std::exchange(firstError, std::string());
    }
    if (!message.empty()) throw Error(std::string("Embree error in ") + during + ": " + message);
  }
};

EmbreeScene::EmbreeScene() : s_(std::make_unique<State>()) {
  s_->device = rtcNewDevice(nullptr);
  if (!s_->device)
    throw Error(std::string("cannot create the Embree device: ") +
                errorName(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(s_->device, &State::onError, s_.get());
  s_->scene = rtcNewScene(s_->device);
  // ROBUST: watertight traversal that does not lose hits on shared edges and vertices,
  // which would otherwise show up as leaks between the triangles of a mesh.
  rtcSetSceneFlags(s_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s_->scene, RTC_BUILD_QUALITY_HIGH);
  s_->check("scene creation");
}

EmbreeScene::~EmbreeScene() = default;
EmbreeScene::EmbreeScene(EmbreeScene&&) noexcept = default;
EmbreeScene& EmbreeScene::operator=(EmbreeScene&&) noexcept = default;

uint32_t EmbreeScene::addMesh(const TriangleMesh& mesh) {
  return attachMesh(std::make_unique<TriangleMesh>(mesh));
}

uint32_t EmbreeScene::addMesh(TriangleMesh&& mesh) {
  return attachMesh(std::make_unique<TriangleMesh>(std::move(mesh)));
}

uint32_t EmbreeScene::attachMesh(std::unique_ptr<TriangleMesh> mesh) {
  validateMesh(*mesh);
  if (mesh->indices.empty()) throw Error("mesh '" + mesh->name + "' has no triangles");
  RTCGeometry geom = rtcNewGeometry(s_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree gets its own copies (rtcSetNewGeometryBuffer pads the vertex buffer for its
  // 16-byte loads, which a std::vector<Vec3> does not guarantee).
  void* vertices = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                           sizeof(float) * 3, mesh->positions.size());
  void* indices = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                          sizeof(uint32_t) * 3, mesh->indices.size());
  if (vertices && indices) {
    std::memcpy(vertices, mesh->positions.data(), mesh->positions.size() * sizeof(Vec3));
    std::memcpy(indices, mesh->indices.data(), mesh->indices.size() * sizeof(glm::uvec3));
  }
  rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
  uint32_t id = attachGeometry(geom, "addMesh");
  // In double: the cross product of edges longer than ~4e9 overflows a float, and such a
  // triangle shaded as degenerate (its normal facing each ray).
  std::vector<Vec3> normals(mesh->indices.size());
  for (size_t f = 0; f < normals.size(); ++f) {
    const glm::uvec3 t = mesh->indices[f];
    const Vec3d cr = faceCross(mesh->positions[t.x], mesh->positions[t.y], mesh->positions[t.z]);
    const double len = glm::length(cr);
    normals[f] = (len > 0.0 && std::isfinite(len)) ? Vec3(cr / len) : Vec3(0.0f);
  }
  s_->shapes.push_back({ShapeKind::Mesh, std::move(mesh), {}, std::move(normals)});
  return id;
}

uint32_t EmbreeScene::attachGeometry(RTCGeometry geom, const char* during) {
  rtcCommitGeometry(geom);
  uint32_t id = static_cast<uint32_t>(s_->shapes.size());
  // Only attach a geometry Embree accepted, so that shape ids stay equal to geomIDs.
  try {
    s_->check(during);
  } catch (...) {
    rtcReleaseGeometry(geom);
    throw;
  }
  rtcAttachGeometryByID(s_->scene, geom, id);
  rtcReleaseGeometry(geom);  // the scene keeps its own reference
  s_->check(during);
  return id;
}

uint32_t EmbreeScene::addSphere(Vec3 center, float radius, const Mat3& frame) {
  if (!isFinite(center) || !(radius > 0.0f) || !std::isfinite(radius))
    throw Error("sphere needs a finite center and a positive radius (got radius " +
                std::to_string(radius) + ")");
  RTCGeometry geom = rtcNewGeometry(s_->device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT4, sizeof(float) * 4, 1));
  if (v) {
    v[0] = center.x;
    v[1] = center.y;
    v[2] = center.z;
    v[3] = radius;
  }
  uint32_t id = attachGeometry(geom, "addSphere");
  s_->shapes.push_back({ShapeKind::Sphere, nullptr, {center, radius, frame}});
  return id;
}

void EmbreeScene::commit() {
  rtcCommitScene(s_->scene);
  s_->check("commit");
}

bool EmbreeScene::intersect(const Ray& ray, Hit& hit) const {
  // Never handed to Embree: counted and reported as a miss. Integrators turn the sample that
  // traced it into a non-finite sample, which the render loop drops and counts.
  if (!traceable(ray)) {
    s_->untraceableRays.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = toEmbreeRay(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(s_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit = {rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v};
  return true;
}

void EmbreeScene::intersectPacket(const Ray* rays, int count, Hit* hits, bool* found) const {
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[kPacket];
  for (int i = 0; i < kPacket; ++i) {
    const bool live = i < count && traceable(rays[i]);
    if (i < count && !live) s_->untraceableRays.fetch_add(1, std::memory_order_relaxed);
    valid[i] = live ? -1 : 0;
    // Inactive lanes still hold a valid ray: Embree's debug checks read every lane.
    const Ray& r = live ? rays[i] : Ray{};
    rh.ray.org_x[i] = r.origin.x;
    rh.ray.org_y[i] = r.origin.y;
    rh.ray.org_z[i] = r.origin.z;
    rh.ray.tnear[i] = r.tMin;
    rh.ray.dir_x[i] = r.direction.x;
    rh.ray.dir_y[i] = r.direction.y;
    rh.ray.dir_z[i] = r.direction.z;
    rh.ray.time[i] = 0.0f;
    rh.ray.tfar[i] = live ? r.tMax : 0.0f;
    rh.ray.mask[i] = ~0u;
    rh.ray.id[i] = 0;
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect8(valid, s_->scene, &context, &rh);
  for (int i = 0; i < count; ++i) {
    found[i] = valid[i] != 0 && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (found[i])
      hits[i] = {rh.ray.tfar[i], rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i]};
  }
}

bool EmbreeScene::occluded(const Ray& ray) const {
  // A shadow ray that cannot be traced carries no light: treated as blocked.
  if (!traceable(ray)) {
    s_->untraceableRays.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toEmbreeRay(ray);
  rtcOccluded1(s_->scene, &context, &r);
  // Embree marks an occluded ray by setting tfar to -inf.
  return r.tfar < 0.0f;
}

void EmbreeScene::prefetchInteractions(const Hit* hits, const bool* found, int count) const {
  // Two rounds: the index triples first, for every hit; then the corners they name, whose
  // addresses need the triples (by then in flight together, so waiting for the first one
  // is waiting for all).
  const auto meshOf = [&](int i) -> const State::Shape* {
    if (!found[i]) return nullptr;
    const State::Shape& shape = s_->shapes[hits[i].shapeId];
    return shape.kind == ShapeKind::Mesh ? &shape : nullptr;
  };
  for (int i = 0; i < count; ++i)
    if (const State::Shape* shape = meshOf(i)) {
      __builtin_prefetch(&shape->mesh->indices[hits[i].primId]);
      __builtin_prefetch(&shape->faceNormals[hits[i].primId]);
    }
  for (int i = 0; i < count; ++i)
    if (const State::Shape* shape = meshOf(i)) {
      const TriangleMesh& m = *shape->mesh;
      const glm::uvec3 tri = m.indices[hits[i].primId];
      for (uint32_t v : {tri.x, tri.y, tri.z}) {
        __builtin_prefetch(&m.positions[v]);
        if (!m.normals.empty()) __builtin_prefetch(&m.normals[v]);
      }
    }
}

SurfaceInteraction EmbreeScene::interaction(const Ray& ray, const Hit& hit,
                                            bool withTangents) const {
  const State::Shape& shape = s_->shapes[hit.shapeId];
  if (shape.kind == ShapeKind::Mesh)
    return meshInteraction(*shape.mesh, shape.faceNormals[hit.primId], ray, hit, withTangents);

  SurfaceInteraction si;
  const Sphere& s = shape.sphere;
  Vec3 n = glm::normalize(ray.origin + hit.t * ray.direction - s.center);
  // Re-projecting onto the sphere removes the error of origin + t * dir, which grows
  // with the distance travelled; what is left is a few ULPs that ray offsetting covers.
  si.p = s.center + s.radius * n;
  si.pError = sphereErrorBound(s.center, s.radius);
  si.ng = si.ns = n;
  // uv and their partials are measured in the sphere's own frame: a rotated globe turns.
  const bool rotated = s.frame != Mat3(1.0f);
  const Vec3 nl = rotated ? glm::transpose(s.frame) * n : n;
  float phi = std::atan2(nl.z, nl.x);
  if (phi < 0.0f) phi += 2.0f * kPi;
  // pbrt-v4's sphere parameterisation with +Y as the pole: u = φ / 2π, v = 1 - θ / π, so v = 0
  // at the bottom (-Y) like an image's bottom row.
  si.uv = Vec2(phi * kInv2Pi, 1.0f - std::acos(std::clamp(nl.y, -1.0f, 1.0f)) * kInvPi);
  SurfacePartials sp = spherePartials(nl, s.radius, withTangents);
  si.dpdu = sp.dpdu == Vec3(0.0f) ? fallbackTangent(nl) : sp.dpdu;
  si.dpdv = sp.dpdv;
  if (rotated) {
    si.dpdu = s.frame * si.dpdu;
    si.dpdv = s.frame * si.dpdv;
  }
  si.t = hit.t;
  si.shapeId = hit.shapeId;
  si.primId = 0;
  si.frontFace = glm::dot(ray.direction, si.ng) < 0.0f;
  return si;
}

SurfaceInteraction EmbreeScene::meshInteraction(const TriangleMesh& m, const Vec3& faceNormal,
                                                const Ray& ray, const Hit& hit,
                                                bool withTangents) const {
  SurfaceInteraction si;
  const glm::uvec3 tri = m.indices[hit.primId];
  const float b1 = hit.u, b2 = hit.v, b0 = 1.0f - b1 - b2;
  const Vec3 &p0 = m.positions[tri.x], &p1 = m.positions[tri.y], &p2 = m.positions[tri.z];
  // Interpolating the vertices keeps the point on the triangle's plane to within a few
  // ULPs of the vertex coordinates, however far the ray travelled.
  si.p = b0 * p0 + b1 * p1 + b2 * p2;
  si.pError = triangleErrorBound(p0, p1, p2);
  // A degenerate triangle has no plane (a zero normal); facing the ray is the least
  // surprising answer.
  si.ng = faceNormal.x != 0.0f || faceNormal.y != 0.0f || faceNormal.z != 0.0f ? faceNormal
                                                                               : -ray.direction;
  si.frontFace = glm::dot(ray.direction, si.ng) < 0.0f;

  si.ns = si.ng;
  si.barycentric = Vec3(b0, b1, b2);
  si.shading = m.shading;
  // Gouraud gets the Phong normal too: integrators that shade per hit (path tracing) have
  // no vertex-lighting step, and the scene loader warns that they treat it as Phong.
  if (m.shading != ShadingMode::Flat && !m.normals.empty()) {
    Vec3 n = b0 * m.normals[tri.x] + b1 * m.normals[tri.y] + b2 * m.normals[tri.z];
    float nl = glm::length(n);
    if (nl > 0.0f && std::isfinite(nl)) {
      n /= nl;
      si.ns = glm::dot(n, si.ng) < 0.0f ? -n : n;
    }
    if (m.shading == ShadingMode::Gouraud)
      si.vertices =
          TriangleVertices{{p0, p1, p2}, {m.normals[tri.x], m.normals[tri.y], m.normals[tri.z]}};
  }

  si.t = hit.t;
  si.shapeId = hit.shapeId;
  si.primId = hit.primId;
  si.uv = Vec2(b1, b2);
  if (!withTangents) {
    si.dpdu = fallbackTangent(si.ng);
    return si;
  }
  if (m.uvs.empty()) {
    // No parameterisation (uv = barycentrics): each triangle's own dp/du would turn an
    // anisotropic highlight at every edge. The tangents are instead a frame of the shading
    // normal, the same wherever the normal is (Mitsuba 3 does the same for meshes without
    // uvs), so a flat mesh shades as one surface and a smooth one without seams.
    Frame frame(si.ns);
    si.dpdu = frame.s;
    si.dpdv = frame.t;
    return si;
  }
  Vec3 dp1 = p1 - p0, dp2 = p2 - p0;
  const Vec2 &t0 = m.uvs[tri.x], &t1 = m.uvs[tri.y], &t2 = m.uvs[tri.z];
  si.uv = b0 * t0 + b1 * t1 + b2 * t2;
  const Vec2 duv1 = t1 - t0, duv2 = t2 - t0;
  SurfacePartials sp = trianglePartials(dp1, dp2, duv1, duv2, faceNormal != Vec3(0.0f));
  si.dpdu = sp.dpdu == Vec3(0.0f) ? fallbackTangent(si.ng) : sp.dpdu;
  si.dpdv = sp.dpdv;
  return si;
}

uint64_t EmbreeScene::untraceableRays() const {
  return s_->untraceableRays.load(std::memory_order_relaxed);
}

RTCScene EmbreeScene::handle() const {
  return s_->scene;
}
RTCDevice EmbreeScene::device() const {
  return s_->device;
}
size_t EmbreeScene::shapeCount() const {
  return s_->shapes.size();
}

Bounds3 EmbreeScene::bounds() const {
  Bounds3 b;
  if (s_->shapes.empty()) return b;
  RTCBounds rb;
  rtcGetSceneBounds(s_->scene, &rb);
  b.lower = Vec3(rb.lower_x, rb.lower_y, rb.lower_z);
  b.upper = Vec3(rb.upper_x, rb.upper_y, rb.upper_z);
  return b;
}

ShapeKind EmbreeScene::kind(uint32_t shapeId) const {
  return s_->shapes.at(shapeId).kind;
}

const TriangleMesh* EmbreeScene::mesh(uint32_t shapeId) const {
  if (shapeId >= s_->shapes.size()) return nullptr;
  return s_->shapes[shapeId].mesh.get();
}

const Sphere* EmbreeScene::sphere(uint32_t shapeId) const {
  if (shapeId >= s_->shapes.size() || s_->shapes[shapeId].kind != ShapeKind::Sphere) return nullptr;
  return &s_->shapes[shapeId].sphere;
}

}  // namespace prisme
