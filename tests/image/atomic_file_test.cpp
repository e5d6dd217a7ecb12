// AtomicOutput and checkWritable: outputs that cannot be written are refused up front,
// naming the path the user gave, and the checks leave nothing behind.
#include "image/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace fs = std::filesystem;

namespace prisme {
namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_atomic_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string errorOf(const fs::path& p) {
  try {
    checkWritable(p);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

TEST_F(AtomicFile, WritablePathPassesAndLeavesNothingBehind) {
  EXPECT_EQ(errorOf(dir_ / "x.exr"), "");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFile, ExistingFileIsWritableAndUntouchedByTheCheck) {
  std::ofstream(dir_ / "x.exr") << "old";
  EXPECT_EQ(errorOf(dir_ / "x.exr"), "");
  std::ifstream in(dir_ / "x.exr");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, ExistingDirectoryIsRefusedBeforeAnyWrite) {
  fs::create_directories(dir_ / "x.exr");
  EXPECT_NE(
      errorOf(dir_ / "x.exr").find((dir_ / "x.exr").string() + "': it is an existing directory"),
      std::string::npos);
  // The constructor refuses it too, so writers fail before writing, not at the rename.
  EXPECT_THROW(AtomicOutput(dir_ / "x.exr"), Error);
}

TEST_F(AtomicFile, MissingDirectoryAndFileAsDirectoryAreRefused) {
  EXPECT_NE(errorOf(dir_ / "nowhere" / "x.exr").find("does not exist"), std::string::npos);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_NE(errorOf(dir_ / "file" / "x.exr").find("is not a directory"), std::string::npos);
}

TEST_F(AtomicFile, DeviceIsRefusedRatherThanReplaced) {
  ASSERT_TRUE(fs::exists("/dev/null"));
  EXPECT_NE(errorOf("/dev/null").find("not a regular file"), std::string::npos);
}

TEST_F(AtomicFile, PathWithoutFileNameIsRefused) {
  EXPECT_NE(errorOf(dir_.string() + "/").find("names a directory"), std::string::npos);
}

}  // namespace
}  // namespace prisme
