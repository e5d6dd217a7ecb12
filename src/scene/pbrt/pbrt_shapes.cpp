// Shapes and area lights: every shape goes to world space, flattened out of instances, with
// the triangle winding that gives prisme's emitters the side pbrt-v4's emit on.
#include <cmath>

#include "core/format.h"
#include "scene/pbrt/pbrt_converter.h"

namespace prisme::pbrt {
namespace {

JsonOut rowMajor(const Mat4d& m) {
  std::vector<double> v;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) v.push_back(m[col][row]);
  return JsonOut::numbers(v);
}

// The uniform scale of a similarity transform, or 0 when it is not one.
double similarity(const glm::dmat3& a) {
  double l0 = glm::length(a[0]), l1 = glm::length(a[1]), l2 = glm::length(a[2]);
  double l = (l0 + l1 + l2) / 3.0, tol = 1e-6 * l;
  if (!(l > 0.0) || std::abs(l0 - l) > tol || std::abs(l1 - l) > tol || std::abs(l2 - l) > tol)
    return 0.0;
  if (std::abs(glm::dot(a[0], a[1])) > tol * l || std::abs(glm::dot(a[0], a[2])) > tol * l ||
      std::abs(glm::dot(a[1], a[2])) > tol * l)
    return 0.0;
  return l;
}

std::vector<int> indexList(const ParamList& params, const char* name, size_t corners,
                           size_t vertices, const Loc& at) {
  const Param* p = params.find(name);
  std::vector<int> idx;
  if (!p) {
    if (vertices != corners)
      throw at.error("the shape has " + std::to_string(vertices) + " vertices and no \"integer " +
                     name + "\"; only a single " + (corners == 3 ? "triangle" : "patch") +
                     " may leave them out");
    for (size_t i = 0; i < corners; ++i) idx.push_back(static_cast<int>(i));
    return idx;
  }
  if (p->type != "integer") p->wrongType("integer");
  if (p->numbers.size() % corners != 0)
    throw p->loc.error("'" + std::string(name) + "' needs a multiple of " +
                       std::to_string(corners) + " indices, found " +
                       std::to_string(p->numbers.size()));
  for (double x : p->numbers) {
    if (x < 0 || x >= static_cast<double>(vertices))
      // Converting a double beyond long long's range is undefined: such a one is printed
      // as the double it is.
      throw p->loc.error(
          "vertex index " +
          (std::abs(x) < 1e15 ? std::to_string(static_cast<long long>(x)) : formatNumber(x)) +
          " is out of range: there are " + std::to_string(vertices) + " vertices");
    idx.push_back(static_cast<int>(x));
  }
  return idx;
}

}  // namespace

