#include "integrators/scene_geometry.h"

namespace prisme {

SceneGeometry::SceneGeometry(const SceneDescription& scene) {
  emitterSamplers.resize(scene.shapes.size());
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const ShapeDescription& s = scene.shapes[i];
    uint32_t id = s.kind == ShapeDescription::Kind::Sphere
                      ? embree.addSphere(s.center, s.radius, s.sphereFrame)
                      : embree.addMesh(s.mesh);
    if (id != i) throw Error("internal: Embree shape ids out of step with the scene");
    if (s.kind == ShapeDescription::Kind::Mesh) {
      const MeshReport& r = s.mesh.report;
      meshReport.degenerateTriangles += r.degenerateTriangles;
      meshReport.replacedNormals += r.replacedNormals;
      meshReport.cancelledNormals += r.cancelledNormals;
      meshReport.isolatedVertices += r.isolatedVertices;
    }
    if (s.emission) {
      if (s.kind == ShapeDescription::Kind::Sphere)
        emitterSamplers[i] = std::make_shared<ShapeSampler>(s.center, s.radius);
      else
        emitterSamplers[i] = std::make_shared<ShapeSampler>(*embree.mesh(id));
    }
  }
  embree.commit();
  Bounds3 b = embree.bounds();
  if (!b.empty()) {
    center = (b.lower + b.upper) * 0.5f;
    radius = std::max(glm::length(b.upper - center), 1e-6f);
  }
}

}  // namespace prisme
