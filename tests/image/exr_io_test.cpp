// EXR round trips, the spectral channel naming, and the atomic-write guarantee that both
// image writers rely on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "image/atomic_file.h"
#include "image/exr_io.h"
#include "image/png_io.h"
#include "image/spectral_channels.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test so "nothing else was left behind" can be checked exactly.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("prisme-image-" + std::to_string(::getpid()) + "-" +
                                         info->test_suite_name() + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename());
    return names;
  }

 private:
  fs::path path_;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

ExrImage testImage() {
  ExrImage image;
  image.width = 7;
  image.height = 5;
  image.channelNames = {"R", "G", "B", emissiveChannelName(550.0)};
  const std::size_t n = 7 * 5;
  for (std::size_t c = 0; c < image.channelNames.size(); ++c) {
    std::vector<float> plane(n);
    for (std::size_t i = 0; i < n; ++i) plane[i] = 0.37f * float(i) - 3.1f * float(c) + 1e-3f;
    image.channels.push_back(plane);
  }
  // Values a lossy path (half conversion, lossy codec) would not preserve bit for bit.
  auto& special = image.channels[0];
  special[0] = -0.0f;
  special[1] = std::numeric_limits<float>::denorm_min();
  special[2] = std::numeric_limits<float>::max();
  special[3] = std::numeric_limits<float>::infinity();
  special[4] = std::bit_cast<float>(std::uint32_t{0x7fc01234});  // NaN with a payload
  special[5] = 1.0f + std::numeric_limits<float>::epsilon();
  return image;
}

TEST(ExrIo, RoundTripOfChannelsIsBitExact) {
  ScratchDir dir;
  const ExrImage written = testImage();
  const std::string path = dir / "a.exr";
  writeExr(path, written);
  const ExrImage read = readExr(path);
  EXPECT_EQ(read.width, written.width);
  EXPECT_EQ(read.height, written.height);
  ASSERT_EQ(read.channelNames.size(), written.channelNames.size());
  for (std::size_t c = 0; c < written.channelNames.size(); ++c) {
    const int index = read.findChannel(written.channelNames[c]);
    ASSERT_GE(index, 0) << written.channelNames[c];
    const auto& got = read.channels[index];
    const auto& want = written.channels[c];
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(want[i]))
          << written.channelNames[c] << " pixel " << i;
    }
  }
}

TEST(ExrIo, RoundTripOfStringAttributes) {
  ScratchDir dir;
  ExrImage image = testImage();
  image.stringAttributes = {{"prisme:scene", "scenes/cornell.json"},
                            {"prisme:note", "caf\xc3\xa9, 100% \"quoted\"\nsecond line"},
                            {"prisme:empty", ""}};
  addSpectralLayoutAttributes(image);
  const std::string path = dir / "meta.exr";
  writeExr(path, image);
  const ExrImage read = readExr(path);
  for (const auto& [key, value] : image.stringAttributes) {
    ASSERT_TRUE(read.stringAttributes.count(key)) << key;
    EXPECT_EQ(read.stringAttributes.at(key), value) << key;
  }
  EXPECT_EQ(read.stringAttributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_EQ(read.stringAttributes.at("emissiveUnits"), "W.m^-2.sr^-1");
}

TEST(ExrIo, WritesZipCompressedFloatChannels) {
  ScratchDir dir;
  const std::string path = dir / "zip.exr";
  writeExr(path, testImage());
  Imf::InputFile file(path.c_str());
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
  int count = 0;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    ++count;
  }
  EXPECT_EQ(count, 4);
}

TEST(ExrIo, ReadsImagesWhoseDataWindowDoesNotStartAtOrigin) {
  ScratchDir dir;
  const std::string path = dir / "window.exr";
  const Imath::Box2i window({10, -3}, {12, -2});  // 3 x 2 pixels
  std::vector<float> values{1, 2, 3, 4, 5, 6};
  {
    Imf::Header header(Imath::Box2i({0, -5}, {20, 5}), window);
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice::Make(Imf::FLOAT, values.data(), window));
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(2);
  }
  const ExrImage read = readExr(path);
  ASSERT_EQ(read.width, 3);
  ASSERT_EQ(read.height, 2);
  EXPECT_EQ(read.channels.at(0), values);
}