void Converter::shape(ShapeRecord r, const Mat4d& instance) {
  const ParamList& params = r.params;
  const std::string what = "Shape \"" + r.type + "\"";
  const GraphicsState& s = r.state;
  const Mat4d m = world(instance * s.ctm);
  if (s.areaLight && instance != Mat4d(1.0)) {
    unsupported(r.loc, "instanced area light",
                "area lights in object instances are not supported (nor by pbrt-v4); the "
                "instance's shape is drawn without emission");
  }
  const bool emits = s.areaLight && instance == Mat4d(1.0);
  std::string materialName = s.materialSet ? s.material : defaultMaterial();
  if (materialName.empty() && !emits) {
    params.find("P"), params.find("indices"), params.find("N"), params.find("uv");
    params.find("radius"), params.find("filename");
    note(r.loc, what +
                    " has the interface material and no emission: it only bounds a medium, "
                    "and is left out");
    return;
  }
  // pbrt-v4 flips a shape's normal for ReverseOrientation and for a transform that swaps
  // handedness; the mirror applied for the camera swaps the winding once more.
  const bool swaps = glm::determinant(glm::dmat3(instance * s.ctm)) < 0.0;
  const bool flip = s.reverseOrientation ^ swaps ^ mirror_;

  JsonOut out;
  if (r.type == "trianglemesh" || r.type == "bilinearmesh") {
    std::vector<double> p = params.getTriples("P");
    if (p.empty()) throw r.loc.error(what + " needs \"point3 P\"");
    const size_t n = p.size() / 3;
    const bool bilinear = r.type == "bilinearmesh";
    std::vector<int> idx = indexList(params, "indices", bilinear ? 4 : 3, n, r.loc);
    std::vector<double> normals = params.getTriples("N");
    if (!normals.empty() && normals.size() != p.size())
      throw params.find("N")->loc.error("expected one normal per vertex: " + std::to_string(n) +
                                        " vertices, " + std::to_string(normals.size() / 3) +
                                        " normals");
    std::vector<double> uv = params.getPairs("uv");
    if (!uv.empty() && uv.size() != 2 * n)
      throw params.find("uv")->loc.error("expected one uv per vertex: " + std::to_string(n) +
                                         " vertices, " + std::to_string(uv.size() / 2) + " uvs");
    JsonOut positions = JsonOut::array(), ns = JsonOut::array(), tris = JsonOut::array();
    JsonOut uvs = JsonOut::array();
    for (size_t i = 0; 2 * i < uv.size(); ++i)
      uvs.push(JsonOut::numbers({uv[2 * i], uv[2 * i + 1]}));
    std::vector<glm::dvec3> wp, wn;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(m)));
    for (size_t i = 0; i < n; ++i) {
      wp.push_back(glm::dvec3(m * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0)));
      positions.push(JsonOut::numbers({wp.back().x, wp.back().y, wp.back().z}));
      if (!normals.empty()) {
        glm::dvec3 v =
            normalMatrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        if (glm::length(v) > 0.0) v = glm::normalize(v);
        wn.push_back(v);
        ns.push(JsonOut::numbers({v.x, v.y, v.z}));
      }
    }
    auto addTriangle = [&](int a, int b, int c) {
      bool reverse = flip;
      if (!wn.empty()) {
        // With normals, pbrt-v4 turns the geometric normal to their side.
        glm::dvec3 g = glm::cross(wp[b] - wp[a], wp[c] - wp[a]);
        reverse = glm::dot(g, wn[a] + wn[b] + wn[c]) < 0.0;
      }
      if (reverse) std::swap(b, c);
      tris.push(JsonOut::numbers({double(a), double(b), double(c)}));
    };
    if (bilinear) {
      // Corners p00 p10 p01 p11; the two triangles keep the patch's dp/du x dp/dv normal.
      for (size_t k = 0; k < idx.size(); k += 4) {
        addTriangle(idx[k], idx[k + 1], idx[k + 3]);
        addTriangle(idx[k], idx[k + 3], idx[k + 2]);
      }
    } else {
      for (size_t k = 0; k < idx.size(); k += 3) addTriangle(idx[k], idx[k + 1], idx[k + 2]);
    }
    out.set("type", "triangles");
    out.set("positions", positions);
    out.set("indices", tris);
    if (!wn.empty()) out.set("normals", ns);
    if (!uv.empty()) out.set("uvs", uvs);
  } else if (r.type == "sphere") {
    double radius = params.getFloat("radius", 1.0);
    if (!(radius > 0.0)) throw params.find("radius")->loc.error("sphere radius must be positive");
    glm::dvec3 c(m * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    double k = similarity(glm::dmat3(m));
    // pbrt's sphere has its pole on z and u = atan2(y, x) / 2π; prisme's has its pole on y
    // and u = atan2(z, x) / 2π. Exchanging y and z (a mirror) takes one parameterisation
    // onto the other, so the sphere keeps pbrt's uv (textures) and tangents (anisotropy).
    Mat4d pole(1.0);
    pole[1] = glm::dvec4(0.0, 0.0, 1.0, 0.0);
    pole[2] = glm::dvec4(0.0, 1.0, 0.0, 0.0);
    out.set("type", "sphere");
    JsonOut steps = JsonOut::array();
    if (k > 0.0) {
      // The centre stays readable; the orientation turns the sphere about it.
      out.set("center", JsonOut::numbers({c.x, c.y, c.z}));
      out.set("radius", radius * k);
      Mat4d orientation(glm::dmat3(m) / k);
      orientation = orientation * pole;
      JsonOut toOrigin, turn, back;
      toOrigin.set("translate", JsonOut::numbers({-c.x, -c.y, -c.z}));
      turn.set("matrix", rowMajor(orientation));
      back.set("translate", JsonOut::numbers({c.x, c.y, c.z}));
      steps.push(toOrigin);
      steps.push(turn);
      steps.push(back);
    } else {
      // An ellipsoid: prisme's analytic sphere is round, so it is tessellated and transformed.
      out.set("radius", radius);
      out.set("tessellation", 64);
      JsonOut step;
      step.set("matrix", rowMajor(m * pole));
      steps.push(step);
    }
    out.set("transform", steps);
    if (s.reverseOrientation && emits && !s.areaLight->twoSided)
      unsupported(r.loc, "reversed sphere emitter",
                  "a one-sided emitting sphere with ReverseOrientation (emitting inwards) is "
                  "not supported; it emits outwards");
  } else if (r.type == "plymesh") {
    std::string file = params.getString("filename", "");
    if (file.empty()) throw r.loc.error(what + " needs \"string filename\"");
    out.set("type", "mesh");
    out.set("file", assetPath(file));
    if (m != Mat4d(1.0)) {
      JsonOut step;
      step.set("matrix", rowMajor(m));
      JsonOut steps = JsonOut::array();
      steps.push(step);
      out.set("transform", steps);
    }
    if (flip && emits && !s.areaLight->twoSided)
      unsupported(r.loc, "reversed plymesh emitter",
                  "the winding of a PLY file cannot be reversed: this one-sided emitter may emit "
                  "on the side opposite to pbrt's");
  } else {
    unsupported(r.loc, "Shape/" + r.type, what + " is not supported by the importer; skipped");
    for (const Param& p : params.params) p.used = true;
    return;
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    throw r.loc.error(what + " has a projective transform; shapes take affine ones");
  if (!materialName.empty()) out.set("material", materialName);
  if (emits) out.set("emission", s.areaLight->emission);
  reportUnused(params, what);
  // Finite parameters under a finite transformation can still give an infinite radius or
  // position (a scale of 1e308 applied to a radius of 10).
  if (out.hasNonFinite())
    throw r.loc.error(what +
                      " transformed goes beyond a double's range (its transformation "
                      "scales or moves it too far)");
  out.setComment(r.loc.where());
  shapes_.push(out);
}

void Converter::areaLight(const std::string& type, const ParamList& params, const Loc& at) {
  if (type != "diffuse") {
    unsupported(at, "AreaLightSource/" + type,
                "AreaLightSource \"" + type + "\" is not supported; skipped");
    return;
  }
  double scale = params.getFloat("scale", 1.0);
  AreaLight a;
  a.emission.set("spectrum", lightSpectrum(params, "L", scale, "AreaLightSource \"diffuse\""));
  if (!(scale >= 0.0 && std::isfinite(scale))) throw at.error("area light scale must be >= 0");
  if (scale != 1.0) a.emission.set("scale", scale);
  a.twoSided = params.getBool("twosided", false);
  a.emission.set("two_sided", a.twoSided);
  a.loc = at;
  reportUnused(params, "AreaLightSource \"diffuse\"");
  gs_.areaLight = a;
}

}  // namespace prisme::pbrt
