// Reading a whole input file: regular files and pipes are read, directories and devices are
// refused with the reason (a device such as /dev/zero would never end).
#include "core/file_text.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace prisme {
namespace {

TEST(FileText, ARegularFileIsReadWholeWithItsBytes) {
  const std::string path = ::testing::TempDir() + "file_text_regular.txt";
  const std::string bytes("line one\r\nzero \0 byte\n", 22);
  std::ofstream(path, std::ios::binary) << bytes;
  FileText f = readFileText(path);
  EXPECT_EQ(f.problem, "");
  EXPECT_EQ(f.text, bytes);
  std::filesystem::remove(path);
}

TEST(FileText, ADirectoryADeviceAndAMissingFileAreRefusedWithTheReason) {
  EXPECT_EQ(readFileText(::testing::TempDir()).problem, "it is a directory");
  FileText zero = readFileText("/dev/zero");
  EXPECT_EQ(zero.problem, "it is a device, not a file");
  EXPECT_TRUE(zero.text.empty());
  EXPECT_EQ(readFileText(::testing::TempDir() + "no_such_file").problem,
            "No such file or directory");
  EXPECT_EQ(readFileText(std::string(5000, 'a')).problem, "File name too long");
}

TEST(FileText, APipeIsReadToItsEnd) {
  const std::string path = ::testing::TempDir() + "file_text_fifo";
  std::filesystem::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string sent;
  for (int i = 0; i < 20000; ++i) sent += "row " + std::to_string(i) + "\n";
  std::thread writer([&] { std::ofstream(path, std::ios::binary) << sent; });
  FileText f = readFileText(path);
  writer.join();
  EXPECT_EQ(f.problem, "");
  EXPECT_EQ(f.text, sent);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace prisme