TEST(ExrIo, MalformedImagesAreRejectedAndLeaveNoFile) {
  ScratchDir dir;
  const std::string path = dir / "bad.exr";
  ExrImage shortPlane = testImage();
  shortPlane.channels[1].pop_back();
  EXPECT_THROW(writeExr(path, shortPlane), Error);
  ExrImage duplicate = testImage();
  duplicate.channelNames[1] = "R";
  EXPECT_THROW(writeExr(path, duplicate), Error);
  ExrImage clash = testImage();
  clash.stringAttributes["compression"] = "none";  // predefined attribute of another type
  try {
    writeExr(path, clash);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ExrIo, ReadErrorNamesThePath) {
  ScratchDir dir;
  const std::string path = dir / "not-an.exr";
  writeText(path, "this is not an OpenEXR file");
  try {
    readExr(path);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + "': it is not an OpenEXR file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(readExr(dir / "missing.exr"), Error);
  // A PNG given where an EXR is expected is named as one.
  const std::string png = dir / "image.png";
  const std::uint8_t rgb[3] = {1, 2, 3};
  writePng8(png, rgb, 1, 1);
  try {
    readExr(png);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("it is not an OpenEXR file (it is a PNG)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExrIo, DataWindowBeyondTheMachinesMemoryIsRefusedBeforeAllocating) {
  ScratchDir dir;
  const std::string path = dir / "huge.exr";
  {
    // A valid header declaring 10^6 x 10^6 pixels (4 TB as floats); no pixel is written,
    // so the file stays a few megabytes (its line offset table).
    const Imath::Box2i window({0, 0}, {999999, 999999});
    Imf::Header header(window, window, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y,
                       Imf::NO_COMPRESSION);
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::OutputFile out(path.c_str(), header);
  }
  try {
    readExr(path);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("1000000x1000000 pixels in 1 channels needs 4000 GB"), std::string::npos)
        << message;
    EXPECT_NE(message.find("this machine has"), std::string::npos) << message;
  }
}

TEST(SpectralChannels, EmissiveNamesUseCommaAndSixDecimals) {
  EXPECT_EQ(emissiveChannelName(550.0), "S0.550,000000nm");
  EXPECT_EQ(emissiveChannelName(432.5), "S0.432,500000nm");
  EXPECT_EQ(emissiveChannelName(380.0), "S0.380,000000nm");
  EXPECT_EQ(emissiveChannelName(612.345678), "S0.612,345678nm");
}

TEST(SpectralChannels, EmissiveNamesParseBackToTheWavelength) {
  for (double nm : {360.0, 380.0, 432.5, 550.0, 612.345678, 780.25, 830.0}) {
    const auto parsed = parseSpectralChannel(emissiveChannelName(nm));
    ASSERT_TRUE(parsed.has_value()) << emissiveChannelName(nm);
    EXPECT_NEAR(*parsed, nm, 1e-6) << emissiveChannelName(nm);
  }
}

TEST(SpectralChannels, AcceptsStokesReflectiveAndOtherUnits) {
  EXPECT_DOUBLE_EQ(parseSpectralChannel("S1.500,000000nm").value_or(-1), 500.0);
  EXPECT_DOUBLE_EQ(parseSpectralChannel("S3.401,250000nm").value_or(-1), 401.25);
  EXPECT_DOUBLE_EQ(parseSpectralChannel("T.650,000000nm").value_or(-1), 650.0);
  EXPECT_DOUBLE_EQ(parseSpectralChannel("S0.550nm").value_or(-1), 550.0);
  EXPECT_NEAR(parseSpectralChannel("S0.0,55um").value_or(-1), 550.0, 1e-9);
  EXPECT_NEAR(parseSpectralChannel("T.5,5e-7m").value_or(-1), 550.0, 1e-9);
  EXPECT_NEAR(parseSpectralChannel("S0.545THz").value_or(-1), 299792458.0 / 545e12 * 1e9, 1e-9);
}

TEST(SpectralChannels, RejectsNamesThatAreNotSpectral) {
  for (const char* name : {"",
                           "R",
                           "Y",
                           "A",
                           "S0",
                           "S0.",
                           "S0.abc",
                           "S0.nm",
                           "S0.550",
                           "S0.550,000000",
                           "S0.550,000000xm",
                           "S0.550,000000nmx",
                           "S4.550nm",
                           "T550nm",
                           "S0.-550nm",
                           "S0.550.0nm",
                           "S0.,nm",
                           "s0.550nm",
                           "S0.0nm",
                           "diffuse.S0.550nm"}) {
    EXPECT_FALSE(parseSpectralChannel(name).has_value()) << '"' << name << '"';
  }
}

TEST(SpectralChannels, LayoutAttributes) {
  ExrImage image;
  addSpectralLayoutAttributes(image);
  EXPECT_EQ(image.stringAttributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_EQ(image.stringAttributes.at("emissiveUnits"), "W.m^-2.sr^-1");
}

TEST(ExrIo, UintChannelsRoundTripBitExact) {
  ScratchDir dir;
  const std::string path = (dir / "u.exr").string();
  ExrImage image;
  image.width = 2;
  image.height = 2;
  image.channelNames = {"R"};
  image.channels = {{0.f, 1.f, 2.f, 3.f}};
  image.uintChannelNames = {"prisme.resume.kept"};
  image.uintChannels = {{0u, 1u, 0xffffffffu, 0x7fc00001u}};
  writeExr(path, image);
  ExrImage back = readExr(path);
  EXPECT_EQ(back.channelNames, image.channelNames);
  EXPECT_EQ(back.uintChannelNames, image.uintChannelNames);
  EXPECT_EQ(back.uintChannels, image.uintChannels);
}

TEST(AtomicOutput, TemporaryIsHiddenUniqueAndInTheSameDirectory) {
  ScratchDir dir;
  const fs::path target = dir / "render.exr";
  AtomicOutput a(target);
  AtomicOutput b(target);
  EXPECT_EQ(a.tempPath().parent_path(), target.parent_path());
  EXPECT_EQ(a.tempPath().filename().string().rfind(".prisme-", 0), 0u) << a.tempPath();
  EXPECT_NE(a.tempPath(), b.tempPath());
  // Created exclusively at construction, as a regular file (never through a symlink).
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(a.tempPath())));
}

TEST(AtomicOutput, FailedWriteLeavesNeitherFinalFileNorTemporary) {
  ScratchDir dir;
  const fs::path target = dir / "render.exr";
  try {
    AtomicOutput out(target);
    writeText(out.tempPath(), "half an ima");
    ASSERT_TRUE(fs::exists(out.tempPath()));
    throw std::runtime_error("renderer interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicOutput, FailedWriteKeepsThePreviousFile) {
  ScratchDir dir;
  const fs::path target = dir / "render.png";
  writeText(target, "previous render");
  {
    AtomicOutput out(target);
    writeText(out.tempPath(), "partial");
  }
  EXPECT_EQ(readAll(target), "previous render");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"render.png"});
}

TEST(AtomicOutput, SuccessfulWriteLeavesOnlyTheFinalFile) {
  ScratchDir dir;
  const fs::path target = dir / "render.exr";
  writeText(target, "previous render");
  {
    AtomicOutput out(target);
    writeText(out.tempPath(), "new render");
    out.commit();
    EXPECT_TRUE(out.committed());
  }
  EXPECT_EQ(readAll(target), "new render");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"render.exr"});
}

