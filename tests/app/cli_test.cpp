// The prisme binary end to end: located scene errors, no output left behind, outputs and
// their metadata, determinism across thread counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/exr_io.h"
#include "image/spectral_channels.h"

namespace fs = std::filesystem;

namespace {

struct CommandResult {
  int exitCode;
  std::string output;  // stdout and stderr
};

CommandResult runPrisme(const std::string& args) {
  std::string cmd = std::string(PRISME_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// How many Fichet spectral channels an EXR has, and the shortest wavelength among them.
std::pair<int, double> spectralChannels(const prisme::ExrImage& img) {
  int count = 0;
  double lowest = 1e9;
  for (const std::string& name : img.channelNames)
    if (auto nm = prisme::parseSpectralChannel(name)) {
      ++count;
      lowest = std::min(lowest, *nm);
    }
  return {count, lowest};
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // Renders `scene` and expects failure with `message`, and no file at all in the
  // output directory afterwards (no EXR, no PNG, no temporary).
  void expectRefused(const std::string& scene, const std::string& message) {
    std::string out = (dir_ / "out").string();
    fs::create_directories(out);
    CommandResult r = runPrisme("render " + scene + " -q -o " + out + "/image.exr");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(out)) << "output left behind for " << scene;
  }
  fs::path dir_;
};

const char* kTinyScene = R"({
  "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "fov": 40, "resolution": [16, 12]},
  "render": {"spp": 4},
  "materials": {"grey": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey"}],
  "lights": [{"type": "environment", "radiance": "d65"}]
})";

TEST_F(Cli, MalformedJsonIsLocatedAndLeavesNoOutput) {
  std::string scene = write("bad.json", "{\n  \"camera\": {\"fov\": 40,}\n}\n");
  expectRefused(scene, "bad.json:2:");
  expectRefused(scene, "^");
}

TEST_F(Cli, UnknownKeyIsNamedWithTheAllowedOnes) {
  std::string text = kTinyScene;
  text.replace(text.find("\"kd\""), 4, "\"colour\"");
  std::string scene = write("unknown.json", text);
  expectRefused(scene, "unknown key 'colour'");
  expectRefused(scene, "unknown.json:4:");
}

TEST_F(Cli, MissingObjNamesThePathAndTheSceneLine) {
  std::string text = kTinyScene;
  text.replace(text.find("{\"type\": \"sphere\""), 0,
               "{\"type\": \"obj\", \"file\": \"nowhere.obj\", \"material\": \"grey\"}, ");
  std::string scene = write("missing.json", text);
  expectRefused(scene, "nowhere.obj");
  expectRefused(scene, "missing.json:5:");
}

TEST_F(Cli, ObjWithOutOfRangeIndexNamesTheObjLine) {
  write("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  std::string text = kTinyScene;
  text.replace(text.find("{\"type\": \"sphere\""), 0,
               "{\"type\": \"obj\", \"file\": \"broken.obj\", \"material\": \"grey\"}, ");
  std::string scene = write("broken.json", text);
  expectRefused(scene, "broken.obj:4:");
  expectRefused(scene, "out of range");
}

TEST_F(Cli, RenderWritesExrWithMetadataAndSpectralChannelsAndAPng) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string exr = (dir_ / "tiny.exr").string();
  CommandResult r = runPrisme("render " + scene + " -q --repr full:10 --xyz --spectral -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("samples/s"), std::string::npos);
  EXPECT_NE(r.output.find("rays/s"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "tiny.png"));
  prisme::ExrImage img = prisme::readExr(exr);
  EXPECT_EQ(img.width, 16);
  EXPECT_EQ(img.height, 12);
  EXPECT_EQ(img.stringAttributes.at("prisme:representation"), "full:10");
  EXPECT_EQ(img.stringAttributes.at("prisme:spp"), "4");
  EXPECT_EQ(img.stringAttributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_TRUE(img.stringAttributes.count("prisme:renderSeconds"));
  EXPECT_NE(img.stringAttributes.at("prisme:scene").find("tiny.json"), std::string::npos);
  auto [spectral, lowest] = spectralChannels(img);
  // full:10 over 360-830 nm: 48 bins (D65's UV share is below the UV-light threshold).
  EXPECT_NEAR(lowest, 360.0, 1e-6);
  EXPECT_EQ(spectral, 48);
  for (const char* c : {"R", "G", "B", "X", "Y", "Z"}) EXPECT_GE(img.findChannel(c), 0) << c;
}

TEST_F(Cli, UvLightExtendsTheSpectralChannelsDownTo300nm) {
  std::string text = kTinyScene;
  text.replace(text.find("\"d65\""), 5, "\"blacklight_365\"");
  std::string scene = write("uv.json", text);
  std::string exr = (dir_ / "uv.exr").string();
  CommandResult r =
      runPrisme("render " + scene + " -q --no-png --repr full:10 --spectral -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  prisme::ExrImage img = prisme::readExr(exr);
  auto [spectral, lowest] = spectralChannels(img);
  EXPECT_NEAR(lowest, 300.0, 1e-6);
  EXPECT_EQ(spectral, 54);
}

TEST_F(Cli, SameSeedWithOneAndTwoThreadsGivesBitIdenticalPixels) {
  std::string scene = write("tiny.json", kTinyScene);
  for (const char* repr : {"rgb", "hero:4"}) {
    std::string a = (dir_ / "a.exr").string(), b = (dir_ / "b.exr").string();
    ASSERT_EQ(runPrisme("render " + scene + " -q --no-png --threads 1 --seed 5 --repr " + repr +
                        " -o " + a)
                  .exitCode,
              0);
    ASSERT_EQ(runPrisme("render " + scene + " -q --no-png --threads 2 --seed 5 --repr " + repr +
                        " -o " + b)
                  .exitCode,
              0);
    prisme::ExrImage ia = prisme::readExr(a), ib = prisme::readExr(b);
    ASSERT_EQ(ia.channelNames, ib.channelNames);
    // Everything but the render time, which is metadata, must be identical bit for bit.
    for (size_t c = 0; c < ia.channels.size(); ++c)
      EXPECT_EQ(ia.channels[c], ib.channels[c]) << repr;
  }
}

TEST_F(Cli, UnknownViewIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  expectRefused(scene + " --view Nope", "Nope");
}

}  // namespace
