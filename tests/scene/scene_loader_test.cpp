#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"

namespace prisme {
namespace {

const std::string kSource = PRISME_SOURCE_DIR;
const std::string kTestDir = kSource + "/scenes/tests";
const std::string kSceneFile = kTestDir + "/inline.json";

// A valid scene around `body` (extra top-level members, each followed by a comma) so each
// test states only what it is about.
std::string scene(const std::string& body) {
  return "{\n" + body + "\n\"camera\": {\"position\": [0, 0, -5], \"fov\": 40}\n}";
}

SceneDescription parse(const std::string& text) {
  return parseScene(text, kSceneFile);
}

template <typename F>
std::string thrown(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string parseError(const std::string& text) {
  return thrown([&] { parse(text); });
}

std::string located(const std::string& file, int line, int column) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Line and column (1-based) of the first occurrence of `needle` in `file`.
std::pair<int, int> positionIn(const std::string& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (size_t c = line.find(needle); c != std::string::npos) return {n, static_cast<int>(c) + 1};
  return {0, 0};
}

Vec3 unitNormal(const TriangleMesh& mesh) {
  const glm::uvec3& t = mesh.indices[0];
  return glm::normalize(faceCross(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]));
}

const std::string kCornell = kSource + "/scenes/cornell_box.json";

TEST(SceneCornellBox, HasFiveWallsTenBlockQuadsAndOneLight) {
  SceneDescription s = loadScene(kCornell);
  ASSERT_EQ(s.shapes.size(), 16u);
  int reflective = 0, emitters = 0;
  for (const ShapeDescription& shape : s.shapes) {
    EXPECT_EQ(shape.kind, ShapeDescription::Kind::Mesh);
    EXPECT_EQ(shape.mesh.triangleCount(), 2u);  // every one a quad
    EXPECT_EQ(shape.mesh.report.degenerateTriangles, 0u);
    if (shape.emission) {
      ++emitters;
      EXPECT_EQ(shape.material, -1);
      EXPECT_FALSE(shape.emission->twoSided);
    } else {
      ++reflective;
      EXPECT_GE(shape.material, 0);
    }
  }
  EXPECT_EQ(reflective, 15);
  EXPECT_EQ(emitters, 1);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.file, kCornell);
}

TEST(SceneCornellBox, CameraIsTheMeasuredLensAndFilm) {
  SceneDescription s = loadScene(kCornell);
  double expected = 2.0 * std::atan(12.5 / 35.0) * 180.0 / 3.14159265358979323846;
  EXPECT_NEAR(s.camera.verticalFovDegrees, expected, 1e-4);
  EXPECT_EQ(s.camera.position, Vec3(278, 273, -800));
  Vec3 view = glm::normalize(s.camera.lookAt - s.camera.position);
  EXPECT_NEAR(view.z, 1.0f, 1e-6f);
  EXPECT_EQ(s.camera.up, Vec3(0, 1, 0));
  EXPECT_EQ(s.camera.width, 256);
  EXPECT_EQ(s.camera.height, 256);
  EXPECT_EQ(s.render.spp, 64);
  EXPECT_EQ(s.render.representation, "full:5");
}

TEST(SceneCornellBox, LightFacesDownAndWallsFaceTheInside) {
  SceneDescription s = loadScene(kCornell);
  const Vec3 inside(278.0f, 274.4f, 279.6f);
  for (size_t i = 0; i < 5; ++i) {
    const TriangleMesh& wall = s.shapes[i].mesh;
    EXPECT_GT(glm::dot(unitNormal(wall), inside - wall.positions[0]), 0.0f) << "wall " << i;
  }
  const ShapeDescription& light = s.shapes.back();
  ASSERT_TRUE(light.emission);
  Vec3 n = unitNormal(light.mesh);
  EXPECT_NEAR(n.y, -1.0f, 1e-6f);
  for (const Vec3& p : light.mesh.positions) EXPECT_FLOAT_EQ(p.y, 548.75f);
}

TEST(SceneCornellBox, MaterialsAreTheMeasuredSpectraHeldConstantOutside) {
  SceneDescription s = loadScene(kCornell);
  ASSERT_EQ(s.materials.size(), 3u);
  const MaterialDescription& white = s.materials[0];
  EXPECT_EQ(white.name, "white");
  EXPECT_DOUBLE_EQ(white.kd->eval(400.0), 0.343);
  EXPECT_DOUBLE_EQ(white.kd->eval(380.0), 0.343);
  EXPECT_DOUBLE_EQ(white.kd->eval(750.0), 0.737);
  EXPECT_DOUBLE_EQ(s.materials[1].kd->eval(700.0), 0.642);  // red
  EXPECT_DOUBLE_EQ(s.materials[2].kd->eval(500.0), 0.285);  // green: 500 nm is entry 26
  // The measured relative curve (15.6 at 600 nm) times the scene's scale of 2.5.
  EXPECT_DOUBLE_EQ(s.shapes.back().emission->radiance->eval(600.0), 15.6 * 2.5);
  EXPECT_FALSE(s.needsUvRange());
}

TEST(SceneErrors, MalformedJsonIsLocatedWithTheLineAndACaret) {
  std::string m = parseError("{\n  \"camera\": {\"fov\": 40,}\n}");
  EXPECT_TRUE(contains(m, located(kSceneFile, 2, 23) + ": error: trailing comma")) << m;
  EXPECT_TRUE(contains(m, "\n    \"camera\": {\"fov\": 40,}\n")) << m;
  EXPECT_TRUE(contains(m, "\n" + std::string(24, ' ') + "^")) << m;
}

TEST(SceneErrors, UnknownKeyIsNamedLocatedAndTheAllowedKeysListed) {
  std::string m =
      parseError("{\"camera\": {\"position\": [0, 0, 0],\n  \"fov\": 40, \"colour\": 1}}");
  EXPECT_TRUE(contains(m, located(kSceneFile, 2, 14) + ": error: unknown key 'colour' in camera"))
      << m;
  EXPECT_TRUE(contains(m, "allowed keys: position, look_at, direction, up, fov")) << m;
  std::string top = parseError(scene("\"shapse\": [],"));
  EXPECT_TRUE(contains(top, "unknown key 'shapse'")) << top;
  EXPECT_TRUE(contains(top, "did you mean 'shapes'?")) << top;
  // A typo in a required key is reported as the typo, not as a missing key.
  std::string kd = parseError(scene(R"("materials": {"m": {"type": "lambert", "kD": 0.5}},)"));
  EXPECT_TRUE(contains(kd, "unknown key 'kD' in material 'm'; allowed keys: type, kd")) << kd;
}

TEST(SceneErrors, MissingObjNamesThePathAndTheSceneLine) {
  const std::string file = kTestDir + "/missing_obj.json";
  auto [line, column] = positionIn(file, "\"no_such_mesh.obj\"");
  ASSERT_GT(line, 0);
  std::string m = thrown([&] { loadScene(file); });
  EXPECT_TRUE(contains(m, located(file, line, column) +
                              ": error: OBJ file 'no_such_mesh.obj' not found (resolved to " +
                              kTestDir + "/no_such_mesh.obj)"))
      << m;
}

TEST(SceneErrors, ObjIndexOutOfRangeNamesTheObjLineAndTheSceneLine) {
  const std::string file = kTestDir + "/bad_obj_index.json";
  auto [line, column] = positionIn(file, "\"bad_index.obj\"");
  ASSERT_GT(line, 0);
  std::string m = thrown([&] { loadScene(file); });
  EXPECT_TRUE(contains(m, kTestDir + "/bad_index.obj:6:7: error: face index 5 out of range")) << m;
  EXPECT_TRUE(contains(m, "\nreferenced from " + located(file, line, column))) << m;
}

TEST(SceneErrors, MissingSpectrumFileIsLocatedAtTheMaterialValue) {
  std::string m = parseError(scene(R"("materials": {"m": {"type": "lambert", "kd": "foo.spd"}},)"));
  EXPECT_TRUE(contains(m, located(kSceneFile, 2, 46) +
                              ": error: spectrum file 'foo.spd' not found (resolved to " +
                              kTestDir + "/foo.spd)"))
      << m;
}

TEST(SceneErrors, ReflectanceAboveOneIsRejectedWithItsMaximum) {
  std::string m = parseError(scene(R"("materials": {"m": {"type": "lambert", "kd": 1.2}},)"));
  EXPECT_TRUE(contains(
      m, located(kSceneFile, 2, 46) + ": error: kd exceeds 1 at some wavelength (max 1.2)"))
      << m;
  std::string d65 = parseError(scene(R"("materials": {"m": {"type": "lambert", "kd": "d65"}},)"));
  EXPECT_TRUE(contains(d65, "kd exceeds 1 at some wavelength")) << d65;
  EXPECT_NO_THROW(parse(scene(R"("materials": {"m": {"type": "lambert", "kd": 1}},)")));
}

TEST(SceneErrors, PhongKdPlusKsAboveOneViolatesEnergyConservation) {
  std::string m = parseError(scene(
      R"("materials": {"m": {"type": "phong", "kd": 0.6, "ks": [[400, 0.3], [700, 0.5]], "n": 20}},)"));
  EXPECT_TRUE(
      contains(m, located(kSceneFile, 2, 55) + ": error: phong kd + ks exceeds 1 at 700 nm"))
      << m;
  EXPECT_NO_THROW(
      parse(scene(R"("materials": {"m": {"type": "phong", "kd": 0.6, "ks": 0.4, "n": 20}},)")));
  std::string n =
      parseError(scene(R"("materials": {"m": {"type": "phong", "kd": 0.1, "ks": 0.1, "n": -1}},)"));
  EXPECT_TRUE(contains(n, "phong exponent n -1 must be >= 0")) << n;
}

TEST(SceneErrors, UnknownMaterialListsTheDefinedOnes) {
  std::string m = parseError(scene(R"("materials": {"red": {"type": "lambert", "kd": 0.5},
                                                     "blue": {"type": "lambert", "kd": 0.2}},
"shapes": [{"type": "sphere", "radius": 1, "material": "green"}],)"));
  EXPECT_TRUE(contains(m, located(kSceneFile, 4, 56) +
                              ": error: unknown material 'green'; defined materials: red, blue"))
      << m;
}

TEST(SceneErrors, ShapeNeedsAMaterialOrAnEmission) {
  std::string m = parseError(scene(R"("shapes": [{"type": "sphere", "radius": 1}],)"));
  EXPECT_TRUE(contains(m, located(kSceneFile, 2, 12) + ": error: shape 0 (sphere) has neither"))
      << m;
  SceneDescription s =
      parse(scene(R"("shapes": [{"type": "sphere", "radius": 1, "emission": {"spectrum": 1}}],)"));
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].material, -1);
}

