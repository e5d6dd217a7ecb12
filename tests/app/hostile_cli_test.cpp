// Numbers and images on the command line that would silently give a wrong result: a
// non-finite exposure, an image with NaN pixels measured against a reference, a PNG whose
// header asks for terabytes, a scene whose sampling produces a NaN direction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/run_command.h"
#include "image/exr_io.h"

namespace fs = std::filesystem;

namespace {

using prisme::testing::CommandResult;
using prisme::testing::runPrisme;

class HostileCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  fs::path dir_;
};

const char* kTinyScene = R"({
  "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 6]},
  "render": {"spp": 2},
  "materials": {"grey": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey"}],
  "lights": [{"type": "environment", "radiance": "d65"}]
})";

TEST_F(HostileCli, NonFiniteExposureIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "100"}) {
    CommandResult r =
        runPrisme("render " + scene + " -q --exposure " + bad + " -o " + path("out.png"));
    EXPECT_NE(r.exitCode, 0) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--exposure"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png"))) << bad;
  }
}

prisme::ExrImage flatImage(float value) {
  prisme::ExrImage img;
  img.width = 4;
  img.height = 2;
  for (const char* c : {"R", "G", "B"}) {
    img.channelNames.push_back(c);
    img.channels.emplace_back(8, value);
  }
  return img;
}

TEST_F(HostileCli, DiffRefusesAnImageWithNaNOrInfPixelsAndCountsThem) {
  prisme::ExrImage ref = flatImage(0.5f), bad = flatImage(0.5f);
  bad.channels[1][3] = std::nanf("");
  bad.channels[0][6] = INFINITY;
  prisme::writeExr(path("ref.exr"), ref);
  prisme::writeExr(path("bad.exr"), bad);
  CommandResult r = runPrisme("diff " + path("ref.exr") + " " + path("bad.exr"));
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("2 of 8 pixels are NaN or infinite (the first at x 3, y 0)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("mean 0.0000"), std::string::npos) << r.output;
}

// A profile draws the finite values and says how many it left out; a row of NaN is refused.
TEST_F(HostileCli, ProfileLeavesOutNaNPixelsAndSaysSoAndRefusesARowOfNothingElse) {
  prisme::ExrImage bad = flatImage(0.5f);
  bad.channels[1][1] = std::nanf("");  // row 0, column 1 (channel G)
  for (auto& c : bad.channels)
    for (int x = 4; x < 8; ++x) c[x] = std::nanf("");  // all of row 1
  prisme::writeExr(path("bad.exr"), bad);
  CommandResult some = runPrisme("profile " + path("bad.exr") + " --row 0 -o " + path("p0.svg"));
  EXPECT_EQ(some.exitCode, 0) << some.output;
  EXPECT_NE(
      some.output.find("warning: row 0 of " + path("bad.exr") +
                       ": 1 of its 4 values in Y are NaN or infinite (the first at column 1)"),
      std::string::npos)
      << some.output;
  std::ifstream svg(path("p0.svg"));
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("1 non-finite values left out (the first at column 1)"), std::string::npos);
  CommandResult none = runPrisme("profile " + path("bad.exr") + " --row 1 -o " + path("p1.svg"));
  EXPECT_NE(none.exitCode, 0) << none.output;
  EXPECT_NE(none.output.find("4 of its 4 values in Y are NaN or infinite"), std::string::npos)
      << none.output;
  EXPECT_FALSE(fs::exists(path("p1.svg")));
}

// A PNG chunk: length, type, data, CRC-32 of type and data (ISO 3309, as the PNG spec).
std::string chunk(const std::string& type, const std::string& data) {
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  std::string body = type + data;
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : body) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return be32(uint32_t(data.size())) + body + be32(crc ^ 0xFFFFFFFFu);
}

TEST_F(HostileCli, PngHeaderAskingForTerabytesIsRefusedBeforeDecoding) {
  // 999999 x 999999 RGB: within libpng's own limits, 3 TB to decode.
  std::string ihdr = {0, 0x0F, 0x42, 0x3F, 0, 0x0F, 0x42, 0x3F, 8, 2, 0, 0, 0};
  std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
                    chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
                    chunk("IEND", "");
  std::string file = write("huge.png", png);
  CommandResult r = runPrisme("montage " + file + " -o " + path("sheet.png"));
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("999999x999999 pixels needs 3000 GB for decoding"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("sheet.png")));
}

TEST_F(HostileCli, GlassOfHugeIndexIsRefusedInsteadOfAbortingInEmbree) {
  std::string scene = R"({
  "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 6]},
  "materials": {"glass": {"type": "dielectric", "eta": 1e20}},
  "shapes": [{"type": "sphere", "radius": 1, "material": "glass"}],
  "lights": [{"type": "environment", "radiance": 1}]
})";
  CommandResult r = runPrisme("render " + write("glass.json", scene) + " -q -o " + path("g.exr"));
  EXPECT_EQ(r.exitCode, 1) << r.output;  // an error, not an abort (134)
  EXPECT_NE(r.output.find("glass.json:3:56: error: eta 1e+20 at 300 nm is out of range"),
            std::string::npos)
      << r.output;
}

}  // namespace
