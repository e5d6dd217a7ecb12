// What `prisme render` and the other commands will write, decided and checked before any
// work: the kind follows the extension, EXR-only options are refused for a PNG, and
// outputs that cannot be written or would overwrite an input are refused.
#include "app/output_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace fs = std::filesystem;

namespace prisme::app {
namespace {

class OutputPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_output_paths_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // The message of the prisme::Error that f throws, "" when it throws none.
  template <class F>
  static std::string errorOf(F&& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return {};
  }
  fs::path dir_;
};

TEST_F(OutputPaths, ExrOutputWritesTheExrAndItsPngBeside) {
  RenderPaths p = planRenderPaths({"scene.json", path("x.exr"), "", false, {}});
  EXPECT_EQ(p.exr, path("x.exr"));
  EXPECT_EQ(p.png, path("x.png"));
}

TEST_F(OutputPaths, PngOutputWritesOnlyThePng) {
  RenderPaths p = planRenderPaths({"scene.json", path("x.png"), "", false, {}});
  EXPECT_EQ(p.exr, "");
  EXPECT_EQ(p.png, path("x.png"));
}

TEST_F(OutputPaths, ExtensionIsMatchedWithoutCase) {
  RenderPaths p = planRenderPaths({"scene.json", path("x.EXR"), "", true, {}});
  EXPECT_EQ(p.exr, path("x.EXR"));
  EXPECT_EQ(p.png, "");
}

TEST_F(OutputPaths, UnknownOrMissingExtensionIsRefusedNamingTheKnownOnes) {
  std::string tiff = errorOf([&] {
    planRenderPaths({"scene.json", path("x.tiff"), "", false, {}});
  });
  EXPECT_NE(tiff.find("-o '" + path("x.tiff") + "': unknown image extension '.tiff'"),
            std::string::npos)
      << tiff;
  EXPECT_NE(tiff.find(".exr or .png"), std::string::npos) << tiff;
  std::string none = errorOf([&] { planRenderPaths({"scene.json", path("x"), "", false, {}}); });
  EXPECT_NE(none.find("no file extension"), std::string::npos) << none;
}

TEST_F(OutputPaths, PngOutputRefusesExrOnlyOptions) {
  std::string e = errorOf([&] {
    planRenderPaths({"scene.json", path("x.png"), "", false, {"--xyz", "--spectral"}});
  });
  EXPECT_NE(e.find("writes only a display PNG; --xyz, --spectral apply to the EXR only"),
            std::string::npos)
      << e;
  EXPECT_NE(errorOf([&] {
              planRenderPaths({"scene.json", path("x.png"), "", true, {}});
            }).find("nothing to write"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              planRenderPaths({"scene.json", path("x.png"), path("y.png"), false, {}});
            }).find("--png"),
            std::string::npos);
}

TEST_F(OutputPaths, PngOptionMustNameAPng) {
  std::string e = errorOf([&] {
    planRenderPaths({"scene.json", path("x.exr"), path("x.exr"), false, {}});
  });
  EXPECT_NE(e.find("--png '" + path("x.exr") + "'"), std::string::npos) << e;
}

TEST_F(OutputPaths, ExistingDirectoryAsOutputIsRefused) {
  fs::create_directories(dir_ / "x.exr");
  std::string e = errorOf([&] { planRenderPaths({"scene.json", path("x.exr"), "", false, {}}); });
  EXPECT_NE(e.find("is an existing directory"), std::string::npos) << e;
  fs::create_directories(dir_ / "y.png");
  e = errorOf([&] { planRenderPaths({"scene.json", path("y.exr"), "", false, {}}); });
  EXPECT_NE(e.find(path("y.png")), std::string::npos) << e;
}

TEST_F(OutputPaths, MissingDirectoryIsRefused) {
  std::string e = errorOf([&] {
    planRenderPaths({"scene.json", path("nowhere/x.exr"), "", false, {}});
  });
  EXPECT_NE(e.find("directory '" + path("nowhere") + "' does not exist"), std::string::npos) << e;
}

TEST_F(OutputPaths, OutputThatIsAnInputIsRefused) {
  std::ofstream(dir_ / "a.png") << "not really a png";
  std::string e = errorOf([&] {
    checkOutputFile((dir_ / "." / "a.png").string(), "-o", {path("b.png"), path("a.png")});
  });
  EXPECT_NE(e.find("would overwrite the input '" + path("a.png") + "'"), std::string::npos) << e;
}

TEST_F(OutputPaths, OutputDirectoryMayNotYetExistButItsParentMustBeADirectory) {
  EXPECT_EQ(errorOf([&] { checkOutputDirectory(path("new/deeper"), "-o"); }), "");
  EXPECT_FALSE(fs::exists(dir_ / "new")) << "the check must create nothing";
  std::ofstream(dir_ / "file") << "x";
  EXPECT_NE(errorOf([&] {
              checkOutputDirectory(path("file"), "-o");
            }).find("it exists and is not a directory"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              checkOutputDirectory(path("file/sub"), "-o");
            }).find(path("file") + "' is not a directory"),
            std::string::npos);
}

}  // namespace
}  // namespace prisme::app
