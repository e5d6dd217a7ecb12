// The shading keys of scene shapes: "shading" (flat, gouraud, phong), "vertex_normals",
// and a sphere's "tessellation", with located errors for what cannot be meant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../support/scene_error.h"
#include "core/error.h"
#include "geometry/shapes.h"
#include "integrators/render_plan.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

const std::string kFile = "shading.json";

std::string scene(const std::string& shapes) {
  return "{\"camera\": {\"position\": [0, 0, -5], \"fov\": 40},\n"
         "\"materials\": {\"white\": {\"type\": \"lambert\", \"kd\": 0.5}},\n"
         "\"shapes\": [\n" +
         shapes + "\n]}";
}

std::string errorOf(const std::string& text) {
  return testing::sceneErrorOf(text, kFile);
}

// "file:line:column: error: " of the first character after `marker` in `text`.
std::string locationAfter(const std::string& text, const std::string& marker) {
  size_t at = text.find(marker) + marker.size();
  size_t lineStart = text.rfind('\n', at - 1);
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  int column = static_cast<int>(at - (lineStart == std::string::npos ? 0 : lineStart + 1)) + 1;
  return kFile + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: ";
}

void expectErrorAt(const std::string& shapes, const std::string& marker,
                   const std::string& message) {
  std::string text = scene(shapes);
  std::string e = errorOf(text);
  EXPECT_NE(e.find(locationAfter(text, marker) + message), std::string::npos) << e;
}

TEST(ShadingValue, TessellatedSphereIsAUvSphereMeshWithItsMaterialAndTransform) {
  SceneDescription s =
      parseScene(scene(R"({"type": "sphere", "center": [0, 1, 0], "radius": 2, "tessellation": 12,
               "material": "white", "transform": [{"translate": [1, 0, 0]}]},
              {"type": "sphere", "radius": 1, "tessellation": {"rings": 3, "segments": 5},
               "shading": "flat", "emission": {"spectrum": 1}})"),
                 kFile);
  ASSERT_EQ(s.shapes.size(), 2u);
  const ShapeDescription& a = s.shapes[0];
  ASSERT_EQ(a.kind, ShapeDescription::Kind::Mesh);
  EXPECT_EQ(a.material, 0);
  EXPECT_EQ(a.mesh.triangleCount(), 2u * 12u * (6u - 1u));  // 12 segments, 6 rings
  EXPECT_EQ(a.mesh.shading, ShadingMode::Phong);
  for (size_t v = 0; v < a.mesh.positions.size(); ++v) {
    Vec3 r = a.mesh.positions[v] - Vec3(1, 1, 0);  // moved with its transform
    EXPECT_NEAR(glm::length(r), 2.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(a.mesh.normals[v], r / 2.0f), 1.0f, 1e-5f);  // analytic normals
  }
  const ShapeDescription& b = s.shapes[1];
  EXPECT_EQ(b.mesh.triangleCount(), 2u * 5u * (3u - 1u));
  EXPECT_EQ(b.mesh.shading, ShadingMode::Flat);
  EXPECT_TRUE(b.emission.has_value());
  EXPECT_TRUE(s.warnings.empty());
}

TEST(ShadingValue, VertexNormalsOptionReplacesTheAnalyticNormalsOfATessellatedSphere) {
  SceneDescription s =
      parseScene(scene(R"({"type": "sphere", "radius": 1, "tessellation": 6, "material": "white",
               "vertex_normals": "mean"},
              {"type": "sphere", "radius": 1, "tessellation": 6, "material": "white",
               "vertex_normals": "analytic"})"),
                 kFile);
  const TriangleMesh &mean = s.shapes[0].mesh, &analytic = s.shapes[1].mesh;
  TriangleMesh expected = analytic;
  computeVertexNormals(expected, VertexNormalWeighting::Mean);
  double largest = 0.0;
  for (size_t v = 0; v < mean.normals.size(); ++v) {
    EXPECT_EQ(mean.normals[v], expected.normals[v]);
    EXPECT_NEAR(glm::dot(analytic.normals[v], analytic.positions[v]), 1.0f, 1e-6f);
    largest = std::max(largest, double(glm::length(mean.normals[v] - analytic.normals[v])));
  }
  EXPECT_GT(largest, 1e-3);  // the face means of a coarse sphere are not the exact normals
}

