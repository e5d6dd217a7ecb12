#pragma once
// Indexed triangle meshes as the loaders and generators produce them and EmbreeScene
// consumes them, plus the normal computation and repair that keeps NaNs out of shading.
#include <cstddef>
#include <string>
#include <vector>

#include "core/math.h"
#include "geometry/shading_mode.h"

namespace prisme {

// Numerical trouble found while building or repairing a mesh. Kept as counters so the
// renderer can tell the user ("12 degenerate triangles") instead of hiding it.
struct MeshReport {
  size_t degenerateTriangles = 0;  // zero (rounding-level) area: no normal, never sampled
  size_t replacedNormals = 0;      // input normals that were NaN/inf or zero length
  size_t cancelledNormals = 0;     // adjacent face normals summed to ~0: first face used
  size_t isolatedVertices = 0;     // no usable adjacent face: arbitrary normal (0,0,1)

  bool clean() const {
    return degenerateTriangles == 0 && replacedNormals == 0 && cancelledNormals == 0 &&
           isolatedVertices == 0;
  }
  // One line for the log, e.g. "3 degenerate triangles, 1 replaced normal"; "" when clean.
  std::string summary() const;
};

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // per vertex, may be empty
  std::vector<Vec2> uvs;      // per vertex, may be empty
  std::vector<glm::uvec3> indices;
  ShadingMode shading = ShadingMode::Phong;
  MeshReport report;  // filled by the loaders/generators that built the mesh

  size_t triangleCount() const { return indices.size(); }
};

// Unnormalised normal of the counter-clockwise winding; its length is twice the area. In
// double: for edges longer than ~4e9 the float product's length overflows.
inline Vec3d faceCross(const Vec3& a, const Vec3& b, const Vec3& c) {
  return glm::cross(Vec3d(b) - Vec3d(a), Vec3d(c) - Vec3d(a));
}

// True for triangles whose area is zero up to float rounding (or that contain NaN/inf):
// their normal direction is noise, so they must not influence shading or sampling.
bool isDegenerateTriangle(const Vec3& a, const Vec3& b, const Vec3& c);

// Throws prisme::Error when indices are out of range, attribute arrays have the wrong
// size, or positions are not finite; the message names the mesh.
void validateMesh(const TriangleMesh& mesh);

// Applies an affine transform: positions by m, normals by its inverse transpose
// (renormalised). A mirroring transform also flips the winding so that the geometric
// normal keeps pointing to the same side as the shading normals. Throws on a singular m.
void transformMesh(TriangleMesh& mesh, const Mat4& m);

enum class NormalStatus : unsigned char {
  Ok,
  Cancelled,  // adjacent face normals summed to ~0: the first face's normal was used
  Isolated,   // no non-degenerate adjacent face: arbitrary (0,0,1)
};

struct WeightedNormals {
  std::vector<Vec3> normals;         // one per position, unit length, never NaN
  std::vector<NormalStatus> status;  // one per position
  size_t degenerateTriangles = 0;    // skipped: they contribute nothing
};

// Angle-weighted vertex normals (Thürmer & Wüthrich 1998): each vertex sums the unit
// normals of its faces, weighted by the face's angle at that vertex, so the result does
// not depend on how a surface happens to be split into triangles. Throws on bad indices.
WeightedNormals angleWeightedNormals(const std::vector<Vec3>& positions,
                                     const std::vector<glm::uvec3>& indices);

// Vertex normals by either weighting; angleWeightedNormals is the AngleWeighted case. The
// Mean case sums the unit face normals with weight 1 each (what the lecture describes).
WeightedNormals vertexNormals(const std::vector<Vec3>& positions,
                              const std::vector<glm::uvec3>& indices,
                              VertexNormalWeighting weighting);

// Overwrites mesh.normals with angle-weighted normals; returns what it found.
MeshReport computeAngleWeightedNormals(TriangleMesh& mesh);
// Overwrites mesh.normals with normals of the given weighting; returns what it found.
MeshReport computeVertexNormals(TriangleMesh& mesh, VertexNormalWeighting weighting);

// Replaces only the NaN/inf or zero-length entries of mesh.normals by angle-weighted ones
// (all of them when mesh.normals is empty); returns what it found and replaced.
MeshReport repairNormals(TriangleMesh& mesh);

// Whether a given vertex normal has a direction: finite and of any non-zero length, the
// length taken in double, where neither 1e-30 nor 1e30 squared leaves the range (as for a
// scene's own normals). Such a normal is normalised in double too.
bool usableNormal(const Vec3& n);
Vec3 normalisedInDouble(const Vec3& n);

size_t countDegenerateTriangles(const TriangleMesh& mesh);

}  // namespace prisme
