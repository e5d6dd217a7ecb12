// PLY and glTF 2.0 meshes through assimp: ASCII and binary PLY agree exactly, polygons are
// triangulated with their area kept, glTF node transforms and base colours arrive, broken
// files are errors naming the file, assimp prints nothing, and a PLY shape renders like
// the same triangles written in the scene.
#include "geometry/mesh_file_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() /
                 ("prisme_mesh_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  return dir;
}

std::string write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

template <class T>
void put(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}

struct Poly {
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> faces;
};

// A square pyramid: a quad base and four triangles.
Poly pyramid() {
  return {{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 1.5f}},
          {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}};
}

std::string plyHeader(const char* format, const Poly& p) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " +
         std::to_string(p.positions.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(p.faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string asciiPly(const Poly& p) {
  std::string s = plyHeader("ascii", p);
  for (const Vec3& v : p.positions)
    s += std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) + "\n";
  for (const auto& f : p.faces) {
    s += std::to_string(f.size());
    for (int i : f) s.append(" ").append(std::to_string(i));
    s += "\n";
  }
  return s;
}

std::string binaryPly(const Poly& p) {
  std::string s = plyHeader("binary_little_endian", p);
  for (const Vec3& v : p.positions) put(s, v.x), put(s, v.y), put(s, v.z);
  for (const auto& f : p.faces) {
    put(s, static_cast<uint8_t>(f.size()));
    for (int i : f) put(s, static_cast<int32_t>(i));
  }
  return s;
}

double area(const TriangleMesh& m) {
  double a = 0.0;
  for (const glm::uvec3& t : m.indices)
    a += 0.5 * glm::length(faceCross(m.positions[t.x], m.positions[t.y], m.positions[t.z]));
  return a;
}

std::string errorOf(const std::string& path) {
  try {
    loadMeshFile(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshFileLoader, AsciiAndBinaryPlyOfTheSameMeshGiveIdenticalMeshes) {
  fs::path dir = tempDir();
  MeshFile a = loadMeshFile(write(dir / "a.ply", asciiPly(pyramid())));
  MeshFile b = loadMeshFile(write(dir / "b.ply", binaryPly(pyramid())));
  ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
  ASSERT_EQ(a.mesh.indices.size(), b.mesh.indices.size());
  EXPECT_EQ(a.mesh.indices.size(), 6u);  // the quad base is two triangles
  for (size_t i = 0; i < a.mesh.positions.size(); ++i) {
    EXPECT_EQ(a.mesh.positions[i], b.mesh.positions[i]) << i;
    EXPECT_EQ(a.mesh.normals[i], b.mesh.normals[i]) << i;
  }
  for (size_t i = 0; i < a.mesh.indices.size(); ++i)
    EXPECT_EQ(a.mesh.indices[i], b.mesh.indices[i]);
  EXPECT_TRUE(a.materials.empty());  // PLY brings none: the scene must name one
  EXPECT_TRUE(a.triangleMaterial.empty());
  // Computed normals, angle-weighted: the apex's points straight up by symmetry.
  for (size_t i = 0; i < a.mesh.positions.size(); ++i)
    if (a.mesh.positions[i] == Vec3(1, 1, 1.5f)) {
      EXPECT_NEAR(a.mesh.normals[i].z, 1.0f, 1e-6f);
    }
  EXPECT_TRUE(a.mesh.report.clean()) << a.mesh.report.summary();
}

TEST(MeshFileLoader, APlyQuadBecomesTwoTrianglesOfTheQuadsArea) {
  Poly quad{{{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}}, {{0, 1, 2, 3}}};
  MeshFile m = loadMeshFile(write(tempDir() / "quad.ply", asciiPly(quad)));
  ASSERT_EQ(m.mesh.triangleCount(), 2u);
  EXPECT_NEAR(area(m.mesh), 6.0, 1e-6);
  for (const glm::uvec3& t : m.mesh.indices)  // counter-clockwise from +z, as written
    EXPECT_GT(faceCross(m.mesh.positions[t.x], m.mesh.positions[t.y], m.mesh.positions[t.z]).z,
              0.0f);
}

TEST(MeshFileLoader, NanNormalsInAPlyAreReplacedAndCountedAsForObj) {
  Poly quad{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}}};
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float "
      "y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement "
      "face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < 4; ++i) {
    const Vec3& p = quad.positions[i];
    put(s, p.x), put(s, p.y), put(s, p.z);
    put(s, i == 2 ? nan : 0.0f), put(s, 0.0f), put(s, i == 3 ? 0.0f : 2.0f);
  }
  put(s, uint8_t(4));
  for (int32_t i = 0; i < 4; ++i) put(s, i);
  MeshFile m = loadMeshFile(write(tempDir() / "nan.ply", s));
  EXPECT_EQ(m.mesh.report.replacedNormals, 2u);  // the NaN and the zero-length one
  for (const Vec3& n : m.mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);  // given ones normalised
}

