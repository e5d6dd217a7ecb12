// OBJ loading through tinyobjloader and the located diagnostics of the pre-pass.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"
#include "geometry/obj_loader.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

class ObjLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "prisme_obj_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // Message of the prisme::Error that loading `text` throws ("" if none).
  std::string loadError(const std::string& name, const std::string& text) {
    try {
      loadObj(write(name, text));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

const char* kCube =
    "# unit cube, quads, no normals\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

TEST_F(ObjLoader, QuadFaceIsTriangulatedIntoTwoTriangles) {
  TriangleMesh m = loadObj(write("quad.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                 "f 1/1 2/2 3/3 4/4\n"));
  ASSERT_EQ(m.indices.size(), 2u);
  EXPECT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.name, "quad");
  float area = 0.0f;
  for (const glm::uvec3& t : m.indices) {
    Vec3 c = faceCross(m.positions[t.x], m.positions[t.y], m.positions[t.z]);
    EXPECT_GT(c.z, 0.0f) << "triangulation must keep the face's winding";
    area += 0.5f * glm::length(c);
  }
  EXPECT_NEAR(area, 1.0f, 1e-6f);
  // No normals in the file: computed ones, all +z for a flat quad.
  for (const Vec3& n : m.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST_F(ObjLoader, CubeWithoutNormalsGetsAngleWeightedOnes) {
  TriangleMesh m = loadObj(write("cube.obj", kCube));
  EXPECT_EQ(m.indices.size(), 12u);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_TRUE(m.report.clean()) << m.report.summary();
  for (size_t v = 0; v < m.positions.size(); ++v) {
    Vec3 expected = glm::normalize(m.positions[v] - Vec3(0.5f));
    EXPECT_NEAR(glm::dot(m.normals[v], expected), 1.0f, 1e-6f);
  }
}

TEST_F(ObjLoader, PerCornerNormalsAreDeIndexedAndNaNNormalsReplaced) {
  // Two triangles share positions 1 and 3 but not normals: 6 unique corners.
  TriangleMesh m = loadObj(write("split.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "vn 0 0 1\nvn nan 0 0\nvn 0 0 0\n"
                                 "f 1//1 2//1 3//1\nf -4//2 3//3 -1//1\n"));
  ASSERT_EQ(m.indices.size(), 2u);
  EXPECT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.report.replacedNormals, 2u);
  for (const Vec3& n : m.normals) {
    ASSERT_TRUE(isFinite(n));
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  }
}

// Any finite non-zero length has a direction: 1e-30 squared underflowed a float and such a
// normal was counted as zero-length and replaced; 1e30 squared overflowed.
TEST_F(ObjLoader, NormalsOfTinyOrHugeLengthAreNormalisedNotReplaced) {
  TriangleMesh m = loadObj(write("tiny_normals.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "vn 0 0 1e-30\nvn 0 1e-30 1e-30\nvn 0 0 1e30\n"
                                 "f 1//1 2//2 3//3\n"));
  EXPECT_EQ(m.report.replacedNormals, 0u) << m.report.summary();
  ASSERT_EQ(m.normals.size(), 3u);
  EXPECT_NEAR(m.normals[0].z, 1.0f, 1e-6f);
  EXPECT_NEAR(m.normals[1].y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(m.normals[1].z, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(m.normals[2].z, 1.0f, 1e-6f);
}

TEST_F(ObjLoader, OutOfRangeFaceIndexNamesFileLineAndIndex) {
  std::string text = kCube;
  text.insert(text.find("f 1 4 3 2"), "f 1 2 9\n");  // line 10
  std::string msg = loadError("cube.obj", text);
  EXPECT_NE(msg.find("cube.obj:10:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("face index 9 out of range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("8 vertices"), std::string::npos) << msg;
  EXPECT_NE(msg.find("f 1 2 9"), std::string::npos) << "the offending line is quoted: " << msg;
  EXPECT_NE(msg.find("\n        ^"), std::string::npos) << "caret under the 9: " << msg;
}

TEST_F(ObjLoader, RelativeIndexBeforeTheFirstVertexIsOutOfRange) {
  std::string msg = loadError("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_NE(msg.find("rel.obj:4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-4"), std::string::npos) << msg;
}

TEST_F(ObjLoader, IndexToAVertexDefinedLaterIsOutOfRange) {
  std::string msg = loadError("late.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n");
  EXPECT_NE(msg.find("late.obj:3:"), std::string::npos) << msg;
}

TEST_F(ObjLoader, BadNormalIndexIsReported) {
  std::string msg = loadError("vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n");
  EXPECT_NE(msg.find("vn.obj:5:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("normal index 2 out of range"), std::string::npos) << msg;
}

TEST_F(ObjLoader, NonNumericVertexCoordinateNamesFileLineAndText) {
  std::string msg = loadError("bad.obj", "# header\nv 0 0 0\nv 1.0 abc 2.0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(msg.find("bad.obj:3:7:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'abc'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("v 1.0 abc 2.0"), std::string::npos) << msg;
}

// A number a float cannot hold is named as such, not as "not a number".
TEST_F(ObjLoader, ANumberOutOfTheRangeOfAFloatIsNamedAsSuch) {
  std::string msg =
      loadError("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1e39 0 0\nf 1//1 2//1 3//1\n");
  EXPECT_NE(msg.find("big.obj:4:4: error: normal component '1e39' is out of the range of a float"),
            std::string::npos)
      << msg;
  EXPECT_NE(loadError("abc.obj", "v 0 abc 0\n").find("'abc' is not a number"), std::string::npos);
}

TEST_F(ObjLoader, TrailingGarbageOnANumberIsRejected) {
  std::string msg = loadError("junk.obj", "v 0 0 0\nv 1 0 0x\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(msg.find("junk.obj:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'0x'"), std::string::npos) << msg;
}

TEST_F(ObjLoader, MalformedFaceVertexIsReported) {
  std::string msg = loadError("face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n");
  EXPECT_NE(msg.find("face.obj:4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("x3"), std::string::npos) << msg;
}

TEST_F(ObjLoader, FaceVertexWithATrailingSlashIsMalformed) {
  // tinyobjloader reads the empty index after the slash as 0, into a list the file lacks.
  for (const char* corner : {"2/", "2//"}) {
    std::string msg =
        loadError("slash.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 ") + corner + " 3\n");
    EXPECT_NE(msg.find("slash.obj:4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("is not of the form v, v/vt, v//vn or v/vt/vn"), std::string::npos) << msg;
  }
}

TEST_F(ObjLoader, MissingFileErrorNamesThePath) {
  std::string path = (dir_ / "does_not_exist.obj").string();
  try {
    loadObj(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(ObjLoader, FileWithoutFacesIsAnError) {
  EXPECT_NE(loadError("empty.obj", "v 0 0 0\n").find("empty.obj"), std::string::npos);
}

}  // namespace
}  // namespace prisme

namespace prisme {
namespace {

double meshArea(const TriangleMesh& m) {
  double area = 0.0;
  for (const glm::uvec3& t : m.indices)
    area += 0.5 * glm::length(glm::cross(m.positions[t[1]] - m.positions[t[0]],
                                         m.positions[t[2]] - m.positions[t[0]]));
  return area;
}

TEST_F(ObjLoader, NonConvexFaceIsEarClippedToItsOwnArea) {
  TriangleMesh m = loadObj(write("l.obj",
                                 "v 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nv 2 1 0\n"
                                 "f 1 2 3 4 5 6\n"));
  EXPECT_EQ(m.indices.size(), 4u);
  EXPECT_NEAR(meshArea(m), 3.0, 1e-6);  // a fan from corner 1 would cover 4 minus 1 twice
}

TEST_F(ObjLoader, FaceOfMoreThan255CornersKeepsAllOfThem) {
  // tinyobjloader counts corners in an unsigned char: 300 would read as 44.
  // Built with a stream: GCC 12 warns falsely (-Wrestrict) on chains of string additions.
  std::ostringstream text, face;
  const int n = 300;
  face << "f";
  for (int i = 0; i < n; ++i) {
    text << "v " << std::cos(2.0 * M_PI * i / n) << " " << std::sin(2.0 * M_PI * i / n) << " 0\n";
    face << " " << i + 1;
  }
  TriangleMesh m = loadObj(write("disc.obj", text.str() + face.str() + "\n"));
  EXPECT_EQ(m.indices.size(), size_t(n - 2));
  EXPECT_NEAR(meshArea(m), 0.5 * n * std::sin(2.0 * M_PI / n), 1e-4);
}

}  // namespace
}  // namespace prisme