TEST(SceneErrors, OutOfRangeSettingsAreLocatedAtTheValue) {
  std::string radius = parseError(
      scene(R"("shapes": [{"type": "sphere", "radius": 0, "emission": {"spectrum": 1}}],)"));
  EXPECT_TRUE(contains(radius, located(kSceneFile, 2, 41) + ": error: sphere radius 0")) << radius;
  std::string fov = parseError("{\"camera\": {\"fov\": 180}}");
  EXPECT_TRUE(contains(fov, located(kSceneFile, 1, 20) + ": error: fov 180")) << fov;
  std::string res = parseError("{\"camera\": {\"fov\": 40, \"resolution\": [640, 0]}}");
  EXPECT_TRUE(contains(res, located(kSceneFile, 1, 44) + ": error: resolution height 0")) << res;
  std::string spp = parseError(scene(R"("render": {"spp": 0},)"));
  EXPECT_TRUE(contains(spp, located(kSceneFile, 2, 19) + ": error: ")) << spp;
  std::string rep = parseError(scene(R"("render": {"representation": "full:0"},)"));
  EXPECT_TRUE(contains(rep, located(kSceneFile, 2, 30) + ": error: representation 'full:0'"))
      << rep;
  std::string unknown = parseError(scene(R"("render": {"representation": "spectral"},)"));
  EXPECT_TRUE(contains(unknown, "unknown representation 'spectral'")) << unknown;
}

