#pragma once
// Points on emitting shapes for next-event estimation: uniform by area over a mesh or a
// sphere, and, for a sphere seen from outside, uniform over the solid angle it subtends
// (much less variance than area sampling when the sphere is small or far away).
// A mesh that is one parallelogram (a rectangular quad light, the commonest area light) is
// sampled as a whole, p = o + u.x e1 + u.y e2, as Mitsuba's rectangle is: no triangle to
// choose, so no component number, and the sampler's 2D stratification covers the whole
// light rather than each triangle separately.
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "geometry/triangle_mesh.h"

namespace prisme {

struct ShapeSample {
  Vec3 p{0.0f};
  Vec3 pError{0.0f};  // bound on p's error per coordinate (geometry/ray_offset.h)
  Vec3 n{0.0f};       // geometric normal at p (winding-based for meshes, outward for spheres)
  float pdfArea = 0.0f;
  uint32_t primId = 0;  // triangle of the mesh; 0 for spheres
};

struct ConeSample {
  Vec3 p{0.0f};        // point on the visible cap of the sphere
  Vec3 pError{0.0f};   // bound on p's error per coordinate (geometry/ray_offset.h)
  Vec3 n{0.0f};        // outward normal at p
  Vec3 wi{0.0f};       // unit direction from the reference point to p
  float distance = 0;  // from the reference point to p
  float pdfSolidAngle = 0.0f;
};

class ShapeSampler {
 public:
  // Keeps a reference: the mesh must outlive the sampler (EmbreeScene::mesh() pointers
  // do). Degenerate triangles are never sampled. Throws prisme::Error if the mesh has no
  // area at all, since an emitter without area cannot be sampled.
  explicit ShapeSampler(const TriangleMesh& mesh);
  ShapeSampler(Vec3 center, float radius);

  // u picks the point within a triangle (or on the sphere), uComponent the triangle.
  ShapeSample sample(Vec2 u, float uComponent) const;
  float area() const { return area_; }
  float pdfArea() const { return 1.0f / area_; }
  bool isSphere() const { return mesh_ == nullptr; }
  // Whether sample() reads its uComponent (a mesh of more than one sampled triangle that is
  // not one parallelogram).
  bool usesComponent() const { return !isSphere() && !parallelogram_ && cdf_.size() > 1; }
  // Whether the mesh is sampled as one parallelogram.
  bool isParallelogram() const { return parallelogram_; }

  // Uniform direction inside the cone of the sphere as seen from ref, and the point it
  // hits. Returns false for meshes and when ref is inside, on or very near the sphere
  // (where the cone degenerates into a hemisphere): use sample() then.
  bool sampleSphereCone(const Vec3& ref, Vec2 u, ConeSample& out) const;
  // Solid-angle pdf of sampleSphereCone, the same for every direction that hits the
  // sphere (and 0 for the others); 0 when cone sampling does not apply.
  float sphereConePdf(const Vec3& ref) const;

 private:
  const TriangleMesh* mesh_ = nullptr;
  std::vector<uint32_t> triangles_;  // non-degenerate triangles, in CDF order
  std::vector<double> cdf_;          // inclusive cumulative area
  std::vector<Vec3> normals_;        // unit normal of each triangle, in CDF order
  // A parallelogram: p = origin_ + u.x edge1_ + u.y edge2_; points with u.x + u.y <= 1 lie
  // in triangles_[0], the others in triangles_[1].
  bool parallelogram_ = false;
  Vec3 origin_{0.0f}, edge1_{0.0f}, edge2_{0.0f};
  Vec3 error_{0.0f};  // the error bound of a sampled point, for a sphere or parallelogram
  Vec3 center_{0.0f};
  float radius_ = 0.0f;
  float area_ = 0.0f;
};

}  // namespace prisme
