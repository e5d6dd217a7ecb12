// The image module (textures/image_codec.h) end to end: OpenImageIO is loaded only by a
// scene that reads image files, and a module that cannot be loaded is a clear error with
// no output left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/run_command.h"
#include "../support/temp_dir_test.h"

namespace fs = std::filesystem;

namespace {

using prisme::testing::runShell;

const std::string kTexturedScene =
    std::string(PRISME_SOURCE_DIR) + "/scenes/textures/checker_and_image.json";
const std::string kPlainScene = std::string(PRISME_SOURCE_DIR) + "/scenes/cornell_box.json";

class ImageModuleCli : public prisme::testing::TempDirTest {
 protected:
  ImageModuleCli() : TempDirTest("prisme_image_module") {}

  // `prisme render` of `scene` at 1 spp into `out`, with `env` before the command and the
  // dynamic loader's list of the objects it loads (glibc's LD_DEBUG=files) in the output.
  prisme::testing::CommandResult render(const std::string& scene, const fs::path& out,
                                        const std::string& env = "") {
    return runShell(env + " LD_DEBUG=files " + std::string(PRISME_BINARY) + " render " + scene +
                    " --spp 1 -t 1 -q --no-png -o " + out.string());
  }
};

TEST_F(ImageModuleCli, OpenImageIoIsLoadedOnlyByASceneWithImageFiles) {
  auto plain = render(kPlainScene, dir_ / "plain.exr");
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_TRUE(fs::exists(dir_ / "plain.exr"));
  // The loader names every object it opens; the build's own libraries are listed too, so
  // the output cannot be empty by accident.
  EXPECT_NE(plain.output.find("libembree3"), std::string::npos) << plain.output;
  EXPECT_EQ(plain.output.find("libOpenImageIO"), std::string::npos);
  EXPECT_EQ(plain.output.find("prisme_oiio"), std::string::npos);

  auto textured = render(kTexturedScene, dir_ / "textured.exr");
  ASSERT_EQ(textured.exitCode, 0) << textured.output;
  EXPECT_TRUE(fs::exists(dir_ / "textured.exr"));
  EXPECT_NE(textured.output.find("prisme_oiio.so"), std::string::npos) << textured.output;
  EXPECT_NE(textured.output.find("libOpenImageIO"), std::string::npos);
}

TEST_F(ImageModuleCli, AMissingModuleIsAnErrorNamingItWithNoOutput) {
  const fs::path missing = dir_ / "nowhere" / "prisme_oiio.so";
  auto r = render(kTexturedScene, dir_ / "textured.exr", "PRISME_IMAGE_MODULE=" + missing.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("image module prisme_oiio.so"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(missing.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tiles.png"), std::string::npos) << r.output;  // the file it was for
  EXPECT_FALSE(fs::exists(dir_ / "textured.exr"));

  // A scene without image files never needs the module.
  auto plain = render(kPlainScene, dir_ / "plain.exr", "PRISME_IMAGE_MODULE=" + missing.string());
  EXPECT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_TRUE(fs::exists(dir_ / "plain.exr"));
}

}  // namespace
