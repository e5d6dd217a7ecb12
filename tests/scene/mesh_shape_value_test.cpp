// Mesh files that bring materials, through the scene loader: OBJ with MTL and glTF 2.0
// materials map onto prisme's models, one shape per material; the scene's "material"
// overrides the file's; broken references are located errors; an MTL material renders
// like the same material written in the scene.
#include "scene/mesh_shape_value.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/scene_error.h"
#include "../textures/texture_files.h"
#include "core/error.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"
#include "textures/tile_cache.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() /
                 ("prisme_mesh_shape_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Four unit squares side by side along x, one per material.
const char* kObj = R"(mtllib four.mtl
v 0 0 0
v 1 0 0
v 2 0 0
v 3 0 0
v 4 0 0
v 0 1 0
v 1 1 0
v 2 1 0
v 3 1 0
v 4 1 0
usemtl clay
f 1 2 7 6
usemtl plastic
f 2 3 8 7
usemtl chrome
f 3 4 9 8
usemtl glass
f 4 5 10 9
)";

const char* kMtl = R"(newmtl clay
Kd 0.5 0.25 0.75
illum 1
newmtl plastic
Kd 0.5 0.5 0.5
Ks 0.25 0.25 0.25
Ns 50
illum 2
newmtl chrome
Ks 0.75 0.75 0.75
illum 3
newmtl glass
Ni 1.25
illum 7
)";

std::string scene(const std::string& shapes, const std::string& materials = "") {
  return R"({"camera": {"position": [2, 0.5, 3], "look_at": [2, 0.5, 0], "fov": 50,
                       "resolution": [16, 8]},
  "render": {"spp": 4, "seed": 1, "representation": "rgb"},
  "materials": {)" +
         materials + R"(},
  "shapes": [)" +
         shapes + R"(],
  "lights": [{"type": "point", "position": [2, 0.5, 2], "intensity": 3}]})";
}

Vec3d rgbOf(const CurvePtr& c) {
  return c && c->sourceRgb() ? *c->sourceRgb() : Vec3d(-1.0);
}

std::string errorOf(const std::string& text, const std::string& file) {
  return testing::sceneErrorOf(text, file);
}

TEST(MeshShapeValue, ObjMtlMaterialsBecomeOneShapePerMaterialWithTheMappedModels) {
  fs::path dir = tempDir();
  write(dir / "four.obj", kObj);
  write(dir / "four.mtl", kMtl);
  SceneDescription s =
      parseScene(scene(R"({"type": "obj", "file": "four.obj"})"), (dir / "s.json").string());
  ASSERT_EQ(s.shapes.size(), 4u);
  ASSERT_EQ(s.materials.size(), 4u);
  const MaterialDescription* byName[4];
  const char* names[4] = {"four.obj:clay", "four.obj:plastic", "four.obj:chrome", "four.obj:glass"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.shapes[i].mesh.triangleCount(), 2u);
    byName[i] = &s.materials[s.shapes[i].material];
    EXPECT_EQ(byName[i]->name, names[i]);
    // Each square keeps its place: material i covers x in [i, i + 1].
    for (const Vec3& p : s.shapes[i].mesh.positions) {
      EXPECT_GE(p.x, float(i));
      EXPECT_LE(p.x, float(i + 1));
    }
  }
  EXPECT_EQ(byName[0]->type, MaterialType::Lambert);
  EXPECT_EQ(rgbOf(byName[0]->kd), Vec3d(0.5, 0.25, 0.75));
  EXPECT_EQ(byName[1]->type, MaterialType::BlinnPhong);
  EXPECT_EQ(rgbOf(byName[1]->kd), Vec3d(0.5));
  EXPECT_EQ(rgbOf(byName[1]->ks), Vec3d(0.25));
  EXPECT_EQ(byName[1]->exponent, 50.0f);
  EXPECT_EQ(byName[2]->type, MaterialType::Mirror);
  EXPECT_EQ(rgbOf(byName[2]->reflectance), Vec3d(0.75));
  EXPECT_EQ(byName[3]->type, MaterialType::Dielectric);
  EXPECT_EQ(byName[3]->eta->eval(550.0), 1.25);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(MeshShapeValue, TheScenesMaterialOverridesTheMtlAndLoadsTheObjAsBefore) {
  fs::path dir = tempDir();
  write(dir / "four.obj", kObj);
  write(dir / "four.mtl", kMtl);
  SceneDescription s =
      parseScene(scene(R"({"type": "obj", "file": "four.obj", "material": "grey"})",
                       R"("grey": {"type": "lambert", "kd": 0.5})"),
                 (dir / "s.json").string());
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.shapes[0].mesh.triangleCount(), 8u);
}