TEST(SceneErrors, CameraLensAndFovAreExclusive) {
  std::string both =
      parseError("{\"camera\": {\"fov\": 40, \"focal_length\": 35, \"film_size\": 24}}");
  EXPECT_TRUE(contains(both, "either 'fov' or 'focal_length'")) << both;
  std::string film = parseError("{\"camera\": {\"focal_length\": 35}}");
  EXPECT_TRUE(contains(film, "'focal_length' needs 'film_size'")) << film;
  SceneDescription s = parse(
      "{\"camera\": {\"focal_length\": 50, \"film_size\": [36, 24], \"resolution\": [300, 200]}}");
  EXPECT_NEAR(s.camera.verticalFovDegrees, 2.0 * std::atan(12.0 / 50.0) * 180.0 / M_PI, 1e-4);
}

// One vertex at (1, 0, 0) of a small triangle list, through the given transform.
Vec3 transformedPoint(const std::string& transform) {
  SceneDescription s = parse(scene(R"("shapes": [{"type": "triangles",
      "positions": [[1, 0, 0], [1, 1, 0], [1, 0, 1]], "indices": [[0, 1, 2]],
      "emission": {"spectrum": 1}, "transform": )" +
                                   transform + "}],"));
  return s.shapes.at(0).mesh.positions.at(0);
}

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(SceneTransform, StepsApplyInTheOrderListed) {
  const std::string translate = R"({"translate": [1, 0, 0]})";
  const std::string rotate = R"({"rotate": {"axis": [0, 0, 1], "angle": 90}})";
  // (1,0,0) + (1,0,0) = (2,0,0), then 90 degrees about +z counter-clockwise: (0,2,0).
  expectNear(transformedPoint("[" + translate + ", " + rotate + "]"), Vec3(0, 2, 0));
  // The other order: (0,1,0), then + (1,0,0).
  expectNear(transformedPoint("[" + rotate + ", " + translate + "]"), Vec3(1, 1, 0));
}

