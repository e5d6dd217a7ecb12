#include "scene/shape_value.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>

#include "core/format.h"
#include "core/suggest.h"
#include "geometry/shapes.h"
#include "scene/json_reader.h"
#include "scene/mesh_shape_value.h"
#include "scene/shading_value.h"
#include "scene/spectrum_value.h"
#include "scene/transform_value.h"

namespace prisme {
namespace {

std::vector<Vec3> parseVec3List(const json::Value& list, const std::string& what) {
  if (!list.isArray() || list.size() == 0)
    throw list.error("expected a non-empty array of [x, y, z] points for " + what);
  std::vector<Vec3> points;
  points.reserve(list.size());
  for (size_t i = 0; i < list.size(); ++i)
    points.push_back(json::pointValue(list[i], what + "[" + std::to_string(i) + "]"));
  return points;
}

TriangleMesh parseQuad(json::ObjectReader& r) {
  const json::Value& v = r.required("vertices");
  if (!v.isArray() || v.size() != 4)
    throw v.error("a quad needs exactly 4 vertices, counter-clockwise seen from its front");
  std::vector<Vec3> p = parseVec3List(v, "vertices");
  TriangleMesh mesh = makeQuad(p[0], p[1], p[2], p[3]);
  // A zero-area quad would be an invisible material and an emitter that cannot be sampled.
  if (mesh.report.degenerateTriangles == mesh.triangleCount())
    throw v.error("the quad has zero area (its vertices are collinear or coincide)");
  // Split along 0-2, a bow tie ([-1,-1], [-1,1], [1,-1], [1,1]) or a dart makes two triangles
  // facing opposite ways: half of it would be seen from the back, and the shape is not the
  // quad meant. Computed in double: the corners may lie far from the origin.
  const glm::dvec3 a(p[0]), b(p[1]), c(p[2]), d(p[3]);
  if (glm::dot(glm::cross(b - a, c - a), glm::cross(c - a, d - a)) < 0.0)
    throw v.error(
        "the quad's triangles (vertices 0, 1, 2 and 0, 2, 3) face opposite ways: its "
        "edges cross (a bow tie) or it is not convex; list the vertices in order around "
        "a convex quad");
  return mesh;
}

// Texture coordinates, one [u, v] per position (v = 0 the bottom row of an image, as in
// OBJ and pbrt-v4).
std::vector<Vec2> parseUvList(const json::Value& list, size_t positions) {
  if (!list.isArray() || list.size() != positions)
    throw list.error("expected one [u, v] per position: " + std::to_string(positions) +
                     " positions, " + (list.isArray() ? std::to_string(list.size()) : "no list") +
                     " uvs");
  std::vector<Vec2> uvs;
  uvs.reserve(list.size());
  for (const json::Value& item : list.items()) {
    if (!item.isArray() || item.size() != 2)
      throw item.error("expected texture coordinates as [u, v]");
    Vec2 uv;
    for (int k = 0; k < 2; ++k) {
      const double x = item[k].asNumber();
      if (!std::isfinite(x) || std::abs(x) > 1e30)
        throw item[k].error("texture coordinate " + formatNumber(x) + " is not a finite float");
      uv[k] = static_cast<float>(x);
    }
    uvs.push_back(uv);
  }
  return uvs;
}

TriangleMesh parseTriangles(json::ObjectReader& r) {
  std::vector<Vec3> positions = parseVec3List(r.required("positions"), "positions");
  const json::Value& idx = r.required("indices");
  if (!idx.isArray() || idx.size() == 0)
    throw idx.error("expected a non-empty array of [i, j, k] vertex indices (from 0)");
  std::vector<glm::uvec3> indices;
  for (const json::Value& tri : idx.items()) {
    if (!tri.isArray() || tri.size() != 3)
      throw tri.error("expected a triangle as [i, j, k] vertex indices (from 0)");
    glm::uvec3 t;
    for (int k = 0; k < 3; ++k) {
      const json::Value& e = tri[k];
      double x = e.asNumber();
      if (x != std::floor(x))
        throw e.error("vertex index " + formatNumber(x) + " is not a whole number");
      if (x < 0.0 || x >= static_cast<double>(positions.size()))
        throw e.error("vertex index " + formatNumber(x) + " is out of range: there are " +
                      std::to_string(positions.size()) + " positions, indexed from 0");
      t[k] = static_cast<unsigned>(x);
    }
    indices.push_back(t);
  }
  TriangleMesh mesh = makeTriangleList(std::move(positions), std::move(indices));
  if (const json::Value* n = r.optional("normals")) {
    if (!n->isArray() || n->size() == 0)
      throw n->error("expected a non-empty array of [x, y, z] directions for normals");
    for (size_t i = 0; i < n->size(); ++i)
      mesh.normals.push_back(json::normalValue((*n)[i], "normals[" + std::to_string(i) + "]"));
    if (mesh.normals.size() != mesh.positions.size())
      throw n->error("expected one normal per position: " + std::to_string(mesh.positions.size()) +
                     " positions, " + std::to_string(mesh.normals.size()) + " normals");
    mesh.report = repairNormals(mesh);
    mesh.shading = ShadingMode::Phong;
  }
  if (const json::Value* uv = r.optional("uvs")) mesh.uvs = parseUvList(*uv, mesh.positions.size());
  return mesh;
}

int materialIndex(const json::Value& v, const std::vector<MaterialDescription>& materials,
                  const MaterialLookup& lookup) {
  const std::string& name = v.asString();
  if (auto it = lookup.find(name); it != lookup.end()) return it->second;
  std::string defined;
  for (const MaterialDescription& m : materials) defined += (defined.empty() ? "" : ", ") + m.name;
  throw v.error(
      "unknown material '" + name + "'; " +
      (defined.empty() ? "the scene defines no materials" : "defined materials: " + defined));
}

// Every world-space coordinate of the shape within +-kMaxCoordinate (json_reader.h says why).
void checkWorldExtent(const ShapeDescription& shape, const json::Value& at) {
  double largest = 0.0;
  auto include = [&largest](const Vec3& p) {
    for (int i = 0; i < 3; ++i)
      largest = std::isnan(p[i]) ? INFINITY : std::max(largest, std::abs(double(p[i])));
  };
  if (shape.kind == ShapeDescription::Kind::Sphere) {
    include(shape.center + Vec3(shape.radius));
    include(shape.center - Vec3(shape.radius));
  } else {
    for (const Vec3& p : shape.mesh.positions) include(p);
  }
  if (!(largest <= json::kMaxCoordinate))
    throw at.error("the shape reaches coordinate " + formatNumber(largest) + ", beyond +-" +
                   formatNumber(json::kMaxCoordinate) +
                   " (the largest whose distances and products stay finite in single "
                   "precision)");
}

// One entry as a shape, and, for a mesh file whose materials it uses, those materials
// per triangle (file.triangleMaterial) for appendShapes to split by.
ShapeDescription parseOne(const json::Value& value, size_t index,
                          const std::vector<MaterialDescription>& materials,
                          const MaterialLookup& lookup, FileMeshShape& file) {
  std::string what = listItemName(value, "shape", index);

  json::ObjectReader r(value, what);
  const json::Value& typeValue = r.required("type");
  std::string type = r.requiredString("type");
  ShapeDescription shape;
  shape.where = value.location();
  auto allow = [&r](std::initializer_list<std::string_view> keys) {
    for (std::string_view key : keys) r.optional(key);
  };
  if (type == "quad")
    allow({"vertices"});
  else if (type == "triangles")
    allow({"positions", "indices", "normals", "uvs"});
  else if (type == "obj" || type == "mesh")
    allow({"file"});
  else if (type == "sphere")
    allow({"center", "radius", "tessellation"});
  else {
    static const std::vector<std::string> kTypes = {"quad", "triangles", "sphere", "obj", "mesh"};
    const std::string* closest = closestMatch(type, kTypes);
    throw typeValue.error("unknown shape type '" + type +
                          "'; known types: quad, triangles, sphere, obj, mesh" +
                          (closest ? "; did you mean '" + *closest + "'?" : std::string()));
  }
  declareKeys(r, {"material", "emission", "transform", "shading", "vertex_normals"});
  const json::Value* material = r.optional("material");

  if (type == "quad") {
    shape.mesh = parseQuad(r);
  } else if (type == "triangles") {
    shape.mesh = parseTriangles(r);
  } else if (type == "obj" || type == "mesh") {
    // The scene's "material" overrides the file's, which are then not even read.
    file = parseFileMesh(r, type, material == nullptr);
    shape.mesh = std::move(file.mesh);
  } else if (type == "sphere") {
    shape.kind = ShapeDescription::Kind::Sphere;
    shape.center = r.point("center", Vec3(0.0f));
    double radius = r.requiredNumber("radius");
    if (!(radius > 0.0 && radius <= json::kMaxCoordinate))
      throw value.find("radius")->error("sphere radius " + formatNumber(radius) +
                                        " must be in (0, " + formatNumber(json::kMaxCoordinate) +
                                        "]");
    shape.radius = static_cast<float>(radius);
    // A radius that rounds to zero or a subnormal in single precision gives Embree no sphere.
    if (!(shape.radius >= std::numeric_limits<float>::min()))
      throw value.find("radius")->error("sphere radius " + formatNumber(radius) + " is below " +
                                        formatNumber(std::numeric_limits<float>::min()) +
                                        ", the smallest a float holds at full precision");
    if (const json::Value* t = r.optional("tessellation")) {
      SphereTessellation tess = parseTessellation(*t);
      shape.kind = ShapeDescription::Kind::Mesh;
      shape.mesh = makeUvSphere(shape.center, shape.radius, tess.rings, tess.segments);
    } else {
      // Analytic spheres have exact normals at every point: nothing to interpolate.
      for (std::string_view key : {"shading", "vertex_normals"})
        if (const json::Value* k = r.optional(key))
          throw k->error("'" + std::string(key) +
                         "' needs a tessellated sphere (add \"tessellation\": N); an analytic "
                         "sphere has its exact normal everywhere");
    }
  }
  if (shape.kind == ShapeDescription::Kind::Mesh) {
    NormalSource source = type == "sphere"                               ? NormalSource::Analytic
                          : type == "triangles" && r.optional("normals") ? NormalSource::Given
                                                                         : NormalSource::Faces;
    applyShading(r, shape.mesh, source);
    shape.mesh.name = what;
  }

  if (const json::Value* t = r.optional("transform")) {
    Mat4 m = parseTransform(*t);
    if (shape.kind == ShapeDescription::Kind::Sphere) {
      float s = similarityScale(m);
      if (s == 0.0f)
        throw t->error(
            "a sphere's transform may only rotate, translate and scale uniformly; "
            "use an OBJ mesh for an ellipsoid");
      shape.center = Vec3(m * Vec4(shape.center, 1.0f));
      shape.radius *= s;
      if (!(shape.radius >= std::numeric_limits<float>::min()))
        throw t->error("the transform scales the sphere's radius to " + formatNumber(shape.radius) +
                       ", below " + formatNumber(std::numeric_limits<float>::min()) +
                       ", the smallest a float holds at full precision");
      shape.sphereFrame = Mat3(m) / s * shape.sphereFrame;
    } else {
      try {
        transformMesh(shape.mesh, m);
      } catch (const Error& e) {
        throw t->error(e.what());
      }
    }
  }

  // A transform can carry a shape far beyond the coordinates its own numbers were checked
  // against (a scale of 1e30), so what Embree will see is checked after it.
  // OBJ files are read as floats, unchecked against it, too.
  const json::Value* t = value.find("transform");
  checkWorldExtent(shape, t ? *t : value.find("file") ? *value.find("file") : value);

  if (material) shape.material = materialIndex(*material, materials, lookup);
  if (const json::Value* e = r.optional("emission")) shape.emission = parseEmission(*e);
  if (!material && !shape.emission && file.triangleMaterial.empty())
    throw value.error(what +
                      " has neither 'material' nor 'emission'; give it a material, or an "
                      "emission to make it a light");
  return shape;
}

}  // namespace

EmissionDescription parseEmission(const json::Value& value) {
  json::ObjectReader r(value, "emission");
  declareKeys(r, {"spectrum", "scale", "two_sided"});
  EmissionDescription e;
  e.radiance = parseSpectrum(r.required("spectrum"), SpectrumRole::Emission);
  double scale = r.number("scale", 1.0);
  if (!(scale >= 0.0 && std::isfinite(scale)))
    throw value.find("scale")->error("emission scale " + formatNumber(scale) + " must be >= 0");
  if (scale != 1.0) e.radiance = std::make_shared<ScaledCurve>(e.radiance, scale);
  checkEmissionFits(*e.radiance,
                    value.find("scale") ? *value.find("scale") : *value.find("spectrum"),
                    "emission");
  e.twoSided = r.boolean("two_sided", false);
  return e;
}

MaterialLookup materialLookup(const std::vector<MaterialDescription>& materials) {
  MaterialLookup lookup;
  lookup.reserve(materials.size());
  for (size_t i = 0; i < materials.size(); ++i)
    lookup.emplace(materials[i].name, static_cast<int>(i));
  return lookup;
}

void appendShapes(const json::Value& value, size_t index, SceneDescription& scene,
                  MaterialLookup& lookup) {
  FileMeshShape file;
  ShapeDescription shape = parseOne(value, index, scene.materials, lookup, file);
  if (file.triangleMaterial.empty()) {
    scene.shapes.push_back(std::move(shape));
    return;
  }
  scene.warnings.insert(scene.warnings.end(), file.warnings.begin(), file.warnings.end());
  std::vector<int> sceneIndex(file.materials.size(), -1);
  for (auto& [m, mesh] : splitByMaterial(shape.mesh, file.triangleMaterial)) {
    // The same file named by two shapes brings the same materials once.
    if (sceneIndex[m] < 0) {
      auto [it, inserted] =
          lookup.try_emplace(file.materials[m].name, static_cast<int>(scene.materials.size()));
      if (inserted) scene.materials.push_back(file.materials[m]);
      sceneIndex[m] = it->second;
    }
    ShapeDescription part;
    part.mesh = std::move(mesh);
    part.material = sceneIndex[m];
    part.emission = shape.emission;
    part.where = shape.where;
    scene.shapes.push_back(std::move(part));
  }
}

}  // namespace prisme