TEST(MeshShapeValue, KdPlusKsAboveOneIsScaledDownWithAWarning) {
  fs::path dir = tempDir();
  write(dir / "q.obj", "mtllib q.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl shiny\nf 1 2 3\n");
  write(dir / "q.mtl", "newmtl shiny\nKd 0.75 0.75 0.75\nKs 0.5 0.5 0.5\nNs 10\nillum 2\n");
  SceneDescription s =
      parseScene(scene(R"({"type": "obj", "file": "q.obj"})"), (dir / "s.json").string());
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_NEAR(rgbOf(s.materials[0].kd).x, 0.6, 1e-7);  // 0.75 / 1.25, in float
  EXPECT_NEAR(rgbOf(s.materials[0].ks).x, 0.4, 1e-7);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("Kd + Ks"), std::string::npos) << s.warnings[0];
}

TEST(MeshShapeValue, AMissingMtllibIsAnErrorAtItsLineInTheObj) {
  fs::path dir = tempDir();
  write(dir / "q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nmtllib gone.mtl\nf 1 2 3\n");
  std::string m = errorOf(scene(R"({"type": "obj", "file": "q.obj"})"), (dir / "s.json").string());
  EXPECT_NE(m.find("q.obj:4:8: error: cannot read material library"), std::string::npos) << m;
  EXPECT_NE(m.find("referenced from"), std::string::npos) << m;
}

TEST(MeshShapeValue, AMeshOfAnotherExtensionIsALocatedErrorNamingTheSupportedOnes) {
  std::string m = errorOf(scene("\n{\"type\": \"mesh\", \"file\": \"bunny.obj\", \"material\": "
                                "\"grey\"}",
                                R"("grey": {"type": "lambert", "kd": 0.5})"),
                          "inline.json");
  EXPECT_NE(m.find("inline.json:6:26: error: mesh file 'bunny.obj'"), std::string::npos) << m;
  EXPECT_NE(m.find(".ply, .gltf, .glb"), std::string::npos) << m;
  EXPECT_NE(m.find("\"type\": \"obj\""), std::string::npos) << m;
  m = errorOf(scene(R"({"type": "mesh", "file": "none.ply", "material": "grey"})",
                    R"("grey": {"type": "lambert", "kd": 0.5})"),
              "inline.json");
  EXPECT_NE(m.find("mesh file 'none.ply' not found"), std::string::npos) << m;
  m = errorOf(scene(R"({"type": "mesh", "fil": "x.ply"})"), "inline.json");
  EXPECT_NE(m.find("did you mean 'file'?"), std::string::npos) << m;
  m = errorOf(scene(R"({"type": "mesh_", "file": "x.ply"})"), "inline.json");
  EXPECT_NE(m.find("unknown shape type 'mesh_'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'mesh'?"), std::string::npos) << m;
}