TEST(SceneTransform, ScaleAndRowMajorMatrix) {
  expectNear(transformedPoint(R"([{"scale": [2, 3, 4]}])"), Vec3(2, 0, 0));
  expectNear(transformedPoint(R"([{"scale": 3}, {"translate": [0, 1, 0]}])"), Vec3(3, 1, 0));
  // Translation in the last column of a row-major matrix.
  expectNear(transformedPoint(R"([{"matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]}])"),
             Vec3(6, 6, 7));
  std::string singular = parseError(scene(R"("shapes": [{"type": "triangles",
      "positions": [[1, 0, 0], [1, 1, 0], [1, 0, 1]], "indices": [[0, 1, 2]],
      "emission": {"spectrum": 1}, "transform": [{"scale": [1, 0, 1]}]}],)"));
  EXPECT_TRUE(contains(singular, "scale 0 flattens the shape")) << singular;
  std::string two = parseError(scene(R"("shapes": [{"type": "sphere", "radius": 1,
      "emission": {"spectrum": 1}, "transform": [{"scale": 2, "translate": [1, 0, 0]}]}],)"));
  EXPECT_TRUE(contains(two, "has both 'scale' and 'translate'")) << two;
}

TEST(SceneTransform, SphereTakesSimilaritiesOnly) {
  SceneDescription s = parse(scene(R"("shapes": [{"type": "sphere", "center": [1, 0, 0],
      "radius": 1, "emission": {"spectrum": 1},
      "transform": [{"scale": 2}, {"rotate": {"axis": [0, 1, 0], "angle": 90}}]}],)"));
  expectNear(s.shapes[0].center, Vec3(0, 0, -2));
  EXPECT_NEAR(s.shapes[0].radius, 2.0f, 1e-5f);
  std::string m = parseError(scene(R"("shapes": [{"type": "sphere", "radius": 1,
      "emission": {"spectrum": 1}, "transform": [{"scale": [1, 2, 1]}]}],)"));
  EXPECT_TRUE(contains(m, "a sphere's transform may only rotate, translate and scale uniformly"))
      << m;
}