// Base64 (RFC 4648) for the data URI of a glTF buffer.
std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 2]));
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

// A unit cube (corners at +-0.5) as one glTF 2.0 primitive, under a parent node that
// translates by (5, 0, 0); the node holding the mesh scales it by 2.
std::string gltfCube(const std::string& materials) {
  std::string buffer;
  const int tris[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                           {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  for (const auto& t : tris)
    for (int i : t) put(buffer, uint16_t(i));
  for (int v = 0; v < 8; ++v) {
    // Corners 0-3 at z = -0.5, 4-7 at z = +0.5, counter-clockwise in x, y.
    const float x = (v & 3) == 1 || (v & 3) == 2 ? 0.5f : -0.5f;
    const float y = (v & 3) >= 2 ? 0.5f : -0.5f;
    put(buffer, x), put(buffer, y), put(buffer, v < 4 ? -0.5f : 0.5f);
  }
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"translation": [5, 0, 0], "children": [1]}, {"mesh": 0, "scale": [2, 2, 2]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0, "material": 0}]}],
  "materials": [)" +
         materials + R"(],
  "buffers": [{"byteLength": 168, "uri": "data:application/octet-stream;base64,)" +
         base64(buffer) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 72, "target": 34963},
                  {"buffer": 0, "byteOffset": 72, "byteLength": 96, "target": 34962}],
  "accessors": [{"bufferView": 0, "componentType": 5123, "count": 36, "type": "SCALAR"},
                {"bufferView": 1, "componentType": 5126, "count": 8, "type": "VEC3",
                 "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]}]})";
}

TEST(MeshFileLoader, AGltfCubeHasTwelveTrianglesItsNodeTransformsAndItsBaseColour) {
  MeshFile m = loadMeshFile(write(
      tempDir() / "cube.gltf",
      gltfCube(R"({"name": "clay", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1],
                  "metallicFactor": 0.0, "roughnessFactor": 0.7}})")));
  ASSERT_EQ(m.mesh.triangleCount(), 12u);
  Vec3 lo(1e30f), hi(-1e30f);
  for (const Vec3& p : m.mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  EXPECT_EQ(lo, Vec3(4, -1, -1));  // scaled by 2, then moved by 5 along x
  EXPECT_EQ(hi, Vec3(6, 1, 1));
  EXPECT_NEAR(area(m.mesh), 24.0, 1e-5);  // six faces of side 2
  ASSERT_EQ(m.triangleMaterial.size(), 12u);
  ASSERT_LT(size_t(m.triangleMaterial[0]), m.materials.size());
  const MeshFileMaterial& mat = m.materials[m.triangleMaterial[0]];
  EXPECT_EQ(mat.name, "clay");
  EXPECT_NEAR(mat.baseColor.x, 0.8f, 1e-6f);
  EXPECT_NEAR(mat.baseColor.y, 0.2f, 1e-6f);
  EXPECT_NEAR(mat.baseColor.z, 0.1f, 1e-6f);
  EXPECT_EQ(mat.metallic, 0.0f);
  EXPECT_NEAR(mat.roughness, 0.7f, 1e-6f);
  EXPECT_FALSE(mat.textured);
  // No normals in the file: faceted, as the glTF spec asks, each corner's normal its
  // triangle's outward face normal.
  EXPECT_EQ(m.mesh.positions.size(), 36u);
  for (const glm::uvec3& t : m.mesh.indices) {
    const Vec3 face = glm::normalize(
        faceCross(m.mesh.positions[t.x], m.mesh.positions[t.y], m.mesh.positions[t.z]));
    EXPECT_GT(glm::dot(face, m.mesh.positions[t.x] - Vec3(5, 0, 0)), 0.0f);  // outward
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(m.mesh.normals[t[k]], face), 1.0f, 1e-6f);
  }
  EXPECT_TRUE(m.mesh.report.clean()) << m.mesh.report.summary();
}

// The same cube as a binary glTF (spec section 4.4): a 12-byte header, then the JSON chunk
// and the BIN chunk, each padded to 4 bytes, the buffer given by the BIN chunk (no uri).
std::string glbOf(std::string json, const std::string& bin) {
  const std::string uri = json.substr(json.find(", \"uri\""));
  json.erase(json.find(", \"uri\""), uri.find('}'));
  while (json.size() % 4) json += ' ';
  std::string binPadded = bin;
  while (binPadded.size() % 4) binPadded += '\0';
  std::string out = "glTF";
  put(out, uint32_t(2));
  put(out, uint32_t(12 + 8 + json.size() + 8 + binPadded.size()));
  put(out, uint32_t(json.size()));
  out += "JSON" + json;
  put(out, uint32_t(binPadded.size()));
  out += std::string("BIN\0", 4) + binPadded;
  return out;
}

TEST(MeshFileLoader, ABinaryGltfGivesTheSameMeshAsTheTextOne) {
  fs::path dir = tempDir();
  const std::string material = R"({"name": "clay", "pbrMetallicRoughness": {"metallicFactor": 0}})";
  const std::string text = gltfCube(material);
  const size_t at = text.find("base64,") + 7;
  std::string bin = text.substr(at, text.find('"', at) - at);
  // Decode the base64 buffer back to its bytes.
  std::string bytes;
  const std::string k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (size_t i = 0; i + 3 < bin.size(); i += 4) {
    uint32_t n = 0;
    int pad = 0;
    for (int j = 0; j < 4; ++j) {
      n <<= 6;
      if (bin[i + j] == '=')
        ++pad;
      else
        n |= uint32_t(k.find(bin[i + j]));
    }
    bytes += char(n >> 16);
    if (pad < 2) bytes += char((n >> 8) & 255);
    if (pad < 1) bytes += char(n & 255);
  }
  ASSERT_EQ(bytes.size(), 168u);
  MeshFile a = loadMeshFile(write(dir / "cube.gltf", text));
  MeshFile b = loadMeshFile(write(dir / "cube.glb", glbOf(text, bytes)));
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.normals, b.mesh.normals);
  EXPECT_EQ(a.mesh.indices, b.mesh.indices);
  ASSERT_EQ(b.materials.size(), a.materials.size());
  EXPECT_EQ(b.materials[b.triangleMaterial[0]].name, "clay");
}

