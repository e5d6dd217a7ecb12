#include "geometry/triangle_mesh.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <utility>

#include "core/error.h"

namespace prisme {

namespace {

// A triangle is degenerate when twice its area is below this fraction of its longest edge
// squared: float rounding alone makes the cross product of a collinear triple ~1e-7 of
// that, so anything thinner has a normal that is noise.
constexpr double kDegenerateRatio = 1e-6;

bool isDegenerate(const Vec3d& a, const Vec3d& b, const Vec3d& c, Vec3d* crossOut) {
  Vec3d e0 = b - a, e1 = c - a, e2 = c - b;
  Vec3d cr = glm::cross(e0, e1);
  double maxEdge2 = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
  double len = glm::length(cr);
  if (crossOut) *crossOut = cr;
  // Written so that NaN or inf coordinates also count as degenerate.
  return !(len > kDegenerateRatio * maxEdge2) || !std::isfinite(len);
}

double angleBetween(const Vec3d& u, const Vec3d& v) {
  // atan2 keeps full precision for angles near 0 and pi, where acos(dot) does not.
  return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

void countStatus(NormalStatus s, MeshReport& r) {
  if (s == NormalStatus::Cancelled) ++r.cancelledNormals;
  if (s == NormalStatus::Isolated) ++r.isolatedVertices;
}

}  // namespace

bool usableNormal(const Vec3& n) {
  const Vec3d d(n);
  return isFinite(n) && glm::dot(d, d) > 0.0;
}

Vec3 normalisedInDouble(const Vec3& n) {
  return Vec3(glm::normalize(Vec3d(n)));
}

WeightedNormals angleWeightedNormals(const std::vector<Vec3>& positions,
                                     const std::vector<glm::uvec3>& indices) {
  return vertexNormals(positions, indices, VertexNormalWeighting::AngleWeighted);
}

WeightedNormals vertexNormals(const std::vector<Vec3>& positions,
                              const std::vector<glm::uvec3>& indices,
                              VertexNormalWeighting weighting) {
  const bool byAngle = weighting == VertexNormalWeighting::AngleWeighted;
  WeightedNormals out;
  const size_t n = positions.size();
  std::vector<Vec3d> sum(n, Vec3d(0.0));
  std::vector<double> weight(n, 0.0);
  std::vector<Vec3d> firstFace(n, Vec3d(0.0));
  for (size_t f = 0; f < indices.size(); ++f) {
    const glm::uvec3& t = indices[f];
    if (t.x >= n || t.y >= n || t.z >= n)
      throw Error("triangle " + std::to_string(f) + " references a vertex beyond the " +
                  std::to_string(n) + " vertices of the mesh");
    Vec3d p[3] = {Vec3d(positions[t.x]), Vec3d(positions[t.y]), Vec3d(positions[t.z])};
    Vec3d cr;
    if (isDegenerate(p[0], p[1], p[2], &cr)) {
      ++out.degenerateTriangles;
      continue;
    }
    Vec3d fn = cr / glm::length(cr);
    for (int k = 0; k < 3; ++k) {
      uint32_t v = t[k];
      double w = byAngle ? angleBetween(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]) : 1.0;
      sum[v] += fn * w;
      if (weight[v] == 0.0) firstFace[v] = fn;
      weight[v] += w;
    }
  }
  out.normals.resize(n);
  out.status.assign(n, NormalStatus::Ok);
  for (size_t v = 0; v < n; ++v) {
    double len = glm::length(sum[v]);
    if (weight[v] == 0.0) {
      out.normals[v] = Vec3(0, 0, 1);
      out.status[v] = NormalStatus::Isolated;
    } else if (!(len > 1e-6 * weight[v])) {
      // Faces of opposite orientation (a two-sided sheet, a fold) cancel; any one of
      // them is a better answer than the direction of the rounding residue.
      out.normals[v] = Vec3(firstFace[v]);
      out.status[v] = NormalStatus::Cancelled;
    } else {
      out.normals[v] = Vec3(sum[v] / len);
    }
  }
  return out;
}

std::string MeshReport::summary() const {
  std::string out;
  auto add = [&](size_t count, const char* what) {
    if (count == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(count) + " " + what;
  };
  add(degenerateTriangles, "degenerate (zero-area) triangles");
  add(replacedNormals, "NaN or zero-length normals replaced");
  add(cancelledNormals, "vertices whose face normals cancelled");
  add(isolatedVertices, "vertices without a usable face");
  return out;
}

bool isDegenerateTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return isDegenerate(Vec3d(a), Vec3d(b), Vec3d(c), nullptr);
}

void validateMesh(const TriangleMesh& mesh) {
  const std::string who = "mesh '" + mesh.name + "': ";
  const size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    throw Error(who + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) +
                " vertices");
  if (!mesh.uvs.empty() && mesh.uvs.size() != n)
    throw Error(who + std::to_string(mesh.uvs.size()) + " uvs for " + std::to_string(n) +
                " vertices");
  for (size_t i = 0; i < n; ++i)
    if (!isFinite(mesh.positions[i]))
      throw Error(who + "vertex " + std::to_string(i) + " has a non-finite position");
  for (size_t f = 0; f < mesh.indices.size(); ++f) {
    const glm::uvec3& t = mesh.indices[f];
    if (t.x >= n || t.y >= n || t.z >= n)
      throw Error(who + "triangle " + std::to_string(f) + " references a vertex beyond its " +
                  std::to_string(n) + " vertices");
  }
}

