// prisme convert: the JSON appears whole or not at all, and never over its input.
#include "app/convert_command.h"
#include "../support/temp_dir_test.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/run_command.h"
#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme::app {
namespace {

namespace fs = std::filesystem;

class ConvertCommand : public prisme::testing::TempDirTest {
 protected:
  ConvertCommand() : TempDirTest("prisme_convert") {}
  std::string errorOf(const ConvertRequest& r) {
    try {
      runConvert(r);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

const char* const kScene =
    "Scale -1 1 1\nLookAt 0 0 -5 0 0 0 0 1 0\nCamera \"perspective\"\nWorldBegin\n"
    "LightSource \"point\" \"point3 from\" [0 3 -3] \"rgb I\" [5 5 5]\nShape \"sphere\"\n";

TEST_F(ConvertCommand, WritesADocumentTheSceneLoaderReads) {
  std::string in = write("scene.pbrt", kScene);
  std::string out = (dir_ / "scene.json").string();
  EXPECT_TRUE(runConvert({in, out, false}).empty());
  SceneDescription s = loadScene(out);
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.lights.size(), 1u);
}

TEST_F(ConvertCommand, RefusesToOverwriteItsInput) {
  std::string in = write("scene.pbrt", kScene);
  std::string e = errorOf({in, in, false});
  EXPECT_NE(e.find("is the input file; refusing to overwrite it"), std::string::npos) << e;
  // Also through another name for the same file.
  fs::create_symlink(in, dir_ / "alias.json");
  e = errorOf({in, (dir_ / "alias.json").string(), false});
  EXPECT_NE(e.find("is the input file"), std::string::npos) << e;
  EXPECT_EQ(read(in), kScene);
}

TEST_F(ConvertCommand, WritesNothingOnASyntaxError) {
  std::string in =
      write("bad.pbrt", std::string(kScene) + "Shape \"sphere\" \"float radius\" [1\n");
  std::string e = errorOf({in, (dir_ / "bad.json").string(), false});
  EXPECT_NE(e.find("bad.pbrt:7:31: error: the '[' of 'radius' is never closed"), std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
  // Nothing else was left behind either (no temporary).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// The converted document is loaded before it is written; the loader's complaint is moved
// from the JSON line to the pbrt directive it came from, with that line and a caret.
TEST_F(ConvertCommand, WritesNothingWhenTheConvertedSceneCannotLoadAndLocatesItInThePbrtFile) {
  std::string in = write("glass.pbrt", std::string(kScene) +
                                           "AttributeBegin\n  Material \"dielectric\" "
                                           "\"float eta\" [ -2 ]\n  Shape \"sphere\"\n"
                                           "AttributeEnd\n");
  std::string out = (dir_ / "glass.json").string();
  std::string e = errorOf({in, out, false});
  EXPECT_NE(e.find("glass.pbrt:8:3: error: eta must be positive; found -2"), std::string::npos)
      << e;
  EXPECT_NE(e.find("\n    Material \"dielectric\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"type\": \"dielectric\", \"eta\": -2"), std::string::npos) << e;
  EXPECT_EQ(e.find("glass.json"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));
  // prisme render reads the .pbrt directly and says the same.
  prisme::testing::CommandResult r =
      prisme::testing::runPrisme("render " + in + " -q -o " + (dir_ / "glass.exr").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("glass.pbrt:8:3: error: eta must be positive"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "glass.exr"));
}

TEST_F(ConvertCommand, AFailedConversionLeavesAnExistingOutputUntouched) {
  std::string in = write("bad.pbrt", "WorldBegin\nAttributeEnd\n");
  std::string out = write("old.json", "{\"camera\": {}}");
  EXPECT_NE(errorOf({in, out, false}), "");
  EXPECT_EQ(read(out), "{\"camera\": {}}");
}

TEST_F(ConvertCommand, StrictWritesNothingWhenAnythingIsUnsupported) {
  std::string in = write("disk.pbrt", std::string(kScene) + "Shape \"disk\"\n");
  std::string out = (dir_ / "disk.json").string();
  EXPECT_NE(errorOf({in, out, true}).find("--strict"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  // Without --strict the disk is skipped with a warning and the rest converted.
  std::vector<std::string> warnings = runConvert({in, out, false});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("disk.pbrt:7:1: warning: Shape \"disk\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(ConvertCommand, TheCommandLineExitsNonZeroAndWritesNothingOnError) {
  std::string in = write("bad.pbrt", "Shpe \"sphere\"\n");
  std::string out = (dir_ / "bad.json").string();
  prisme::testing::CommandResult r = prisme::testing::runPrisme("convert " + in + " -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("did you mean 'Shape'?"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace prisme::app