TEST(MeshFileLoader, BrokenFilesAreErrorsNamingTheFile) {
  fs::path dir = tempDir();
  std::string missing = (dir / "nothing.ply").string();
  std::string m = errorOf(missing);
  EXPECT_NE(m.find(missing), std::string::npos) << m;
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;

  std::string garbage = write(dir / "garbage.ply", std::string("\x01\x7f garbage \xff\xfe", 14));
  m = errorOf(garbage);
  EXPECT_NE(m.find(garbage), std::string::npos) << m;
  EXPECT_NE(m.find("assimp cannot read the file: "), std::string::npos) << m;
  EXPECT_GT(m.size(), m.find(": assimp cannot read the file: ") + 32) << m;  // assimp's text

  Poly bad{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 7}}};
  std::string outOfRange = write(dir / "index.ply", asciiPly(bad));
  m = errorOf(outOfRange);
  EXPECT_NE(m.find(outOfRange), std::string::npos) << m;
  EXPECT_NE(m.find("range"), std::string::npos) << m;

  Poly nan{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}};
  nan.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  m = errorOf(write(dir / "nan.ply", binaryPly(nan)));
  EXPECT_NE(m.find("non-finite position"), std::string::npos) << m;

  Poly points{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}};
  m = errorOf(write(dir / "points.ply", asciiPly(points)));
  EXPECT_NE(m.find("points.ply"), std::string::npos) << m;
  EXPECT_NE(m.find("no faces"), std::string::npos) << m;

  m = errorOf(write(dir / "mesh.stl", "solid x\nendsolid x\n"));
  EXPECT_NE(m.find(".ply, .gltf, .glb"), std::string::npos) << m;
}