TEST(ShadingValue, GouraudMeshGetsVertexNormalsAndOneWarningUnderThePathTracer) {
  SceneDescription s = parseScene(
      scene(R"({"type": "triangles", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 1]],
               "indices": [[0, 1, 2], [0, 2, 3]], "shading": "gouraud",
               "vertex_normals": "mean", "material": "white"},
              {"type": "quad", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
               "shading": "gouraud", "material": "white"})"),
      kFile);
  const TriangleMesh& fold = s.shapes[0].mesh;
  EXPECT_EQ(fold.shading, ShadingMode::Gouraud);
  ASSERT_EQ(fold.normals.size(), 4u);
  EXPECT_NEAR(fold.normals[0].x, 1.0 / std::sqrt(2.0), 1e-6);  // mean of +z and +x
  EXPECT_NEAR(fold.normals[0].z, 1.0 / std::sqrt(2.0), 1e-6);
  EXPECT_EQ(s.shapes[1].mesh.normals.size(), 4u);  // angle weighted, built for Gouraud
  // Which integrator renders it is decided after loading (the command line, the plan).
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(gouraudWarning(s, "path"),
            "gouraud shading is a local-model technique; path shades it per hit like phong");
  EXPECT_EQ(gouraudWarning(s, "whitted"),
            "gouraud shading is a local-model technique; whitted shades it per hit like phong");
  EXPECT_EQ(gouraudWarning(s, "local"), "");
}

TEST(ShadingValue, TessellationOutOfBoundsIsALocatedError) {
  const std::string sphere = R"({"type": "sphere", "radius": 1, "material": "white", )";
  expectErrorAt(sphere + R"("tessellation": 2})", "\"tessellation\": ",
                "tessellation must be a whole number of segments from 3 to 4096");
  expectErrorAt(sphere + R"("tessellation": 5000})", "\"tessellation\": ",
                "tessellation must be a whole number of segments from 3 to 4096");
  expectErrorAt(sphere + R"("tessellation": 7.5})", "\"tessellation\": ", "tessellation must");
  expectErrorAt(sphere + R"("tessellation": {"rings": 1, "segments": 8}})",
                "\"rings\": ", "expected an integer");
  expectErrorAt(sphere + R"("tessellation": {"rings": 4096, "segments": 4096}})",
                "\"tessellation\": ", "a tessellation of 4096 rings and 4096 segments has");
  expectErrorAt(sphere + R"("tessellation": "fine"})",
                "\"tessellation\": ", "expected a number of segments or");
}

TEST(ShadingValue, UnknownShadingAndVertexNormalsSuggestTheClosestName) {
  const std::string sphere =
      R"({"type": "sphere", "radius": 1, "tessellation": 8, "material": "white", )";
  expectErrorAt(sphere + R"("shading": "gourad"})", "\"shading\": ",
                "unknown shading 'gourad'; expected \"flat\", \"gouraud\" or \"phong\"; did "
                "you mean 'gouraud'?");
  expectErrorAt(sphere + R"("shading": "Phong"})", "\"shading\": ",
                "unknown shading 'Phong'; expected \"flat\", \"gouraud\" or \"phong\"; did you "
                "mean 'phong'?");
  expectErrorAt(sphere + R"("shading": "phong", "vertex_normals": "analytc"})",
                "\"vertex_normals\": ",
                "unknown vertex_normals 'analytc'; expected \"analytic\", \"angle_weighted\" or "
                "\"mean\"; did you mean 'analytic'?");
  expectErrorAt(R"({"type": "quad", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
                    "shading": "phong", "vertex_normals": "Mean", "material": "white"})",
                "\"vertex_normals\": ",
                "unknown vertex_normals 'Mean'; expected \"angle_weighted\" or \"mean\"; did "
                "you mean 'mean'?");
}

TEST(ShadingValue, ContradictoryOrUnknownShadingKeysAreLocatedErrors) {
  expectErrorAt(R"({"type": "sphere", "radius": 1, "material": "white", "shading": "flat"})",
                "\"shading\": ", "'shading' needs a tessellated sphere");
  expectErrorAt(
      R"({"type": "sphere", "radius": 1, "tessellation": 8, "material": "white",
                    "shading": "gourad"})",
      "\"shading\": ", "unknown shading 'gourad'; expected \"flat\", \"gouraud\" or \"phong\"");
  expectErrorAt(R"({"type": "sphere", "radius": 1, "tessellation": 8, "material": "white",
                    "shading": "flat", "vertex_normals": "mean"})",
                "\"vertex_normals\": ", "'vertex_normals' has no effect with flat shading");
  // 'analytic' on a shape that has none says so, with flat shading as with phong.
  for (const char* shading : {"phong", "flat"})
    expectErrorAt(
        std::string(R"({"type": "quad", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
                    "shading": ")") +
            shading + R"(", "vertex_normals": "analytic", "material": "white"})",
        "\"vertex_normals\": ",
        "vertex_normals 'analytic': only a tessellated sphere knows analytic normals");
  expectErrorAt(R"({"type": "triangles", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                    "indices": [[0, 1, 2]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1]],
                    "vertex_normals": "mean", "material": "white"})",
                "\"vertex_normals\": ", "'vertex_normals' contradicts the 'normals' given");
  std::string e = errorOf(scene(R"({"type": "quad", "tessellation": 8,
      "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "material": "white"})"));
  EXPECT_NE(e.find("tessellation"), std::string::npos) << e;  // not a key of quads
}

}  // namespace
}  // namespace prisme
