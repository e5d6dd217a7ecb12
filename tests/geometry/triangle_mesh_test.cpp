// Angle-weighted normals, their repair, and mesh transforms.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "geometry/triangle_mesh.h"

namespace prisme {
namespace {

// Unit cube [0,1]^3 with 8 shared vertices and outward counter-clockwise winding.
TriangleMesh unitCube() {
  TriangleMesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.indices = {{0, 2, 3}, {0, 3, 1},   // z = 0, normal -z
               {4, 5, 7}, {4, 7, 6},   // z = 1, +z
               {0, 1, 5}, {0, 5, 4},   // y = 0, -y
               {2, 6, 7}, {2, 7, 3},   // y = 1, +y
               {0, 4, 6}, {0, 6, 2},   // x = 0, -x
               {1, 3, 7}, {1, 7, 5}};  // x = 1, +x
  return m;
}

void expectNear(const Vec3& a, const Vec3& b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(MeshNormals, CubeFacesAreWoundOutward) {
  TriangleMesh cube = unitCube();
  for (const glm::uvec3& t : cube.indices) {
    Vec3 a = cube.positions[t.x], b = cube.positions[t.y], c = cube.positions[t.z];
    Vec3 centroid = (a + b + c) / 3.0f;
    EXPECT_GT(glm::dot(Vec3(faceCross(a, b, c)), centroid - Vec3(0.5f)), 0.0f);
  }
}

TEST(MeshNormals, AngleWeightedCubeCornersPointAlongTheDiagonal) {
  // Corners are split into 1 or 2 triangles per face depending on the diagonal; only
  // angle weighting makes every corner come out exactly on the diagonal.
  TriangleMesh cube = unitCube();
  MeshReport report = computeAngleWeightedNormals(cube);
  EXPECT_TRUE(report.clean()) << report.summary();
  for (size_t v = 0; v < cube.positions.size(); ++v) {
    Vec3 expected = glm::normalize(cube.positions[v] - Vec3(0.5f));
    expectNear(cube.normals[v], expected);
  }
  expectNear(cube.normals[7], Vec3(1.0f) / std::sqrt(3.0f));
}

TEST(MeshNormals, ZeroAreaFacesContributeNothingAndAreCounted) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  // A proper triangle plus two collinear ones (one with a repeated vertex).
  m.indices = {{0, 1, 2}, {0, 1, 3}, {1, 1, 2}};
  MeshReport report = computeAngleWeightedNormals(m);
  EXPECT_EQ(report.degenerateTriangles, 2u);
  EXPECT_EQ(countDegenerateTriangles(m), 2u);
  for (int v = 0; v < 3; ++v) expectNear(m.normals[v], Vec3(0, 0, 1));
  // Vertex 3 touches only the degenerate face: a finite arbitrary normal, counted.
  EXPECT_EQ(report.isolatedVertices, 1u);
  EXPECT_TRUE(isFinite(m.normals[3]));
  EXPECT_FALSE(report.summary().empty());
}

TEST(MeshNormals, CancellingFacesGiveTheFirstFaceNormalNotNaN) {
  // A two-sided sheet: the same triangle with both windings.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {{0, 1, 2}, {0, 2, 1}};
  MeshReport report = computeAngleWeightedNormals(m);
  EXPECT_EQ(report.cancelledNormals, 3u);
  for (const Vec3& n : m.normals) {
    ASSERT_TRUE(isFinite(n));
    expectNear(n, Vec3(0, 0, 1));
  }
}

TEST(MeshNormals, RepairReplacesOnlyNaNAndZeroNormals) {
  TriangleMesh cube = unitCube();
  cube.normals.assign(8, Vec3(0, 0, 5));  // valid but unnormalised: kept, renormalised
  cube.normals[2] = Vec3(NAN, 0, 0);
  cube.normals[5] = Vec3(0.0f);
  MeshReport report = repairNormals(cube);
  EXPECT_EQ(report.replacedNormals, 2u);
  expectNear(cube.normals[0], Vec3(0, 0, 1));
  expectNear(cube.normals[2], glm::normalize(Vec3(-1, 1, -1)));
  expectNear(cube.normals[5], glm::normalize(Vec3(1, -1, 1)));
}

TEST(MeshTransform, NormalsUseTheInverseTransposeUnderNonUniformScale) {
  // A 45-degree slope x + y = 1 scaled by 4 in x becomes x/4 + y = 1, whose normal is
  // (1/4, 1) -- not the (4, 1) a naive transform of the normal would give.
  TriangleMesh m;
  m.positions = {{1, 0, 0}, {0, 1, 0}, {1, 0, 1}};
  m.indices = {{0, 1, 2}};
  m.normals.assign(3, glm::normalize(Vec3(1, 1, 0)));
  transformMesh(m, glm::scale(Mat4(1.0f), Vec3(4, 1, 1)));
  expectNear(m.positions[0], Vec3(4, 0, 0));
  expectNear(m.normals[0], glm::normalize(Vec3(0.25f, 1, 0)));
  Vec3 ng = glm::normalize(faceCross(m.positions[0], m.positions[1], m.positions[2]));
  EXPECT_NEAR(std::abs(glm::dot(ng, m.normals[0])), 1.0f, 1e-6f);
}

TEST(MeshTransform, MirroringKeepsWindingConsistentWithNormals) {
  TriangleMesh cube = unitCube();
  computeAngleWeightedNormals(cube);
  transformMesh(cube, glm::scale(Mat4(1.0f), Vec3(-1, 1, 1)));
  for (const glm::uvec3& t : cube.indices) {
    Vec3 ng = faceCross(cube.positions[t.x], cube.positions[t.y], cube.positions[t.z]);
    EXPECT_GT(glm::dot(ng, cube.normals[t.x]), 0.0f);
  }
}

TEST(MeshTransform, SingularTransformIsAnError) {
  TriangleMesh cube = unitCube();
  EXPECT_THROW(transformMesh(cube, glm::scale(Mat4(1.0f), Vec3(1, 0, 1))), Error);
}

TEST(MeshValidate, OutOfRangeIndexIsAnError) {
  TriangleMesh cube = unitCube();
  cube.indices.push_back({0, 1, 8});
  EXPECT_THROW(validateMesh(cube), Error);
}

}  // namespace
}  // namespace prisme
