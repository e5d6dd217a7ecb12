// writeRenderFiles: the EXR and the PNG of a render are published together, and a failed
// write leaves the files of an earlier run as they were.
#include "image/render_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "image/atomic_file.h"
#include "image/png_io.h"

namespace fs = std::filesystem;

namespace prisme {
namespace {

class RenderOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_render_output_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    exr_.width = 2;
    exr_.height = 1;
    exr_.channelNames = {"R", "G", "B"};
    exr_.channels = {{0.1f, 0.2f}, {0.3f, 0.4f}, {0.5f, 0.6f}};
    png_.width = 2;
    png_.height = 1;
    png_.rgb = {10, 20, 30, 40, 50, 60};
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  size_t fileCount() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
  ExrImage exr_;
  DisplayImage png_;
};

TEST_F(RenderOutput, WritesBothFiles) {
  writeRenderFiles(path("x.exr"), &exr_, path("x.png"), &png_);
  EXPECT_EQ(readExr(path("x.exr")).channels.size(), 3u);
  int w = 0, h = 0;
  EXPECT_EQ(readPng8(path("x.png"), w, h), png_.rgb);
  EXPECT_EQ(fileCount(), 2u);
}

TEST_F(RenderOutput, PngOnlyWritesNoExr) {
  writeRenderFiles("", nullptr, path("x.png"), &png_);
  EXPECT_TRUE(fs::exists(dir_ / "x.png"));
  EXPECT_EQ(fileCount(), 1u);
}

TEST_F(RenderOutput, FailedPngLeavesTheEarlierExrAndPngUntouched) {
  std::ofstream(dir_ / "x.exr") << "old exr";
  std::ofstream(dir_ / "x.png") << "old png";
  png_.text = {{std::string(80, 'k'), "a PNG text key may have at most 79 characters"}};
  EXPECT_THROW(writeRenderFiles(path("x.exr"), &exr_, path("x.png"), &png_), Error);
  EXPECT_EQ(read("x.exr"), "old exr");
  EXPECT_EQ(read("x.png"), "old png");
  EXPECT_EQ(fileCount(), 2u) << "a temporary was left behind";
}

// A full disk while the PNG is written (injected through the write seam, since root
// ignores a read-only directory): neither file is replaced and no temporary stays.
TEST_F(RenderOutput, WriteFailureOfThePngKeepsEveryOldFileAndNoTemporary) {
  std::ofstream(dir_ / "x.exr") << "old exr";
  std::ofstream(dir_ / "x.png") << "old png";
  setWriteFaultForTesting([](const fs::path& p) { return p.extension() == ".png" ? ENOSPC : 0; });
  try {
    writeRenderFiles(path("x.exr"), &exr_, path("x.png"), &png_);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
  }
  setWriteFaultForTesting({});
  EXPECT_EQ(read("x.exr"), "old exr");
  EXPECT_EQ(read("x.png"), "old png");
  EXPECT_EQ(fileCount(), 2u) << "a temporary was left behind";
}

TEST_F(RenderOutput, WriteFailureOfTheExrKeepsEveryOldFileAndNoTemporary) {
  std::ofstream(dir_ / "x.exr") << "old exr";
  setWriteFaultForTesting([](const fs::path& p) { return p.extension() == ".exr" ? EIO : 0; });
  EXPECT_THROW(writeRenderFiles(path("x.exr"), &exr_, path("x.png"), &png_), Error);
  setWriteFaultForTesting({});
  EXPECT_EQ(read("x.exr"), "old exr");
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  EXPECT_EQ(fileCount(), 1u) << "a temporary was left behind";
}

TEST_F(RenderOutput, SameNameForBothIsRefusedBeforeWriting) {
  EXPECT_THROW(writeRenderFiles(path("x.img"), &exr_, path("x.img"), &png_), Error);
  EXPECT_EQ(fileCount(), 0u);
}

}  // namespace
}  // namespace prisme
