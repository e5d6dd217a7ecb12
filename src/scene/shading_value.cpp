#include "scene/shading_value.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/suggest.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

const json::Value* readShading(json::ObjectReader& r, ShadingMode& mode) {
  const json::Value* v = r.optional("shading");
  if (!v) return nullptr;
  std::string name = r.string("shading", "");
  if (name == "flat")
    mode = ShadingMode::Flat;
  else if (name == "gouraud")
    mode = ShadingMode::Gouraud;
  else if (name == "phong")
    mode = ShadingMode::Phong;
  else
    throw v->error("unknown shading '" + name + "'; expected \"flat\", \"gouraud\" or \"phong\"" +
                   didYouMean(name, {"flat", "gouraud", "phong"}));
  return v;
}

}  // namespace

SphereTessellation parseTessellation(const json::Value& value) {
  SphereTessellation t;
  if (value.isNumber()) {
    double n = value.asNumber();
    if (n != std::floor(n) || n < kMinSphereSegments || n > kMaxSphereTessellation)
      throw value.error("tessellation must be a whole number of segments from " +
                        std::to_string(kMinSphereSegments) + " to " +
                        std::to_string(kMaxSphereTessellation) + ", or {\"rings\": R, " +
                        "\"segments\": S}");
    t.segments = static_cast<int>(n);
    t.rings = std::max(kMinSphereRings, t.segments / 2);
    return t;
  }
  if (!value.isObject())
    throw value.error(
        "expected a number of segments or {\"rings\": R, \"segments\": S} for 'tessellation'");
  json::ObjectReader r(value, "tessellation");
  r.required("rings");
  r.required("segments");
  t.rings = r.integer("rings", 0, kMinSphereRings, kMaxSphereTessellation);
  t.segments = r.integer("segments", 0, kMinSphereSegments, kMaxSphereTessellation);
  r.finish();
  long long triangles = 2LL * t.segments * (t.rings - 1);
  if (triangles > kMaxSphereTriangles)
    throw value.error("a tessellation of " + std::to_string(t.rings) + " rings and " +
                      std::to_string(t.segments) + " segments has " + std::to_string(triangles) +
                      " triangles, more than the " + std::to_string(kMaxSphereTriangles) +
                      " allowed");
  return t;
}

void applyShading(json::ObjectReader& r, TriangleMesh& mesh, NormalSource source) {
  const json::Value* shadingValue = readShading(r, mesh.shading);
  const json::Value* normalsValue = r.optional("vertex_normals");
  if (normalsValue) {
    std::string name = r.string("vertex_normals", "");
    // A name no shape knows is the first thing to say, whatever the shading.
    if (name == "analytic" && source != NormalSource::Analytic)
      throw normalsValue->error(
          "vertex_normals 'analytic': only a tessellated sphere knows analytic normals; this "
          "shape takes \"angle_weighted\" or \"mean\"");
    if (mesh.shading == ShadingMode::Flat)
      throw normalsValue->error(
          "'vertex_normals' has no effect with flat shading; use \"shading\": \"gouraud\" or "
          "\"phong\"");
    if (source == NormalSource::Given)
      throw normalsValue->error(
          "'vertex_normals' contradicts the 'normals' given for this shape; drop one of them");
    if (name == "angle_weighted") {
      mesh.report = computeVertexNormals(mesh, VertexNormalWeighting::AngleWeighted);
    } else if (name == "mean") {
      mesh.report = computeVertexNormals(mesh, VertexNormalWeighting::Mean);
    } else if (name == "analytic" && source == NormalSource::Analytic) {
      // Already there: the generator wrote the exact normals.
    } else {
      std::vector<std::string> known = {"angle_weighted", "mean"};
      if (source == NormalSource::Analytic) known.insert(known.begin(), "analytic");
      throw normalsValue->error(
          "unknown vertex_normals '" + name + "'; expected " +
          (source == NormalSource::Analytic ? "\"analytic\", " : std::string()) +
          "\"angle_weighted\" or \"mean\"" + didYouMean(name, known));
    }
    return;
  }
  if (shadingValue && mesh.shading != ShadingMode::Flat && mesh.normals.empty())
    mesh.report = computeAngleWeightedNormals(mesh);
}

}  // namespace prisme