TEST(AtomicOutput, ErrorsNameThePathAndTheReason) {
  ScratchDir dir;
  const fs::path missingDir = dir / "no-such-dir" / "x.exr";
  try {
    AtomicOutput out(missingDir);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missingDir.string()), std::string::npos) << e.what();
  }
  // Committing after the temporary vanished reports the OS error with both names.
  const fs::path target = dir / "y.exr";
  AtomicOutput out(target);
  fs::remove(out.tempPath());
  try {
    out.commit();
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find("No such file"), std::string::npos) << message;
  }
  EXPECT_FALSE(out.committed());
}

// A header declaring an attribute larger than the file is refused before OpenEXR allocates
// the declared size (a 5 KB file declaring a 1.9 GB string once cost 1.9 GB of memory).
TEST(ExrIo, AnAttributeLargerThanTheFileIsRefusedNamingIt) {
  const fs::path path =
      fs::temp_directory_path() / ("prisme_exr_attr_" + std::to_string(::getpid()) + ".exr");
  ExrImage image;
  image.width = image.height = 4;
  image.channelNames = {"Y"};
  image.channels = {std::vector<float>(16, 0.5f)};
  image.stringAttributes["prisme:note"] = "abc";
  writeExr(path.string(), image);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string key("prisme:note\0string\0", 19);
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  for (int b = 0; b < 4; ++b) bytes[at + key.size() + b] = b == 3 ? '\x7f' : '\xff';
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  try {
    readExr(path.string());
    ADD_FAILURE() << "read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the attribute 'prisme:note' declares 2147483647 bytes"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

}  // namespace
}  // namespace prisme
