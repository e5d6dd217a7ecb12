// Vertex normals built from the faces: angle-weighted (Thürmer & Wüthrich) and the plain
// mean of the face normals the lecture describes, on a vertex where they differ.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/triangle_mesh.h"

namespace prisme {
namespace {

// Two faces meet at the origin: one in the plane z = 0 (normal +z) with a right angle
// there, one in the plane x = 0 (normal +x) with a 45 degree angle there.
TriangleMesh unequalAnglesFold() {
  TriangleMesh m;
  m.name = "fold";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}};
  m.indices = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

void expectNear(const Vec3& a, const Vec3d& b) {
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.y, b.y, 1e-6);
  EXPECT_NEAR(a.z, b.z, 1e-6);
}

TEST(VertexNormals, MeanAndAngleWeightedGiveTheirAnalyticValuesWhereFaceAnglesDiffer) {
  TriangleMesh mean = unequalAnglesFold(), angle = unequalAnglesFold();
  EXPECT_TRUE(computeVertexNormals(mean, VertexNormalWeighting::Mean).clean());
  EXPECT_TRUE(computeVertexNormals(angle, VertexNormalWeighting::AngleWeighted).clean());
  // Mean: (n1 + n2) / |n1 + n2| = (1, 0, 1) / sqrt 2.
  expectNear(mean.normals[0], Vec3d(1, 0, 1) / std::sqrt(2.0));
  // Angle weighted: (pi/4 n2 + pi/2 n1) normalised = (1, 0, 2) / sqrt 5.
  expectNear(angle.normals[0], Vec3d(1, 0, 2) / std::sqrt(5.0));
  // A vertex of one face only gets that face's normal either way.
  expectNear(mean.normals[1], Vec3d(0, 0, 1));
  expectNear(angle.normals[3], Vec3d(1, 0, 0));
}

TEST(VertexNormals, AngleWeightedIsTheDefaultOfComputeAngleWeightedNormals) {
  TriangleMesh a = unequalAnglesFold(), b = unequalAnglesFold();
  computeAngleWeightedNormals(a);
  computeVertexNormals(b, VertexNormalWeighting::AngleWeighted);
  for (size_t v = 0; v < a.normals.size(); ++v) EXPECT_EQ(a.normals[v], b.normals[v]);
}

TEST(VertexNormals, MeanSkipsDegenerateFacesAndCountsThem) {
  TriangleMesh m = unequalAnglesFold();
  m.positions.push_back({2, 0, 0});
  m.indices.push_back({0, 1, 4});  // collinear: no normal
  MeshReport r = computeVertexNormals(m, VertexNormalWeighting::Mean);
  EXPECT_EQ(r.degenerateTriangles, 1u);
  expectNear(m.normals[0], Vec3d(1, 0, 1) / std::sqrt(2.0));
  EXPECT_EQ(r.isolatedVertices, 1u);  // vertex 4 is only on the degenerate face
}

}  // namespace
}  // namespace prisme