TEST(MeshShapeValue, GltfMaterialsMapMetalToGgxCookTorranceAndDielectricToLambert) {
  SceneDescription s =
      loadScene(std::string(PRISME_SOURCE_DIR) + "/scenes/meshes/ply_and_gltf.json");
  const MaterialDescription *gold = nullptr, *blue = nullptr;
  int goldShapes = 0, blueShapes = 0;
  for (const ShapeDescription& shape : s.shapes) {
    if (shape.material < 0) continue;
    const MaterialDescription& m = s.materials[shape.material];
    if (m.name == "blocks.gltf:gold") gold = &m, ++goldShapes;
    if (m.name == "blocks.gltf:blue") blue = &m, ++blueShapes;
    if (m.name.find("blocks.gltf:") == 0) {
      EXPECT_EQ(shape.mesh.triangleCount(), 12u);
    }
  }
  ASSERT_TRUE(gold && blue);
  EXPECT_EQ(goldShapes, 1);
  EXPECT_EQ(blueShapes, 1);
  EXPECT_EQ(gold->type, MaterialType::CookTorrance);
  EXPECT_EQ(gold->distribution, MaterialDescription::Distribution::Ggx);
  EXPECT_EQ(gold->fresnel, MaterialDescription::Fresnel::One);
  EXPECT_NEAR(gold->alphaX, 0.16f, 1e-6f);  // glTF's alpha = roughness^2
  EXPECT_NEAR(rgbOf(gold->ks).y, 0.76, 1e-6);
  EXPECT_EQ(gold->kd->eval(550.0), 0.0);
  EXPECT_EQ(blue->type, MaterialType::Lambert);
  EXPECT_NEAR(rgbOf(blue->kd).z, 0.7, 1e-6);
  EXPECT_TRUE(s.warnings.empty());
}

