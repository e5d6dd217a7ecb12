// MTL libraries read through loadObjWithMaterials: their numbers are checked where they are
// written, and a usemtl is checked against the materials its mtllib files define.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "../support/temp_dir_test.h"
#include "core/error.h"
#include "geometry/obj_loader.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

class MtlLoader : public prisme::testing::TempDirTest {
 protected:
  MtlLoader() : TempDirTest("prisme_mtl") {}

  // Loads an OBJ whose one triangle uses material `red` of bad.mtl, holding `mtl`.
  ObjFile loadWithMtl(const std::string& mtl) {
    write("bad.mtl", mtl);
    return loadObjWithMaterials(
        write("bad.obj", std::string("mtllib bad.mtl\n") + kTriangle + "usemtl red\nf 1 2 3\n"));
  }

  // Message of the prisme::Error that loadWithMtl throws ("" if none).
  std::string mtlError(const std::string& mtl) {
    try {
      loadWithMtl(mtl);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  std::string objError(const std::string& obj) {
    try {
      loadObjWithMaterials(write("nosuch.obj", obj));
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(MtlLoader, NonNumericKdComponentIsALocatedErrorInTheMtlFile) {
  const std::string msg = mtlError("newmtl red\nKd 0.8 abc 0.1\n");
  EXPECT_NE(msg.find("bad.mtl:2:8: error: Kd (diffuse colour) value 'abc' is not a number"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("\n  Kd 0.8 abc 0.1\n         ^"), std::string::npos)
      << "the line and a caret under 'abc': " << msg;
}

TEST_F(MtlLoader, EveryNumericStatementRejectsNonNumbersNaNAndTrailingGarbage) {
  for (const char* kw : {"Ka", "Kd", "Ks", "Ke", "Kt", "Tf", "Ns", "Ni", "d", "Tr", "Pr", "Pm",
                         "Ps", "Pc", "Pcr", "aniso", "anisor"}) {
    for (const char* value : {"abc", "nan", "inf", "-inf", "0.5x"}) {
      const std::string line = std::string(kw) + " " + value;
      const std::string msg = mtlError("newmtl red\n" + line + "\n");
      EXPECT_NE(msg.find("bad.mtl:2:" + std::to_string(std::string(kw).size() + 2) +
                         ": error: " + kw + " ("),
                std::string::npos)
          << line << ": " << msg;
      EXPECT_NE(msg.find(std::string("'") + value + "' is not"), std::string::npos)
          << line << ": " << msg;
    }
  }
}

TEST_F(MtlLoader, IllumMustBeAnInteger) {
  for (const char* value : {"2.5", "x", "2x"}) {
    const std::string msg = mtlError(std::string("newmtl red\nillum ") + value + "\n");
    EXPECT_NE(msg.find(std::string("bad.mtl:2:7: error: illum (illumination model) value '") +
                       value + "' is not an integer"),
              std::string::npos)
        << msg;
  }
}

// Reflectances and dissolves are fractions: out of range is an error at the number, in the
// MTL file, not later under the OBJ's name.
TEST_F(MtlLoader, ReflectancesDissolveExponentAndIllumOutOfRangeAreLocatedInTheMtlFile) {
  for (const auto& [line, column, message] : std::vector<std::tuple<std::string, int, std::string>>{
           {"Kd 1.8 0.1 0.1", 4, "Kd (diffuse colour) value '1.8' must lie in [0, 1]"},
           {"Ka 1 1.5 1", 6, "Ka (ambient colour) value '1.5' must lie in [0, 1]"},
           {"Ks -0.5", 4, "Ks (specular colour) value '-0.5' must lie in [0, 1]"},
           {"Ns -10", 4, "Ns (specular exponent) value '-10' must be at least 0"},
           {"d 1.2", 3, "d (dissolve) value '1.2' must lie in [0, 1]"},
           {"illum 99", 7,
            "illum (illumination model) 99 is not one of the MTL specification's "
            "models 0 to 10"}}) {
    const std::string msg = mtlError("newmtl red\n" + line + "\n");
    EXPECT_NE(msg.find("bad.mtl:2:" + std::to_string(column) + ": error: " + message),
              std::string::npos)
        << line << ": " << msg;
  }
  EXPECT_EQ(mtlError("newmtl red\nKd 1 0 0.5\nKa 0 0 0\nNs 1000\nd 1\nillum 2\n"), "");
}

TEST_F(MtlLoader, ColourWithTwoOrFourComponentsIsAnErrorAtTheMissingOrExtraOne) {
  std::string msg = mtlError("newmtl red\nKs 0.5 0.5\n");
  EXPECT_NE(msg.find("bad.mtl:2:12: error: 'Ks' needs 3 numbers (r g b), or 1 for a grey, "
                     "found 2"),
            std::string::npos)
      << msg;
  msg = mtlError("newmtl red\nKd 0.5 0.5 0.5 0.5\n");
  EXPECT_NE(msg.find("bad.mtl:2:16: error: 'Kd' needs 3 numbers"), std::string::npos) << msg;
  msg = mtlError("newmtl red\nKd\n");
  EXPECT_NE(msg.find("bad.mtl:2:4: error: 'Kd' needs 3 numbers"), std::string::npos) << msg;
}

TEST_F(MtlLoader, ScalarWithNoneOrTwoNumbersIsAnError) {
  EXPECT_NE(mtlError("newmtl red\nNs\n").find("bad.mtl:2:4: error: 'Ns' needs 1 number, found 0"),
            std::string::npos);
  EXPECT_NE(
      mtlError("newmtl red\nNi 1.5 1.3\n").find("bad.mtl:2:8: error: 'Ni' needs 1 number, found 2"),
      std::string::npos);
}

TEST_F(MtlLoader, ColourGivenAsOneNumberIsAGrey) {
  // MTL specification: "Kd r [g b]", g and b equal to r when left out.
  ObjFile f = loadWithMtl("newmtl red\nKd 0.25\nKs 0.5 # comment\nNs 10\nillum 2\n");
  ASSERT_EQ(f.materials.size(), 1u);
  EXPECT_EQ(f.materials[0].kd, Vec3(0.25f));
  EXPECT_EQ(f.materials[0].ks, Vec3(0.5f));
  EXPECT_EQ(f.materials[0].ns, 10.0f);
  EXPECT_EQ(f.materials[0].illum, 2);
}

TEST_F(MtlLoader, WellFormedNumbersReadAsWritten) {
  ObjFile f = loadWithMtl(
      "# comment\nnewmtl red\nKd 0.8 0.2 +0.1\nKs 1e-1 0 0\nNi 1.5\nd -halo 0.5\nTr 0\n"
      "illum 4 # glass\n");
  ASSERT_EQ(f.materials.size(), 1u);
  EXPECT_EQ(f.materials[0].kd, Vec3(0.8f, 0.2f, 0.1f));
  EXPECT_EQ(f.materials[0].ks, Vec3(0.1f, 0.0f, 0.0f));
  EXPECT_EQ(f.materials[0].ni, 1.5f);
  EXPECT_EQ(f.materials[0].illum, 4);
}

TEST_F(MtlLoader, SpectralAndXyzColoursAreRejectedAsUnsupported) {
  const std::string msg = mtlError("newmtl red\nKd spectral red.rfl 1\n");
  EXPECT_NE(msg.find("bad.mtl:2:4: error: Kd spectral is not supported; give Kd as r g b"),
            std::string::npos)
      << msg;
}

TEST_F(MtlLoader, TextureOptionValuesAreChecked) {
  std::string msg = mtlError("newmtl red\nmap_Kd -s abc 1 1 tex.png\n");
  EXPECT_NE(msg.find("bad.mtl:2:11: error: map_Kd option -s needs 1 to 3 numbers"),
            std::string::npos)
      << msg;
  msg = mtlError("newmtl red\nmap_Kd -o nan 0 0 tex.png\n");
  EXPECT_NE(msg.find("bad.mtl:2:11: error: map_Kd option -o value 'nan' is not finite"),
            std::string::npos)
      << msg;
  msg = mtlError("newmtl red\nmap_Ns -imfchan q tex.png\n");
  EXPECT_NE(msg.find("bad.mtl:2:17: error: map_Ns option -imfchan needs one of r, g, b, m, l, z"),
            std::string::npos)
      << msg;
  msg = mtlError("newmtl red\nmap_Kd -s 2 2 2\n");
  EXPECT_NE(msg.find("bad.mtl:2:17: error: 'map_Kd' names no texture file"), std::string::npos)
      << msg;
}

TEST_F(MtlLoader, TextureScaleOfOneNumberKeepsTheFileName) {
  // tinyobjloader reads three numbers after -s, so "tex.png" would be taken for the second.
  ObjFile f = loadWithMtl("newmtl red\nKd 1 1 1\nmap_Kd -s 2 -o 0.5 tex.png\n");
  ASSERT_EQ(f.materials.size(), 1u);
  EXPECT_EQ(f.materials[0].mapKd.file, "tex.png");
  EXPECT_EQ(f.materials[0].mapKd.scale, Vec2(2.0f, 1.0f));
  EXPECT_EQ(f.materials[0].mapKd.offset, Vec2(0.5f, 0.0f));
}

TEST_F(MtlLoader, ErrorNamesTheLibraryItIsInAmongSeveral) {
  write("good.mtl", "newmtl blue\nKd 0 0 1\n");
  write("bad.mtl", "newmtl red\nKd 1 0 0\nNs ten\n");
  const std::string msg =
      objError(std::string("mtllib good.mtl bad.mtl\n") + kTriangle + "usemtl red\nf 1 2 3\n");
  EXPECT_NE(msg.find("bad.mtl:3:4: error: Ns (specular exponent) value 'ten' is not a number"),
            std::string::npos)
      << msg;
}

TEST_F(MtlLoader, UsemtlOfAnUndefinedMaterialIsAnErrorAtItsLineWithASuggestion) {
  write("a.mtl", "newmtl red\nKd 1 0 0\n");
  write("b.mtl", "newmtl blue\nKd 0 0 1\n");
  const std::string msg =
      objError(std::string("mtllib a.mtl b.mtl\n") + kTriangle + "usemtl Red\nf 1 2 3\n");
  EXPECT_NE(msg.find("nosuch.obj:5:8: error: material 'Red' is not defined in the mtllib files "
                     "'a.mtl', 'b.mtl'; did you mean 'red'?"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("\n  usemtl Red\n         ^"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("have no usemtl material"), std::string::npos) << msg;
}

TEST_F(MtlLoader, UsemtlOfAnUnrelatedNameListsTheLibraryWithoutSuggestion) {
  write("a.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string msg =
      objError(std::string("mtllib a.mtl\n") + kTriangle + "usemtl nosuch\nf 1 2 3\n");
  EXPECT_NE(msg.find("nosuch.obj:5:8: error: material 'nosuch' is not defined in the mtllib file "
                     "'a.mtl'\n"),
            std::string::npos)
      << msg;
}

TEST_F(MtlLoader, UsemtlBeforeTheFirstMtllibIsAnErrorAtTheUsemtl) {
  write("a.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string msg = objError(std::string(kTriangle) + "usemtl red\nmtllib a.mtl\nf 1 2 3\n");
  EXPECT_NE(msg.find("nosuch.obj:4:8: error: usemtl 'red' comes before the first mtllib line"),
            std::string::npos)
      << msg;
}

TEST_F(MtlLoader, UndefinedUsemtlWithoutFacesAndFacesWithoutUsemtlAreNotThisError) {
  write("a.mtl", "newmtl red\nKd 1 0 0\n");
  // No face follows the undefined name; the first face has no usemtl at all, which the scene
  // reports itself.
  ObjFile f = loadObjWithMaterials(write("ok.obj", std::string("mtllib a.mtl\n") + kTriangle +
                                                       "f 1 2 3\nusemtl red\nf 1 2 3\n"
                                                       "usemtl gone\n"));
  ASSERT_EQ(f.triangleMaterial.size(), 2u);
  EXPECT_EQ(f.triangleMaterial[0], -1);
  EXPECT_EQ(f.triangleMaterial[1], 0);
}

}  // namespace
}  // namespace prisme