// assimp reserves what a PLY header declares before reading: a 200-byte file claiming 10^11
// vertices once filled memory. The header is checked against the file's size first.
TEST(MeshFileLoader, APlyHeaderDeclaringMoreThanTheFileHoldsIsLocatedAtItsCount) {
  fs::path dir = tempDir();
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float "
      "y\nproperty float z\nend_header\n0 0 0\n";
  std::string path = write(dir / "huge_count.ply", header);
  std::string m = errorOf(path);
  EXPECT_EQ(m.rfind(path + ":3:16: error: element 'vertex' declares 99999999999 entries", 0), 0u)
      << m;
  EXPECT_NE(m.find("\n  element vertex 99999999999\n                 ^"), std::string::npos) << m;
  // Binary: three floats per vertex, so 3 vertices need 36 bytes; 35 are one short, and a
  // list property's values may be none, so the face needs only its count byte.
  Poly tri{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}};
  std::string whole = binaryPly(tri);
  const size_t body = whole.find("end_header\n") + 11;
  std::string shortBody = whole.substr(0, body) + whole.substr(body, 35);
  m = errorOf(write(dir / "short.ply", shortBody));
  EXPECT_NE(m.find("element 'vertex' declares 3 entries"), std::string::npos) << m;
  // The whole file loads.
  EXPECT_EQ(loadMeshFile(write(dir / "whole.ply", whole)).mesh.indices.size(), 1u);
}

TEST(MeshFileLoader, AssimpPrintsNothingEvenForBrokenFiles) {
  fs::path dir = tempDir();
  Poly bad{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 7}}};
  std::string paths[] = {write(dir / "garbage.glb", "glTF garbage"),
                         write(dir / "index.ply", asciiPly(bad)),
                         write(dir / "fine.ply", asciiPly(pyramid()))};
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  for (const std::string& p : paths) errorOf(p);
  std::string out = ::testing::internal::GetCapturedStdout();
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

// A Lambert plane (a quad, z = 0) under an emitting quad, once with both as PLY "mesh"
// shapes and once as "triangles" with the same corners, triangulation and (Phong) normals.
std::string planeScene(const std::string& plane, const std::string& light) {
  return R"({"camera": {"position": [0.3, -0.2, 4], "look_at": [0, 0, 0], "fov": 50,
                       "resolution": [24, 24]},
  "render": {"spp": 8, "seed": 3, "representation": "rgb"},
  "materials": {"grey": {"type": "lambert", "kd": 0.5}},
  "shapes": [)" +
         plane + ", " + light + "]}";
}

TEST(MeshFileLoader, APlyPlaneUnderAPlyEmitterRendersLikeTheSameTriangles) {
  fs::path dir = tempDir();
  Poly plane{{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  Poly light{{{-0.3f, -0.3f, 1}, {-0.3f, 0.3f, 1}, {0.3f, 0.3f, 1}, {0.3f, -0.3f, 1}},
             {{0, 1, 2}, {0, 2, 3}}};
  write(dir / "plane.ply", binaryPly(plane));
  write(dir / "light.ply", asciiPly(light));
  const std::string emission = R"("emission": {"spectrum": 1, "scale": 4})";
  std::string fromPly = planeScene(R"({"type": "mesh", "file": "plane.ply", "material": "grey"})",
                                   R"({"type": "mesh", "file": "light.ply", )" + emission + "}");
  std::string inline_ = planeScene(
      R"({"type": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
          "indices": [[0, 1, 2], [0, 2, 3]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1]],
          "material": "grey"})",
      R"({"type": "triangles", "positions": [[-0.3, -0.3, 1], [-0.3, 0.3, 1], [0.3, 0.3, 1],
          [0.3, -0.3, 1]], "indices": [[0, 1, 2], [0, 2, 3]],
          "normals": [[0, 0, -1], [0, 0, -1], [0, 0, -1], [0, 0, -1]], )" +
          emission + "}");
  RenderResult a = render(parseScene(fromPly, (dir / "ply.json").string()), RenderOptions{});
  RenderResult b = render(parseScene(inline_, (dir / "inline.json").string()), RenderOptions{});
  double total = 0.0, worst = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      total += b.film.xyz(x, y).y;
      worst = std::max(worst, std::abs(a.film.xyz(x, y).y - b.film.xyz(x, y).y));
    }
  EXPECT_GT(total, 0.0);  // the plane is lit
  EXPECT_EQ(worst, 0.0);  // the same samples on the same geometry
}

}  // namespace
}  // namespace prisme