TEST(SceneShapes, ObjLoadsRelativeToTheSceneFileAndIsTransformed) {
  SceneDescription s = loadScene(kTestDir + "/obj_mesh.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  const TriangleMesh& mesh = s.shapes[0].mesh;
  EXPECT_EQ(mesh.triangleCount(), 4u);
  EXPECT_EQ(mesh.shading, ShadingMode::Flat);
  float maxX = -1e30f;
  for (const Vec3& p : mesh.positions) maxX = std::max(maxX, p.x);
  EXPECT_NEAR(maxX, 12.0f, 1e-5f);  // vertex (1,0,0) scaled by 2, then moved by 10
  EXPECT_EQ(s.camera.width, 32);
  EXPECT_EQ(s.camera.height, 24);
}

TEST(SceneShapes, TriangleIndicesAndNormalsAreChecked) {
  std::string m = parseError(scene(R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 3]],
      "emission": {"spectrum": 1}}],)"));
  EXPECT_TRUE(contains(m, located(kSceneFile, 3, 74) + ": error: vertex index 3 is out of range"))
      << m;
  SceneDescription s = parse(scene(R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],
      "normals": [[0, 0, 1], [0, 0, 2], [0, 0, 1]], "emission": {"spectrum": 1}}],)"));
  const TriangleMesh& mesh = s.shapes[0].mesh;
  EXPECT_EQ(mesh.shading, ShadingMode::Phong);  // the default when normals are given
  EXPECT_NEAR(mesh.normals[1].z, 1.0f, 1e-6f);
}

TEST(SceneShapes, TriangleUvsAreOnePerPositionAndFinite) {
  SceneDescription s = parse(scene(R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],
      "uvs": [[0, 0], [1, 0], [0, 0.5]], "emission": {"spectrum": 1}}],)"));
  ASSERT_EQ(s.shapes[0].mesh.uvs.size(), 3u);
  EXPECT_EQ(s.shapes[0].mesh.uvs[2], Vec2(0.0f, 0.5f));
  std::string m = parseError(scene(R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],
      "uvs": [[0, 0], [1, 0]], "emission": {"spectrum": 1}}],)"));
  EXPECT_TRUE(contains(m, located(kSceneFile, 4, 14) +
                              ": error: expected one [u, v] per position: 3 positions, 2 uvs"))
      << m;
  m = parseError(scene(R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],
      "uvs": [[0, 0], [1, 0], [0]], "emission": {"spectrum": 1}}],)"));
  EXPECT_TRUE(contains(m, "expected texture coordinates as [u, v]")) << m;
}

TEST(SceneLights, SpotAndDirectionalLightsAreNormalised) {
  SceneDescription s = parse(scene(R"("lights": [
    {"type": "spot", "position": [0, 2, 0], "look_at": [0, 0, 0], "intensity": 1,
     "cone_angle": 60, "falloff_angle": 45, "scale": 3},
    {"type": "directional", "direction": [0, -2, 0], "irradiance": "d65"},
    {"type": "environment", "radiance": 0.5}],)"));
  ASSERT_EQ(s.lights.size(), 3u);
  const LightDescription& spot = s.lights[0];
  EXPECT_EQ(spot.kind, LightDescription::Kind::Spot);
  expectNear(spot.direction, Vec3(0, -1, 0));
  EXPECT_NEAR(spot.cosTotalWidth, 0.5f, 1e-6f);
  EXPECT_NEAR(spot.cosFalloffStart, std::sqrt(0.5f), 1e-6f);
  EXPECT_DOUBLE_EQ(spot.spectrum->eval(500.0), 3.0);
  expectNear(s.lights[1].direction, Vec3(0, -1, 0));
  EXPECT_EQ(s.lights[2].kind, LightDescription::Kind::Environment);
}

TEST(SceneUvLight, AnyPowerBelow360nmSetsTheFlagButWithoutAResponseTheRangeStays) {
  auto withPoint = [](const std::string& spectrum) {
    return parse(scene(R"("lights": [{"type": "point", "position": [0, 1, 0], "intensity": )" +
                       spectrum + "}],"));
  };
  // The black light, daylight (4% of its power below 360 nm) and a flat spectrum emit UV;
  // a table that is zero up to 360 nm does not.
  for (const char* uv : {"\"blacklight_365\"", "\"d65\"", "100"}) {
    SceneDescription s = withPoint(uv);
    EXPECT_TRUE(s.hasUvLight) << uv;
    EXPECT_FALSE(s.needsUvRange()) << uv << ": no material responds below 360 nm";
  }
  EXPECT_FALSE(withPoint("[[300, 0], [360, 0], [400, 1], [830, 1]]").hasUvLight);
  // Area emitters count too.
  SceneDescription area = parse(scene(R"("shapes": [{"type": "sphere", "radius": 1,
      "emission": {"spectrum": "blacklight_365"}}],)"));
  EXPECT_TRUE(area.hasUvLight);
}

