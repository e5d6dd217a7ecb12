// Each supported directive against the JSON values it must produce, and the report of what
// is not supported.
#include <gtest/gtest.h>

#include <cmath>

#include "pbrt_test_support.h"
#include "scene/scene_loader.h"
#include "scene/spectrum_value.h"
#include "spectral/cie.h"

namespace prisme::pbrt {
namespace {

using testing::convert;
using testing::Converted;
using testing::errorOf;
using testing::kCamera;
using testing::num;

std::string world(const std::string& body) {
  return std::string(kCamera) + body;
}

// pbrt-v4 takes rendering options only before WorldBegin, and one WorldBegin.
TEST(PbrtDirectives, RenderingOptionsAfterWorldBeginAndASecondWorldBeginAreLocatedErrors) {
  for (const char* d : {"Film \"rgb\" \"integer xresolution\" 32", "Sampler \"halton\"",
                        "Integrator \"path\"", "PixelFilter \"box\""}) {
    const std::string e = errorOf(world(std::string(d) + "\n"));
    EXPECT_NE(e.find("test.pbrt:5:1: error: "), std::string::npos) << d << ": " << e;
    EXPECT_NE(e.find("after WorldBegin; pbrt places it before"), std::string::npos) << e;
  }
  const std::string twice = errorOf(world("WorldBegin\n"));
  EXPECT_NE(twice.find("test.pbrt:5:1: error: a second WorldBegin"), std::string::npos) << twice;
}

TEST(PbrtDirectives, FilmSamplerIntegratorAndFilterBecomeRenderSettings) {
  Converted c = convert(
      "Film \"rgb\" \"integer xresolution\" 320 \"integer yresolution\" 240 "
      "\"string filename\" \"out.exr\"\nSampler \"zsobol\" \"integer pixelsamples\" 64\n"
      "Integrator \"volpath\" \"integer maxdepth\" 7\n"
      "PixelFilter \"gaussian\" \"float xradius\" 2 \"float yradius\" 2 \"float sigma\" 0.7\n"
      "Camera \"perspective\"\n");
  const json::Value& cam = *c.root().find("camera");
  EXPECT_EQ(num(*cam.find("resolution"), 0), 320);
  EXPECT_EQ(num(*cam.find("resolution"), 1), 240);
  EXPECT_EQ(cam.find("filter")->find("type")->asString(), "gaussian");
  EXPECT_DOUBLE_EQ(cam.find("filter")->find("radius")->asNumber(), 2.0);
  EXPECT_DOUBLE_EQ(cam.find("filter")->find("sigma")->asNumber(), 0.7);
  const json::Value& render = *c.root().find("render");
  EXPECT_EQ(render.find("spp")->asNumber(), 64);
  EXPECT_EQ(render.find("max_depth")->asNumber(), 7);
  EXPECT_EQ(render.find("integrator")->asString(), "path");
  EXPECT_TRUE(c.conversion.warnings.empty()) << c.warnings();
  ASSERT_EQ(c.conversion.notes.size(), 1u);
  EXPECT_NE(c.conversion.notes[0].find("test.pbrt:1:64: note: the film's filename"),
            std::string::npos)
      << c.conversion.notes[0];
}

TEST(PbrtDirectives, MitchellAndBoxFiltersKeepTheirParameters) {
  Converted m = convert("PixelFilter \"mitchell\" \"float B\" 0.5 \"float C\" 0.25\n");
  const json::Value& f = *m.root().find("camera")->find("filter");
  EXPECT_DOUBLE_EQ(f.find("radius")->asNumber(), 2.0);
  EXPECT_DOUBLE_EQ(f.find("b")->asNumber(), 0.5);
  EXPECT_DOUBLE_EQ(f.find("c")->asNumber(), 0.25);
  Converted b = convert("PixelFilter \"box\"\n");
  EXPECT_DOUBLE_EQ(b.root().find("camera")->find("filter")->find("radius")->asNumber(), 0.5);
}

TEST(PbrtDirectives, TriangleMeshKeepsPositionsIndicesAndNormals) {
  Converted c = convert(
      world("Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 1 1 0 0 1 0] \"integer indices\" "
            "[0 1 2 0 2 3] \"normal N\" [0 0 2 0 0 1 0 0 1 0 0 1]\n"));
  const json::Value& s = c.shape(0);
  EXPECT_EQ(s.find("type")->asString(), "triangles");
  EXPECT_EQ(s.find("positions")->size(), 4u);
  EXPECT_EQ(num((*s.find("positions"))[2], 1), 1.0);
  EXPECT_EQ(s.find("indices")->size(), 2u);
  EXPECT_DOUBLE_EQ(num((*s.find("normals"))[0], 2), 1.0);  // normalised
  EXPECT_EQ(s.find("material")->asString(), "pbrt_default");
  EXPECT_EQ(c.material("pbrt_default").find("kd")->asNumber(), 0.5);
}

TEST(PbrtDirectives, TriangleMeshUvsBecomeTheShapesUvsAndLoadOntoTheMesh) {
  Converted c = convert(
      world("Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 1 1 0 0 1 0] \"integer indices\" "
            "[0 1 2 0 2 3] \"point2 uv\" [0 0 1 0 1 1 0.25 0.75]\n"));
  const json::Value& uvs = *c.shape(0).find("uvs");
  ASSERT_EQ(uvs.size(), 4u);
  EXPECT_EQ(num(uvs[3], 0), 0.25);
  EXPECT_EQ(num(uvs[3], 1), 0.75);
  EXPECT_TRUE(c.conversion.warnings.empty()) << c.warnings();
  SceneDescription scene = parseScene(c.conversion.json, "test.json");
  ASSERT_EQ(scene.shapes[0].mesh.uvs.size(), 4u);
  EXPECT_EQ(scene.shapes[0].mesh.uvs[3], Vec2(0.25f, 0.75f));
  std::string e =
      errorOf(world("Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 1 1 0] \"integer indices\" "
                    "[0 1 2] \"point2 uv\" [0 0 1 0]\n"));
  EXPECT_NE(e.find("expected one uv per vertex: 3 vertices, 2 uvs"), std::string::npos) << e;
}

TEST(PbrtDirectives, BilinearPatchBecomesTwoTrianglesWithItsNormal) {
  Converted c = convert(world("Shape \"bilinearmesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"));
  const json::Value& idx = *c.shape(0).find("indices");
  ASSERT_EQ(idx.size(), 2u);
  // p00 p10 p11 and p00 p11 p01: both wound like dp/du x dp/dv = +z.
  EXPECT_EQ(num(idx[0], 0), 0);
  EXPECT_EQ(num(idx[0], 1), 1);
  EXPECT_EQ(num(idx[0], 2), 3);
  EXPECT_EQ(num(idx[1], 1), 3);
  EXPECT_EQ(num(idx[1], 2), 2);
}

TEST(PbrtDirectives, PlyMeshBecomesAMeshFileRelativeToTheDocument) {
  Conversion c = convertText(std::string(kCamera) +
                                 "Shape \"plymesh\" \"string filename\" "
                                 "\"geometry/bunny.ply\"\n",
                             "scenes/bunny/scene.pbrt", "scenes/out/bunny.json");
  EXPECT_NE(c.json.find("{\"type\": \"mesh\", \"file\": \"../bunny/geometry/bunny.ply\""),
            std::string::npos)
      << c.json;
}

TEST(PbrtDirectives, MeshIndicesOutOfRangeAreLocated) {
  std::string e =
      errorOf(world("Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0]\n"
                    "  \"integer indices\" [0 1 3]\n"));
  EXPECT_NE(e.find("test.pbrt:6:3: error: vertex index 3 is out of range"), std::string::npos) << e;
}

TEST(PbrtDirectives, DiffuseAndNamedMaterials) {
  Converted c = convert(world(
      "MakeNamedMaterial \"red\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.8 0.1 0.1]\n"
      "NamedMaterial \"red\"\nShape \"sphere\"\n"));
  EXPECT_EQ(c.material("red").find("type")->asString(), "lambert");
  EXPECT_DOUBLE_EQ(num(*c.material("red").find("kd"), 0), 0.8);
  EXPECT_EQ(c.shape(0).find("material")->asString(), "red");
}

TEST(PbrtDirectives, ConductorNamedSpectraAndRoughnessRemapping) {
  Converted c = convert(world(
      "MakeNamedMaterial \"cu\" \"string type\" \"conductor\" \"spectrum eta\" \"metal-Cu-eta\" "
      "\"spectrum k\" \"metal-Cu-k\"\n"
      "MakeNamedMaterial \"au\" \"string type\" \"conductor\" \"spectrum eta\" \"metal-Au-eta\" "
      "\"spectrum k\" \"metal-Au-k\" \"float roughness\" 0.04\n"
      "MakeNamedMaterial \"aniso\" \"string type\" \"conductor\" \"float uroughness\" 0.1 "
      "\"float vroughness\" 0.3 \"bool remaproughness\" false\n"));
  EXPECT_EQ(c.material("cu").find("type")->asString(), "conductor");
  EXPECT_EQ(c.material("cu").find("metal")->asString(), "copper");
  const json::Value& au = c.material("au");
  EXPECT_EQ(au.find("type")->asString(), "cook_torrance");
  EXPECT_EQ(au.find("metal")->asString(), "gold");
  EXPECT_EQ(au.find("fresnel")->asString(), "conductor");
  EXPECT_EQ(au.find("distribution")->asString(), "ggx");
  EXPECT_DOUBLE_EQ(au.find("roughness")->asNumber(), 0.2);  // sqrt(0.04)
  const json::Value& aniso = *c.material("aniso").find("roughness");
  EXPECT_DOUBLE_EQ(num(aniso, 0), 0.1);
  EXPECT_DOUBLE_EQ(num(aniso, 1), 0.3);
  EXPECT_EQ(c.material("aniso").find("metal")->asString(), "copper");  // pbrt's default
}

TEST(PbrtDirectives, DielectricEtaAndRoughness) {
  Converted c = convert(
      world("MakeNamedMaterial \"water\" \"string type\" \"dielectric\" \"float eta\" 1.33\n"
            "MakeNamedMaterial \"frosted\" \"string type\" \"dielectric\" \"spectrum eta\" "
            "\"glass-BK7\" \"float roughness\" 0.01\n"));
  EXPECT_DOUBLE_EQ(c.material("water").find("eta")->asNumber(), 1.33);
  EXPECT_EQ(c.material("water").find("roughness"), nullptr);
  EXPECT_EQ(c.material("frosted").find("eta")->asString(), "bk7");
  EXPECT_DOUBLE_EQ(c.material("frosted").find("roughness")->asNumber(), 0.1);
  EXPECT_EQ(c.material("frosted").find("distribution")->asString(), "ggx");
}

TEST(PbrtDirectives, CoatedDiffuseIsAMicrofacetLobeOverTheBaseWithinTheEnergyBound) {
  Converted c =
      convert(world("MakeNamedMaterial \"paint\" \"string type\" \"coateddiffuse\" "
                    "\"float reflectance\" 0.6 \"float roughness\" 0.01\n"));
  const json::Value& m = c.material("paint");
  EXPECT_EQ(m.find("type")->asString(), "cook_torrance");
  EXPECT_DOUBLE_EQ(m.find("kd")->asNumber(), 0.6);
  EXPECT_NEAR(m.find("ks")->asNumber(), 0.4, 1e-5);
  EXPECT_LE(m.find("ks")->asNumber() + 0.6, 1.0);
  EXPECT_EQ(m.find("fresnel")->asString(), "dielectric");
  EXPECT_DOUBLE_EQ(m.find("roughness")->asNumber(), 0.1);
}

TEST(PbrtDirectives, MixAmountIsTheShareOfTheSecondMaterial) {
  Converted c = convert(
      world("MakeNamedMaterial \"a\" \"string type\" \"diffuse\"\n"
            "MakeNamedMaterial \"b\" \"string type\" \"conductor\"\n"
            "MakeNamedMaterial \"ab\" \"string type\" \"mix\" \"string materials\" [\"a\" \"b\"] "
            "\"float amount\" 0.25\n"));
  const json::Value& m = c.material("ab");
  EXPECT_EQ(m.find("type")->asString(), "mix");
  EXPECT_EQ((*m.find("materials"))[1].asString(), "b");
  EXPECT_DOUBLE_EQ(m.find("weight")->asNumber(), 0.75);
}

TEST(PbrtDirectives, InterfaceShapesAreLeftOutUnlessTheyEmit) {
  Converted c = convert(
      world("Material \"interface\"\nShape \"sphere\"\nAttributeBegin\n"
            "AreaLightSource \"diffuse\" \"rgb L\" [2 2 2]\nShape \"sphere\"\nAttributeEnd\n"));
  ASSERT_EQ(c.root().find("shapes")->size(), 1u);
  EXPECT_EQ(c.shape(0).find("material"), nullptr);
  EXPECT_DOUBLE_EQ(num(*c.shape(0).find("emission")->find("spectrum"), 0), 2.0);
}

TEST(PbrtDirectives, AreaLightBecomesEmissionWithScaleAndSides) {
  Converted c =
      convert(world("AreaLightSource \"diffuse\" \"rgb L\" [1 2 3] \"float scale\" 4 "
                    "\"bool twosided\" true\nShape \"sphere\"\n"));
  const json::Value& e = *c.shape(0).find("emission");
  EXPECT_DOUBLE_EQ(num(*e.find("spectrum"), 2), 3.0);
  EXPECT_DOUBLE_EQ(e.find("scale")->asNumber(), 4.0);
  EXPECT_TRUE(e.find("two_sided")->asBool());
  EXPECT_EQ(c.shape(0).find("material")->asString(), "pbrt_default");
}

TEST(PbrtDirectives, ANonRgbLightSpectrumIsNormalisedToUnitLuminanceAsPbrtV4Does) {
  Converted c = convert(world("LightSource \"point\" \"blackbody I\" 3000 \"float scale\" 2\n"));
  const json::Value& l = c.light(0);
  EXPECT_DOUBLE_EQ(l.find("intensity")->find("blackbody")->asNumber(), 3000.0);
  std::unique_ptr<json::Document> bb = json::Document::parse("{\"blackbody\": 3000}");
  double y = spectrumToXyz(*parseSpectrum(bb->root(), SpectrumRole::Emission)).y;
  EXPECT_NEAR(l.find("scale")->asNumber() * y, 2.0, 1e-9);
  // RGB keeps its own luminance: pbrt-v4 normalises only its illuminant factor, prisme's
  // RGB white already has luminance 1.
  Converted rgb = convert(world("LightSource \"point\" \"rgb I\" [5 5 5]\n"));
  EXPECT_EQ(rgb.light(0).find("scale"), nullptr);
}

TEST(PbrtDirectives, PointSpotAndDistantLightsArePlacedByTheCtm) {
  Converted c = convert(world(
      "Translate 0 1 0\nLightSource \"point\" \"point3 from\" [1 0 0] \"rgb I\" [1 1 1]\n"
      "LightSource \"spot\" \"point3 from\" [0 0 0] \"point3 to\" [0 0 2] \"float coneangle\" 40 "
      "\"float conedelta\" 10\n"
      "LightSource \"distant\" \"point3 from\" [0 2 0] \"point3 to\" [0 0 0] \"rgb L\" [3 3 3]\n"));
  EXPECT_DOUBLE_EQ(num(*c.light(0).find("position"), 1), 1.0);
  EXPECT_DOUBLE_EQ(num(*c.light(0).find("position"), 0), 1.0);
  EXPECT_EQ(c.light(1).find("type")->asString(), "spot");
  EXPECT_DOUBLE_EQ(num(*c.light(1).find("direction"), 2), 1.0);
  EXPECT_DOUBLE_EQ(c.light(1).find("cone_angle")->asNumber(), 40.0);
  EXPECT_DOUBLE_EQ(c.light(1).find("falloff_angle")->asNumber(), 30.0);
  EXPECT_EQ(c.light(2).find("type")->asString(), "directional");
  EXPECT_DOUBLE_EQ(num(*c.light(2).find("direction"), 1), -1.0);  // the way the light travels
}

TEST(PbrtDirectives, PointLightPowerIsSpreadOverTheSphere) {
  Converted c = convert(world("LightSource \"point\" \"rgb I\" [1 1 1] \"float power\" 100\n"));
  EXPECT_NEAR(c.light(0).find("scale")->asNumber(), 100.0 / (4.0 * M_PI), 1e-12);
}

TEST(PbrtDirectives, ConstantInfiniteLightIsAConstantEnvironment) {
  Converted c = convert(world("LightSource \"infinite\" \"rgb L\" [0.5 0.6 0.7]\n"));
  EXPECT_EQ(c.light(0).find("type")->asString(), "environment");
  EXPECT_DOUBLE_EQ(num(*c.light(0).find("radiance"), 1), 0.6);
}

TEST(PbrtDirectives, SpectraInlineNamedAndFromFiles) {
  Converted c = convert(world(
      "MakeNamedMaterial \"t\" \"string type\" \"diffuse\" \"spectrum reflectance\" "
      "[400 0.1 700 0.9]\n"
      "MakeNamedMaterial \"f\" \"string type\" \"diffuse\" \"spectrum reflectance\" \"paint.spd\"\n"
      "AreaLightSource \"diffuse\" \"spectrum L\" \"stdillum-D65\"\nShape \"sphere\"\n"));
  const json::Value& table = *c.material("t").find("kd");
  EXPECT_DOUBLE_EQ(num(table[1], 0), 700.0);
  EXPECT_DOUBLE_EQ(num(table[1], 1), 0.9);
  EXPECT_EQ(c.material("f").find("kd")->find("file")->asString(), "../paint.spd");
  EXPECT_EQ(c.shape(0).find("emission")->find("spectrum")->asString(), "d65");
}

TEST(PbrtDirectives, TexturesUseTheSharedTextureSyntax) {
  Conversion c = convertText(
      std::string(kCamera) +
          "Texture \"wood\" \"spectrum\" \"imagemap\" \"string filename\" \"tex/wood.png\" "
          "\"float uscale\" 4 \"float vscale\" 2 \"string filter\" \"point\"\n"
          "Texture \"dim\" \"spectrum\" \"scale\" \"texture tex\" \"wood\" \"float scale\" 0.5\n"
          "Texture \"check\" \"spectrum\" \"checkerboard\" \"rgb tex1\" [1 0 0] \"rgb tex2\" "
          "[0 0 1] \"float uscale\" 8 \"float vscale\" 8\n"
          "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"texture reflectance\" \"dim\"\n"
          "MakeNamedMaterial \"b\" \"string type\" \"diffuse\" \"texture reflectance\" \"check\"\n",
      "test.pbrt", "test.json");
  EXPECT_NE(c.json.find("\"kd\": {\"texture\": \"tex/wood.png\", \"uv_scale\": [4, 2], \"wrap\": "
                        "\"repeat\", \"filter\": \"nearest\", \"scale\": 0.5}"),
            std::string::npos)
      << c.json;
  EXPECT_NE(c.json.find("\"kd\": {\"checkerboard\": [[1, 0, 0], [0, 0, 1]], \"uv_scale\": [8, 8]}"),
            std::string::npos)
      << c.json;
}

TEST(PbrtDirectives, UnsupportedFeaturesAreReportedOnceWithTheirLocation) {
  Converted c =
      convert(world("Shape \"disk\"\nShape \"disk\"\n"
                    "Shape \"sphere\" \"float zmin\" -0.5\n"));
  ASSERT_EQ(c.conversion.warnings.size(), 2u) << c.warnings();
  EXPECT_NE(c.conversion.warnings[0].find(
                "test.pbrt:5:1: warning: Shape \"disk\" is not supported by the importer; skipped"),
            std::string::npos)
      << c.warnings();
  EXPECT_NE(c.conversion.warnings[0].find("(and 1 more like it)"), std::string::npos);
  EXPECT_NE(c.conversion.warnings[1].find("test.pbrt:7:16: warning: parameter 'float zmin' of "
                                          "Shape \"sphere\" is not supported"),
            std::string::npos)
      << c.warnings();
  EXPECT_EQ(c.root().find("shapes")->size(), 1u);
}

TEST(PbrtDirectives, StrictRefusesAnyUnsupportedFeature) {
  std::string e = errorOf(world("Shape \"cylinder\"\n"), ConvertOptions{true});
  // Under --strict the feature is an error at its place (the message starts with it).
  EXPECT_EQ(e.find("test.pbrt:5:1: error: Shape \"cylinder\" is not supported"), 0u) << e;
  EXPECT_EQ(e.find("warning"), std::string::npos) << e;
  EXPECT_NE(e.find("--strict: 1 unsupported feature reported above; nothing converted"),
            std::string::npos)
      << e;
  EXPECT_EQ(errorOf(world("Shape \"sphere\"\n"), ConvertOptions{true}), "");
}

TEST(PbrtDirectives, WithoutSamplerOrIntegratorPbrtsDefaultsAreWritten) {
  Converted c = convert("WorldBegin\n");
  const json::Value& render = *c.root().find("render");
  EXPECT_EQ(render.find("spp")->asNumber(), 16);
  EXPECT_EQ(render.find("max_depth")->asNumber(), 5);
  EXPECT_EQ(render.find("integrator")->asString(), "path");
}

}  // namespace
}  // namespace prisme::pbrt
