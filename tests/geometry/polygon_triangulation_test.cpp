// Ear clipping of polygon faces: every triangle lies inside the polygon, is wound like it, and
// together they cover exactly its area; long convex faces take linear time.
#include "geometry/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace prisme {
namespace {

// Twice the signed area of a polygon in the xy plane (shoelace formula).
double signedArea2(const std::vector<Vec3>& p) {
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3 &u = p[i], &v = p[(i + 1) % p.size()];
    a += double(u.x) * v.y - double(v.x) * u.y;
  }
  return a;
}

// Even-odd rule: is q inside the xy polygon p?
bool inside(const std::vector<Vec3>& p, Vec3 q) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > q.y) != (p[j].y > q.y) &&
        q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
      in = !in;
  return in;
}

// The properties that make a triangulation right for a simple polygon in the xy plane.
void expectExactCover(const std::vector<Vec3>& polygon) {
  auto tris = triangulatePolygon(polygon);
  ASSERT_EQ(tris.size(), polygon.size() - 2);
  double total = 0.0, sign = signedArea2(polygon) > 0.0 ? 1.0 : -1.0;
  for (const auto& t : tris) {
    std::vector<Vec3> tri = {polygon[t[0]], polygon[t[1]], polygon[t[2]]};
    double a = signedArea2(tri) * sign;
    EXPECT_GT(a, 0.0) << "a triangle wound against the polygon";
    total += a;
    Vec3 centroid = (tri[0] + tri[1] + tri[2]) / 3.0f;
    EXPECT_TRUE(inside(polygon, centroid)) << "a triangle outside the polygon";
  }
  EXPECT_NEAR(total, std::abs(signedArea2(polygon)), 1e-9 * std::abs(signedArea2(polygon)));
}

TEST(PolygonTriangulation, LShapeIsCoveredExactlyWhereAFanWouldLeaveIt) {
  // Reflex corner at (1, 1): a fan from corner 0 would span the missing square.
  std::vector<Vec3> l = {{1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}};
  expectExactCover(l);
}

TEST(PolygonTriangulation, StarIsCoveredExactlyInEitherWinding) {
  std::vector<Vec3> star;
  for (int i = 0; i < 10; ++i) {
    double a = 2.0 * M_PI * i / 10, r = i % 2 == 0 ? 1.0 : 0.38;
    star.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  expectExactCover(star);
  std::reverse(star.begin(), star.end());
  expectExactCover(star);
}

TEST(PolygonTriangulation, TiltedPlaneKeepsThePolygonsWinding) {
  // The L-shape rotated out of the xy plane: each triangle's normal points like the face's.
  std::vector<Vec3> l = {{1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}};
  for (Vec3& p : l) p = Vec3(p.x, 0.6f * p.y, 0.8f * p.y);
  Vec3 faceNormal = glm::normalize(Vec3(0, -0.8f, 0.6f));
  double area = 0.0;
  for (const auto& t : triangulatePolygon(l)) {
    Vec3 n = glm::cross(l[t[1]] - l[t[0]], l[t[2]] - l[t[0]]);
    EXPECT_GT(glm::dot(n, faceNormal), 0.0f);
    area += 0.5 * glm::length(n);
  }
  EXPECT_NEAR(area, 3.0, 1e-5);
}

// The work, counted rather than timed (the machine is shared): a bounded number of tests
// per corner at 20,000 and 200,000 corners, where the corner-by-corner search took minutes
// and a uniform grid of reflex corners n^1.5 tests. Two faces: a circle, whose float corners
// are alternately slightly reflex (more of them the denser the circle, so its work per corner
// grows from 1 to 11 tests and only the bound applies), and a comb, half of whose corners
// are truly reflex and whose clipped remainder is a straight run of corners: ten times the
// teeth must cost about ten times the tests.
std::vector<Vec3> circleFace(int n) {
  std::vector<Vec3> circle;
  for (int i = 0; i < n; ++i)
    circle.emplace_back(std::cos(2.0 * M_PI * i / n), std::sin(2.0 * M_PI * i / n), 0.0);
  return circle;
}
std::vector<Vec3> combFace(int teeth) {
  std::vector<Vec3> comb;
  for (int i = 0; i < teeth; ++i) {
    comb.emplace_back(float(i), 0.0f, 0.0f);
    comb.emplace_back(i + 0.5f, 1.0f, 0.0f);
  }
  comb.emplace_back(float(teeth), 0.0f, 0.0f);
  comb.emplace_back(float(teeth), -1.0f, 0.0f);
  comb.emplace_back(0.0f, -1.0f, 0.0f);
  return comb;
}

double coveredArea(const std::vector<Vec3>& l, const std::vector<std::array<uint32_t, 3>>& tris) {
  double area = 0.0;
  for (const auto& t : tris)
    area += 0.5 * glm::length(glm::cross(l[t[1]] - l[t[0]], l[t[2]] - l[t[0]]));
  return area;
}

TEST(PolygonTriangulation, WorkPerCornerStaysBoundedUpToTwoHundredThousandCorners) {
  uint64_t combWork[2] = {};
  for (int k = 0; k < 2; ++k) {
    const int n = k == 0 ? 20000 : 200000;
    for (bool circle : {true, false}) {
      std::vector<Vec3> face = circle ? circleFace(n) : combFace(n / 2);
      TriangulationWork work;
      auto tris = triangulatePolygon(face, &work);
      EXPECT_EQ(tris.size(), face.size() - 2);
      const uint64_t total = work.earTests + work.cornerTests;
      EXPECT_LT(total, 20u * face.size())
          << (circle ? "circle " : "comb ") << face.size() << ": " << work.earTests
          << " ear tests, " << work.cornerTests << " corner tests";
      if (!circle) {
        combWork[k] = total;
        // Teeth of area 1/2 on a 1-high base: the triangles cover it exactly once.
        EXPECT_NEAR(coveredArea(face, tris), 1.5 * (n / 2), 1e-6 * n);
      }
    }
  }
  EXPECT_LT(double(combWork[1]) / double(combWork[0]), 20.0)
      << combWork[0] << " tests for 20,000 corners, " << combWork[1] << " for 200,000";
}

TEST(PolygonTriangulation, StarWithOneTipFarAwayIsCoveredExactly) {
  // Five reflex corners within a unit circle bucket the grid at a scale of about 2 cells per
  // unit; an ear reaching the tip at 1e10 spans 2e10 cells, beyond int, where the cell
  // index must clamp instead of converting out of range (found by fuzz/obj_fuzzer.cpp).
  std::vector<Vec3> star;
  for (int k = 0; k < 10; ++k) {
    const double angle = 3.14159265358979 / 2.0 + k * 3.14159265358979 / 5.0;
    const double r = k == 0 ? 1e10 : (k % 2 == 0 ? 1.0 : 0.4);
    star.emplace_back(float(r * std::cos(angle)), float(r * std::sin(angle)), 0.0f);
  }
  expectExactCover(star);
}

TEST(PolygonTriangulation, SelfIntersectingPolygonStillTerminatesWithNMinusTwoTriangles) {
  std::vector<Vec3> bowtie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0.5f, 2, 0}};
  EXPECT_EQ(triangulatePolygon(bowtie).size(), 3u);
}

}  // namespace
}  // namespace prisme
