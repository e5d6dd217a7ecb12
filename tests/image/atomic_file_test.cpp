// AtomicOutput and checkWritable: outputs that cannot be written are refused up front,
// naming the path the user gave, and the checks leave nothing behind.
#include "image/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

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

TEST_F(AtomicFile, DeviceIsWrittenInPlaceAndStaysADevice) {
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(errorOf("/dev/null"), "");
  {
    AtomicOutput out("/dev/null");
    EXPECT_TRUE(out.direct());
    out.write("image", 5);
    out.commit();
  }
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
}

// A pipe cannot seek back, as an EXR writer does to fill in its offset table: the reader
// gets the file as it ends up, complete, at finish(); before it, nothing.
TEST_F(AtomicFile, APipeReceivesTheWholeFileWithItsRewrittenPartsAtFinish) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    received.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
  {
    AtomicOutput out(fifo);
    EXPECT_TRUE(out.direct());
    out.write("header:0000;data", 16);
    out.seek(7);
    out.write("0016", 4);  // an offset filled in afterwards
    out.seek(16);
    out.write(";end", 4);
    EXPECT_EQ(out.position(), 20u);
    out.commit();
  }
  reader.join();
  EXPECT_EQ(received, "header:0016;data;end");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

TEST_F(AtomicFile, LongestLegalNameWorksBecauseTheTemporaryNameIsShort) {
  const fs::path target = dir_ / (std::string(245, 'n') + ".exr");  // 249 of NAME_MAX 255
  AtomicOutput out(target);
  EXPECT_EQ(out.tempPath().filename().string().size(), 22u) << out.tempPath();
  out.write("data", 4);
  out.commit();
  EXPECT_EQ(fs::file_size(target), 4u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// A name too long for the file system once failed only at the rename, after the render.
TEST_F(AtomicFile, ANameLongerThanTheFileSystemAllowsIsRefusedUpFront) {
  const fs::path target = dir_ / (std::string(252, 'n') + ".exr");  // 256 bytes
  EXPECT_NE(errorOf(target).find("': the file name is 256 bytes long, more than the 255 its file "
                                 "system allows"),
            std::string::npos)
      << errorOf(target);
  EXPECT_THROW(AtomicOutput{target}, Error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(AtomicFile, TemporaryNamesAreUnpredictable) {
  AtomicOutput a(dir_ / "x.exr"), b(dir_ / "x.exr");
  // Nothing of the final name or the process id is in them.
  for (const AtomicOutput* o : {&a, &b}) {
    const std::string name = o->tempPath().filename().string();
    EXPECT_EQ(name.find("x.exr"), std::string::npos) << name;
    EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << name;
  }
  EXPECT_NE(a.tempPath(), b.tempPath());
}

TEST_F(AtomicFile, SymlinkNamedByTheUserIsFollowedAndKept) {
  std::ofstream(dir_ / "real.exr") << "old";
  fs::create_symlink("real.exr", dir_ / "link.exr");
  {
    AtomicOutput out(dir_ / "link.exr");
    out.write("new", 3);
    out.commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.exr"));
  std::ifstream in(dir_ / "real.exr");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "new");
}

TEST_F(AtomicFile, NewFileModeIsTheUmasksAndAReplacedFileKeepsItsMode) {
  const mode_t old = ::umask(027);
  {
    AtomicOutput out(dir_ / "new.exr");
    out.commit();
  }
  EXPECT_EQ(fs::status(dir_ / "new.exr").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::permissions(dir_ / "new.exr",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
  {
    AtomicOutput out(dir_ / "new.exr");
    out.commit();
  }
  ::umask(old);
  EXPECT_EQ(fs::status(dir_ / "new.exr").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
}

TEST_F(AtomicFile, FailedWriteIsReportedAndNeverPublished) {
  setWriteFaultForTesting([](const fs::path&) { return ENOSPC; });
  std::ofstream(dir_ / "x.exr") << "old";
  try {
    AtomicOutput out(dir_ / "x.exr");
    EXPECT_THROW(out.write("new", 3), Error);
    // Even if the writer swallowed the exception, finish() refuses.
    EXPECT_THROW(out.commit(), Error);
  } catch (...) {
  }
  setWriteFaultForTesting({});
  std::ifstream in(dir_ / "x.exr");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, PathWithoutFileNameIsRefused) {
  EXPECT_NE(errorOf(dir_.string() + "/").find("names a directory"), std::string::npos);
}

}  // namespace
}  // namespace prisme