// A quad whose material emits and is half transparent: neither is rendered from a mesh
// file, and both are said (as MTL's Ke and d are), not dropped in silence.
TEST(MeshShapeValue, AGltfMaterialsEmissionAndAlphaAreWarnedAbout) {
  fs::path dir = tempDir();
  write(dir / "emit.gltf",
        R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
  "materials": [{"name": "emit", "emissiveFactor": [1, 0.5, 0.25],
    "pbrMetallicRoughness": {"metallicFactor": 0, "baseColorFactor": [1, 1, 1, 0.5]}}],
  "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAAAAACAAEAAAADAAIA"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
  SceneDescription s = parseScene(
      R"({"camera": {"position": [0, 0, -3]}, "shapes": [{"type": "mesh", "file": "emit.gltf"}]})",
      (dir / "s.json").string());
  std::string all;
  for (const std::string& w : s.warnings) all += w + "\n";
  EXPECT_NE(all.find("material 'emit.gltf:emit': emissiveFactor 1 0.5 0.25 is not rendered"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("material 'emit.gltf:emit': the base colour's alpha 0.5 is not rendered"),
            std::string::npos)
      << all;
}

TEST(MeshShapeValue, TheScenesMaterialOverridesTheGltfMaterials) {
  std::string text = R"({"camera": {"position": [0, 0, -5]},
    "materials": {"grey": {"type": "lambert", "kd": 0.5}},
    "shapes": [{"type": "mesh", "file": "blocks.gltf", "material": "grey"}]})";
  SceneDescription s =
      parseScene(text, std::string(PRISME_SOURCE_DIR) + "/scenes/meshes/inline.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.shapes[0].material, 0);
  EXPECT_EQ(s.shapes[0].mesh.triangleCount(), 24u);
}

// blocks.gltf with a base colour texture on both materials, a metallic-roughness texture on
// the gold one and a normal texture (not read) on the blue one.
std::string texturedBlocks() {
  std::string gltf;
  {
    std::ifstream in(std::string(PRISME_SOURCE_DIR) + "/scenes/meshes/blocks.gltf");
    gltf.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const char* name : {"\"gold\"", "\"blue\""}) {
    size_t at = gltf.find("\"name\": " + std::string(name));
    size_t pbr = gltf.find("\"pbrMetallicRoughness\": {", at) + 25;
    gltf.insert(pbr, std::string("\"baseColorTexture\": {\"index\": 0},") +
                         (name[1] == 'g' ? "\"metallicRoughnessTexture\": {\"index\": 1}," : ""));
    if (name[1] == 'b')
      gltf.insert(gltf.find("\"pbrMetallicRoughness\"", at), "\"normalTexture\": {\"index\": 2}, ");
  }
  size_t end = gltf.rfind('}');
  gltf.insert(end, R"(, "textures": [{"source": 0}, {"source": 1}, {"source": 2}],
    "images": [{"uri": "tex/wood.png"}, {"uri": "tex/mr.png"}, {"uri": "tex/normal.png"}])");
  return gltf;
}

TEST(MeshShapeValue, GltfBaseColourAndRoughnessTexturesAreReadAndOthersWarnedAboutOnce) {
  fs::path dir = tempDir();
  fs::create_directories(dir / "tex");
  write(dir / "textured.gltf", texturedBlocks());
  // sRGB 8-bit: 255 decodes to 1 and 0 to 0; the factor multiplies the texel.
  testing::writeImage(dir / "tex/wood.png", 2, 1, 3, {255, 255, 255, 0, 0, 0}, StoredAs::Uint8);
  testing::writeImage(dir / "tex/mr.png", 1, 1, 3, {0, 128, 255}, StoredAs::Uint8);
  testing::writeImage(dir / "tex/normal.png", 1, 1, 3, {128, 128, 255}, StoredAs::Uint8);
  SceneDescription s = parseScene(
      R"({"camera": {"position": [0, 0, -5]}, "shapes": [{"type": "mesh", "file": "textured.gltf"}]})",
      (dir / "s.json").string());
  const MaterialDescription *gold = nullptr, *blue = nullptr;
  for (const MaterialDescription& m : s.materials) {
    if (m.name == "textured.gltf:gold") gold = &m;
    if (m.name == "textured.gltf:blue") blue = &m;
  }
  ASSERT_TRUE(gold && blue);
  ASSERT_TRUE(gold->ksTexture);
  ASSERT_TRUE(blue->kdTexture);
  EXPECT_EQ(blue->kdTexture->image->width(), 2);
  // Texel 0 is white: kd there is baseColorFactor (blue's z is 0.7); texel 1 is black.
  EXPECT_NEAR(blue->kdTexture->image->level(0).rgb[0].z, 0.7f, 1e-6f);
  EXPECT_EQ(blue->kdTexture->image->level(0).rgb[1].z, 0.0f);
  // Roughness = roughnessFactor 0.4 x the linear G 128/255, and alpha its square.
  ASSERT_TRUE(gold->alphaXTexture);
  EXPECT_EQ(gold->alphaYTexture, gold->alphaXTexture);
  EXPECT_NEAR(gold->alphaXTexture->eval(Vec2(0.5f)), std::pow(0.4f * 128.0f / 255.0f, 2.0f), 1e-6f);
  std::string all;
  for (const std::string& w : s.warnings) all += w + "\n";
  // The blocks carry no TEXCOORD_0: both textured materials are also named for that.
  ASSERT_EQ(s.warnings.size(), 4u) << all;
  EXPECT_NE(all.find("material 'textured.gltf:gold' reads a texture, but this mesh has no uvs"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("material 'textured.gltf:blue' reads a texture, but this mesh has no uvs"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("the metallic (B) channel of 'tex/mr.png' is not read"), std::string::npos)
      << all;
  EXPECT_NE(all.find("textured.gltf: some of the file's textures are not read"), std::string::npos)
      << all;
}

// What a read texture asks for that prisme does not do is named per material: a second uv
// set, KHR_texture_transform, a sampler that clamps. The texture is still read, as uv set
// 0, untransformed and repeating.
TEST(MeshShapeValue, AGltfTexturesUvSetTransformAndClampingSamplerAreWarnedAbout) {
  fs::path dir = tempDir();
  fs::create_directories(dir / "tex");
  std::string gltf = texturedBlocks();
  const std::string plain = "\"baseColorTexture\": {\"index\": 0},";
  const size_t gold = gltf.find(plain);
  ASSERT_NE(gold, std::string::npos);
  gltf.replace(gold, plain.size(),
               R"("baseColorTexture": {"index": 0, "texCoord": 1, "extensions":
                  {"KHR_texture_transform": {"scale": [2, 2]}}},)");
  const size_t textures = gltf.find(R"("textures": [{"source": 0})");
  ASSERT_NE(textures, std::string::npos);
  gltf.replace(textures, std::string(R"("textures": [{"source": 0})").size(),
               R"("samplers": [{"wrapS": 33071, "wrapT": 10497}], "extensionsUsed":
                  ["KHR_texture_transform"], "textures": [{"source": 0, "sampler": 0})");
  write(dir / "transformed.gltf", gltf);
  testing::writeImage(dir / "tex/wood.png", 2, 1, 3, {255, 255, 255, 0, 0, 0}, StoredAs::Uint8);
  testing::writeImage(dir / "tex/mr.png", 1, 1, 3, {0, 128, 255}, StoredAs::Uint8);
  SceneDescription s = parseScene(
      R"({"camera": {"position": [0, 0, -5]}, "shapes": [{"type": "mesh", "file": "transformed.gltf"}]})",
      (dir / "s.json").string());
  std::string all;
  for (const std::string& w : s.warnings) all += w + "\n";
  const std::string gold_ = "transformed.gltf: material 'transformed.gltf:gold': ";
  EXPECT_NE(all.find(gold_ + "its baseColorTexture reads texCoord 1, which prisme does not "
                             "support: the texture is read with uv set 0, untransformed and "
                             "repeating"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find(gold_ + "its baseColorTexture has a KHR_texture_transform"), std::string::npos)
      << all;
  EXPECT_NE(all.find("its baseColorTexture's sampler clamps or mirrors"), std::string::npos) << all;
}

TEST(MeshShapeValue, AMissingMtlTextureIsAnErrorAtItsFileNameInTheMtlLine) {
  fs::path dir = tempDir();
  write(dir / "q.obj", "mtllib q.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl red\nf 1 2 3\n");
  // The second of two materials, with options before the file name.
  write(dir / "q.mtl",
        "newmtl blue\nKd 0.1 0.1 0.8\nnewmtl red\nKd 0.8 0.1 0.1\n"
        "map_Kd -s 2 2 -bm 1 gone.png\n");
  std::string m = errorOf(scene(R"({"type": "obj", "file": "q.obj"})"), (dir / "s.json").string());
  EXPECT_NE(m.find("q.mtl:5:21: error: material 'q.obj:red': map_Kd 'gone.png'"), std::string::npos)
      << m;
  EXPECT_NE(m.find("does not exist"), std::string::npos) << m;
  EXPECT_NE(m.find("  map_Kd -s 2 2 -bm 1 gone.png\n                      ^"), std::string::npos)
      << m;
  EXPECT_NE(m.find("referenced from"), std::string::npos) << m;
}

TEST(MeshShapeValue, WarningsAboutAnMtlMaterialAreLocatedAtTheirStatements) {
  fs::path dir = tempDir();
  write(dir / "q.obj", "mtllib q.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl shiny\nf 1 2 3\n");
  write(dir / "q.mtl", "newmtl shiny\nKd 0.75 0.75 0.75\nKs 0.5 0.5 0.5\nNs 10\nKe 1 1 1\n");
  SceneDescription s =
      parseScene(scene(R"({"type": "obj", "file": "q.obj"})"), (dir / "s.json").string());
  ASSERT_EQ(s.warnings.size(), 2u);
  const std::string mtl = (dir / "q.mtl").string();
  EXPECT_EQ(s.warnings[0].rfind(mtl + ":3:4: material 'q.obj:shiny': Kd + Ks", 0), 0u)
      << s.warnings[0];
  EXPECT_EQ(s.warnings[1].rfind(mtl + ":5:4: material 'q.obj:shiny': Ke (emission)", 0), 0u)
      << s.warnings[1];
}

TEST(MeshShapeValue, AMissingGltfTextureIsAnErrorNamingTheMeshFileAndTheTexture) {
  fs::path dir = tempDir();
  fs::remove_all(dir / "tex");
  write(dir / "textured.gltf", texturedBlocks());
  std::string m = errorOf(
      R"({"camera": {"position": [0, 0, -5]}, "shapes": [{"type": "mesh", "file": "textured.gltf"}]})",
      (dir / "s.json").string());
  EXPECT_NE(m.find("textured.gltf: error: material 'textured.gltf:"), std::string::npos) << m;
  EXPECT_NE(m.find("baseColorTexture 'tex/wood.png'"), std::string::npos) << m;
  EXPECT_NE(m.find("does not exist"), std::string::npos) << m;
  EXPECT_NE(m.find("referenced from"), std::string::npos) << m;
}

TEST(MeshShapeValue, MtlMapKdRendersEachTexelTimesKdAndMapNsScalesNs) {
  fs::path dir = tempDir();
  // uv (0, 0) at (1, -1, 0): from the camera on -z that corner is the image's bottom left.
  write(dir / "quad.obj",
        "mtllib quad.mtl\nv 1 -1 0\nv -1 -1 0\nv -1 1 0\nv 1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl clay\nf 1/1 2/2 3/3 4/4\n"
        "usemtl shiny\nf 1/1 2/2 3/3\n");
  write(dir / "quad.mtl",
        "newmtl clay\nKd 0.5 0.5 0.5\nmap_Kd g.exr\nillum 1\n"
        "newmtl shiny\nKd 0.2 0.2 0.2\nKs 0.3 0.3 0.3\nNs 50\nmap_Ns g.exr\nillum 2\n");
  // Greys, top row first, in 2 x 2 blocks so that bilinear filtering (MTL has no other) is
  // exact around each quadrant's centre: top left 0.6, top right 0.8, bottom left 0.2,
  // bottom right 0.4.
  const std::vector<float> top = {0.6f, 0.6f, 0.8f, 0.8f}, bottom = {0.2f, 0.2f, 0.4f, 0.4f};
  std::vector<float> texels;
  for (const auto* row : {&top, &top, &bottom, &bottom})
    texels.insert(texels.end(), row->begin(), row->end());
  testing::writeImage(dir / "g.exr", 4, 4, 1, texels, StoredAs::Float);
  const std::string text = R"({
    "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [64, 64]},
    "render": {"spp": 64, "max_depth": 4, "seed": 7},
    "shapes": [{"type": "obj", "file": "quad.obj"}],
    "lights": [{"type": "environment", "radiance": 1}]})";
  SceneDescription s = parseScene(text, (dir / "s.json").string());
  const MaterialDescription* shiny = nullptr;
  for (const MaterialDescription& m : s.materials)
    if (m.name == "quad.obj:shiny") shiny = &m;
  ASSERT_TRUE(shiny && shiny->exponentTexture);
  EXPECT_NEAR(shiny->exponentTexture->eval(Vec2(0.75f, 0.25f)), 50.0f * 0.4f, 1e-4f);
  EXPECT_NEAR(shiny->exponentTexture->eval(Vec2(0.25f, 0.75f)), 50.0f * 0.6f, 1e-4f);
  EXPECT_TRUE(s.warnings.empty());
  // Render the clay quad alone: each quadrant has radiance kd Le = 0.5 x texel.
  s.shapes.erase(std::remove_if(s.shapes.begin(), s.shapes.end(),
                                [&](const ShapeDescription& sh) {
                                  return s.materials[sh.material].name != "quad.obj:clay";
                                }),
                 s.shapes.end());
  ASSERT_EQ(s.shapes.size(), 1u);
  RenderResult r = render(s, RenderOptions{});
  struct Region {
    int cx, cy;
    double kd;
  };
  for (const Region& region :
       {Region{21, 43, 0.1}, Region{43, 43, 0.2}, Region{21, 21, 0.3}, Region{43, 21, 0.4}}) {
    double sum = 0.0;
    int n = 0;
    for (int y = region.cy - 3; y <= region.cy + 3; ++y)
      for (int x = region.cx - 3; x <= region.cx + 3; ++x) sum += r.film.xyz(x, y).y, ++n;
    EXPECT_NEAR(sum / n, region.kd, 0.02) << region.cx << ", " << region.cy;
  }
}

// A mesh file's textures follow the memory budget as a scene's do: tiled when they do not fit,
// and then rendered bit for bit as when held whole.
TEST(MeshShapeValue, MtlTexturesTiledUnderASmallBudgetRenderAsTheResidentOnes) {
  fs::path dir = tempDir();
  write(dir / "quad.obj",
        "mtllib quad.mtl\nv 1 -1 0\nv -1 -1 0\nv -1 1 0\nv 1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl shiny\nf 1/1 2/2 3/3 4/4\n");
  write(dir / "quad.mtl",
        "newmtl shiny\nKd 0.5 0.5 0.5\nKs 0.3 0.3 0.3\nNs 50\nmap_Kd c.exr\nmap_Ns c.exr\n"
        "illum 2\n");
  std::vector<float> texels;
  for (int i = 0; i < 96 * 80; ++i)
    texels.insert(texels.end(), {0.1f + 0.8f * static_cast<float>(i % 96) / 96.0f,
                                 0.3f + 0.5f * static_cast<float>(i / 96) / 80.0f, 0.5f});
  testing::writeImage(dir / "c.exr", 96, 80, 3, texels, StoredAs::Float);
  const std::string text = R"({
    "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"spp": 4, "max_depth": 3, "seed": 3, "representation": "hero:4"},
    "shapes": [{"type": "obj", "file": "quad.obj"}],
    "lights": [{"type": "point", "position": [0.3, 0.2, -3], "intensity": 10}]})";
  auto renderWith = [&](bool tiled) {
    TileCache& cache = TileCache::textures();
    const size_t old = cache.budget();
    if (tiled) cache.setBudget(16 << 10);
    SceneDescription s = parseScene(text, (dir / "s.json").string());
    cache.setBudget(old);
    const MaterialDescription& m = s.materials[0];
    EXPECT_TRUE(m.kdTexture && m.exponentTexture);
    EXPECT_EQ(m.kdTexture->image->tiled(), tiled);
    EXPECT_EQ(m.exponentTexture->image->tiled(), tiled);
    return render(s, RenderOptions{});
  };
  RenderResult resident = renderWith(false), tiled = renderWith(true);
  double peak = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      ASSERT_EQ(resident.film.xyz(x, y), tiled.film.xyz(x, y)) << x << ", " << y;
      peak = std::max(peak, resident.film.xyz(x, y).y);
    }
  EXPECT_GT(peak, 0.01);
}

