#pragma once
// The representation-free half of a renderable scene: the Embree BVH, built once and
// shared by every representation a `compare` run renders.
#include <memory>
#include <vector>

#include "geometry/embree_scene.h"
#include "geometry/shape_sampler.h"
#include "scene/scene_description.h"

namespace prisme {

struct SceneGeometry {
  EmbreeScene embree;
  std::vector<std::shared_ptr<const ShapeSampler>> emitterSamplers;  // per shape; null if not
  Vec3 center{0.0f};
  float radius = 1.0f;    // bounding sphere, for directional and environment lights
  MeshReport meshReport;  // summed over all meshes

  explicit SceneGeometry(const SceneDescription& scene);
};

}  // namespace prisme
