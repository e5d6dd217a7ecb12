#pragma once
// The scene's geometry in an Embree 3 BVH: triangle meshes and Embree's own analytic
// spheres (RTC_GEOMETRY_TYPE_SPHERE_POINT). Once commit()ed, intersect(), occluded() and
// interaction() are const and safe to call from any number of threads at once.
#include <embree3/rtcore.h>

#include <cstdint>
#include <limits>
#include <memory>

#include "core/ray.h"
#include "geometry/interaction.h"
#include "geometry/triangle_mesh.h"

namespace prisme {

inline constexpr uint32_t kInvalidShapeId = RTC_INVALID_GEOMETRY_ID;

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  uint32_t shapeId = kInvalidShapeId, primId = kInvalidShapeId;
  float u = 0.0f, v = 0.0f;  // Embree's barycentrics: p = (1-u-v) p0 + u p1 + v p2
};

struct Sphere {
  Vec3 center{0.0f};
  float radius = 1.0f;
  // World from local: the orthonormal frame (a mirror allowed) in which the sphere's pole is
  // +y and its uv are measured; the identity unless the sphere was rotated.
  Mat3 frame{1.0f};
};

struct Bounds3 {
  Vec3 lower{std::numeric_limits<float>::infinity()};
  Vec3 upper{-std::numeric_limits<float>::infinity()};
  bool empty() const { return !(lower.x <= upper.x); }
  Vec3 extent() const { return empty() ? Vec3(0.0f) : upper - lower; }
};

enum class ShapeKind { Mesh, Sphere };

class EmbreeScene {
 public:
  // Creates the device; Embree errors from now on are raised as prisme::Error by the
  // EmbreeScene call during which they occur.
  EmbreeScene();
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  EmbreeScene(EmbreeScene&&) noexcept;
  EmbreeScene& operator=(EmbreeScene&&) noexcept;

  // Each returns the shape id, equal to the Embree geomID (0, 1, 2, ... in call order).
  // The mesh is validated (throws prisme::Error) and copied, or moved in.
  uint32_t addMesh(const TriangleMesh& mesh);
  uint32_t addMesh(TriangleMesh&& mesh);
  uint32_t addSphere(Vec3 center, float radius, const Mat3& frame = Mat3(1.0f));

  // Builds the BVH (robust traversal, high build quality). Call again after adding shapes.
  void commit();

  // A ray with a non-finite origin or direction (or a NaN interval) is not given to Embree,
  // which would abort on it: intersect() reports a miss, occluded() a blocked ray, and both
  // count it (untraceableRays).
  bool intersect(const Ray& ray, Hit& hit) const;  // closest hit in [tMin, tMax]
  bool occluded(const Ray& ray) const;             // any hit in [tMin, tMax]
  // Closest hits of up to kPacket rays in one Embree packet query (rtcIntersect8): for
  // coherent rays, such as the camera rays of neighbouring pixels, it traverses the BVH once
  // for all of them. found[i] and hits[i] as intersect() would give for rays[i] (the
  // packet kernel's barycentrics and distance may differ from the single-ray kernel's in the
  // last bits); untraceable rays are left out of the packet, reported as misses and counted.
  static constexpr int kPacket = 8;
  void intersectPacket(const Ray* rays, int count, Hit* hits, bool* found) const;
  // Starts fetching what interaction() reads for these hits (a triangle's indices, corners,
  // vertex normals and face normal) without waiting for it. On a large mesh each of those is
  // a cache miss; issued for a whole packet at once, the packet's misses overlap instead of
  // following one another. Changes no result.
  void prefetchInteractions(const Hit* hits, const bool* found, int count) const;
  uint64_t untraceableRays() const;  // so far, over all threads
  // withTangents = false skips the uv, dpdu and dpdv computation of meshes (dpdu is then an
  // arbitrary tangent, dpdv zero) and a sphere's dpdv: for isotropic, untextured shading,
  // which is most hits.
  SurfaceInteraction interaction(const Ray& ray, const Hit& hit, bool withTangents = true) const;

  RTCScene handle() const;  // for benchmarks that call rtcIntersect1 themselves
  RTCDevice device() const;
  Bounds3 bounds() const;  // of the committed scene
  size_t shapeCount() const;
  ShapeKind kind(uint32_t shapeId) const;
  const TriangleMesh* mesh(uint32_t shapeId) const;  // nullptr for spheres / bad ids
  const Sphere* sphere(uint32_t shapeId) const;      // nullptr for meshes / bad ids

 private:
  struct State;
  uint32_t attachMesh(std::unique_ptr<TriangleMesh> mesh);
  uint32_t attachGeometry(RTCGeometry geom, const char* during);
  SurfaceInteraction meshInteraction(const TriangleMesh& m, const Vec3& faceNormal, const Ray& ray,
                                     const Hit& hit, bool withTangents) const;
  std::unique_ptr<State> s_;
};

}  // namespace prisme