TEST(MeshShapeValue, AnMtlLambertRendersLikeTheSameLambertWrittenInTheScene) {
  fs::path dir = tempDir();
  write(dir / "plane.obj",
        "mtllib plane.mtl\nv 0 0 0\nv 4 0 0\nv 4 1 0\nv 0 1 0\nusemtl clay\nf 1 2 3 4\n");
  write(dir / "plane.mtl", "newmtl clay\nKd 0.5 0.25 0.75\nillum 1\n");
  SceneDescription fromMtl =
      parseScene(scene(R"({"type": "obj", "file": "plane.obj"})"), (dir / "a.json").string());
  SceneDescription inScene =
      parseScene(scene(R"({"type": "obj", "file": "plane.obj", "material": "clay"})",
                       R"("clay": {"type": "lambert", "kd": [0.5, 0.25, 0.75]})"),
                 (dir / "b.json").string());
  RenderResult a = render(fromMtl, RenderOptions{}), b = render(inScene, RenderOptions{});
  double total = 0.0, worst = 0.0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      total += b.film.xyz(x, y).y;
      worst = std::max(worst, glm::length(a.film.xyz(x, y) - b.film.xyz(x, y)));
    }
  EXPECT_GT(total, 0.0);
  EXPECT_EQ(worst, 0.0);
}

}  // namespace
}  // namespace prisme