void transformMesh(TriangleMesh& mesh, const Mat4& m) {
  Mat3 linear(m);
  float det = glm::determinant(linear);
  if (!(std::abs(det) > 0.0f) || !std::isfinite(det))
    throw Error("mesh '" + mesh.name + "': the transform is singular (determinant " +
                std::to_string(det) + ")");
  for (Vec3& p : mesh.positions) p = Vec3(m * Vec4(p, 1.0f));
  // Normals are covectors: they stay perpendicular to the surface only under the
  // inverse transpose, which matters for any non-uniform scale.
  Mat3 normalMatrix = glm::inverseTranspose(linear);
  for (Vec3& n : mesh.normals) {
    Vec3 t = normalMatrix * n;
    // Invalid input normals are left for repairNormals() to count and replace.
    if (usableNormal(t)) n = normalisedInDouble(t);
  }
  if (det < 0.0f)
    for (glm::uvec3& t : mesh.indices) std::swap(t.y, t.z);
}

MeshReport computeAngleWeightedNormals(TriangleMesh& mesh) {
  return computeVertexNormals(mesh, VertexNormalWeighting::AngleWeighted);
}

MeshReport computeVertexNormals(TriangleMesh& mesh, VertexNormalWeighting weighting) {
  WeightedNormals w = vertexNormals(mesh.positions, mesh.indices, weighting);
  MeshReport report;
  report.degenerateTriangles = w.degenerateTriangles;
  for (NormalStatus s : w.status) countStatus(s, report);
  mesh.normals = std::move(w.normals);
  return report;
}

MeshReport repairNormals(TriangleMesh& mesh) {
  if (mesh.normals.empty()) return computeAngleWeightedNormals(mesh);
  if (mesh.normals.size() != mesh.positions.size())
    throw Error("mesh '" + mesh.name + "': " + std::to_string(mesh.normals.size()) +
                " normals for " + std::to_string(mesh.positions.size()) + " vertices");
  WeightedNormals computed = angleWeightedNormals(mesh.positions, mesh.indices);
  MeshReport report;
  report.degenerateTriangles = computed.degenerateTriangles;
  for (size_t v = 0; v < mesh.normals.size(); ++v) {
    Vec3& n = mesh.normals[v];
    if (usableNormal(n)) {
      n = normalisedInDouble(n);  // unnormalised input is tolerated silently: not an error
      continue;
    }
    n = computed.normals[v];
    ++report.replacedNormals;
    countStatus(computed.status[v], report);
  }
  return report;
}

size_t countDegenerateTriangles(const TriangleMesh& mesh) {
  size_t count = 0;
  const size_t n = mesh.positions.size();
  for (const glm::uvec3& t : mesh.indices) {
    if (t.x >= n || t.y >= n || t.z >= n ||
        isDegenerateTriangle(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]))
      ++count;
  }
  return count;
}

}  // namespace prisme