// A fluorescent material that responds in the UV widens the wavelength range only where a
// shape uses it: a spare definition must not make every full:STEP render pay for 300 nm.
TEST(SceneLoader, OnlyAFluorescentMaterialInUseCallsForTheUvRange) {
  const auto load = [](const char* material) {
    return parseScene(std::string(R"({"camera": {},
  "materials": {"grey": {"type": "lambert", "kd": 0.5},
                "paper": {"type": "fluorescent", "preset": "optical_brightener"}},
  "shapes": [{"type": "sphere", "radius": 1, "material": ")") +
                          material + R"("}]})",
                      "uv.json");
  };
  EXPECT_TRUE(load("paper").hasUvResponse);
  EXPECT_FALSE(load("grey").hasUvResponse);
}

// A material no shape uses (directly or through a mix a shape uses) is named at its key: most
// often a typo in a shape's "material". The mix's parts count as used.
TEST(SceneWarnings, AMaterialNoShapeUsesIsNamedAtItsKey) {
  SceneDescription s = parseScene(R"({"camera": {},
  "materials": {"a": {"type": "lambert", "kd": 0.2}, "b": {"type": "lambert", "kd": 0.9},
    "m": {"type": "mix", "materials": ["a", "b"], "weight": 0.5},
    "spare": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})",
                                  "unused.json");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "unused.json:4:5: material 'spare' is defined but no shape uses it");
}

// A matrix can return no more energy than it receives and still reradiate more photons
// than it absorbs: at 400 nm it reflects 0.1 and moves 0.9 to 500 nm (energy 1.0), which is
// 0.9 x 500/400 = 1.125 photons for 0.9 absorbed, a yield of 1.25. It renders as given, and
// is named at its material.
TEST(SceneWarnings, AMatrixWithAQuantumYieldAboveOneIsNamedAtItsMaterial) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/qy.bfc") << "h1\nh2\nh3\nh4\nh5\nh6\nh7\nh8\nh9\nh10\n"
                                    "400\t500\t50\t3\t400\t50\nr:c:\t400\t450\t500\n"
                                    "400\t0.1\t0\t0\n450\t0\t0.5\t0\n500\t0.9\t0\t0.5\nEOD\n";
  SceneDescription s = parseScene(R"({"camera": {},
  "materials": {"m": {"type": "fluorescent", "matrix": "qy.bfc"}},
  "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})",
                                  dir + "/qy.json");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("qy.json:2:17: material 'm': its reradiation matrix 'qy.bfc' has a "
                               "quantum yield of 1.25 at 400 nm excitation"),
            std::string::npos)
      << s.warnings[0];
}

// Offsets scale with the geometry down to ~1e-8 units; below, single precision loses light,
// which is said at the shapes, and only there.
TEST(SceneWarnings, AScenesShapesSpanningLessThan1e8UnitsAreNamed) {
  const char* tiny = R"({"camera": {"position": [0, 0, -1e-9]},
  "shapes": [{"type": "sphere", "radius": 1e-9, "emission": {"spectrum": 1}}]})";
  SceneDescription s = parseScene(tiny, "tiny.json");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("tiny.json:2:13: the scene's shapes span 3.4641e-09 units: below "
                               "1e-8 units"),
            std::string::npos)
      << s.warnings[0];
  SceneDescription small = parseScene(R"({"camera": {"position": [0, 0, -1e-7]},
  "shapes": [{"type": "sphere", "radius": 1e-7, "emission": {"spectrum": 1}}]})",
                                      "small.json");
  EXPECT_TRUE(small.warnings.empty());
}

}  // namespace
}  // namespace prisme
