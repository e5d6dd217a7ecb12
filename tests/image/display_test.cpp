// The built-in OpenColorIO config and the scene-linear -> display conversion.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>

#include "core/error.h"
#include "image/display.h"

namespace prisme {
namespace {

namespace fs = std::filesystem;

constexpr const char* kXyz = "CIE-XYZ-D65";
constexpr const char* kRec709 = "Linear Rec.709 (sRGB)";

float srgbEncode(float v) {
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

std::vector<float> convert(const DisplayTransform& t, std::vector<float> rgb,
                           const std::string& space, const std::string& view = "Standard") {
  return t.toDisplayFloat(rgb.data(), static_cast<int>(rgb.size() / 3), 1, space, "sRGB", view);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DisplayTransform, BuiltInConfigValidatesAndListsItsSpaces) {
  // builtIn() runs OCIO's Config::validate() and throws if it fails.
  const DisplayTransform t = DisplayTransform::builtIn();
  const auto spaces = t.colorSpaces();
  for (const char* name : {kXyz, kRec709, "ACEScg", "ACES2065-1", "Raw"}) {
    EXPECT_NE(std::find(spaces.begin(), spaces.end(), name), spaces.end()) << name;
  }
  EXPECT_EQ(t.displays(), std::vector<std::string>{"sRGB"});
  EXPECT_EQ(t.views("sRGB"), (std::vector<std::string>{"Standard", "Raw"}));
  EXPECT_EQ(t.defaultDisplay(), "sRGB");
  EXPECT_EQ(t.defaultView("sRGB"), "Standard");
}

TEST(DisplayTransform, XyzD65WhiteMapsToDisplayWhite) {
  const DisplayTransform t = DisplayTransform::builtIn();
  std::vector<float> white{0.95047f, 1.0f, 1.08897f};
  const auto out = convert(t, white, kXyz);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], 1.0f, 1e-3f) << c;
  const auto bytes = t.toDisplay8(white.data(), 1, 1, kXyz, "sRGB", "Standard");
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{255, 255, 255}));
}

TEST(DisplayTransform, LinearRec709WhiteAndGreyAreSrgbEncoded) {
  const DisplayTransform t = DisplayTransform::builtIn();
  const auto out =
      convert(t, {1.0f, 1.0f, 1.0f, 0.18f, 0.18f, 0.18f, 0.5f, 0.02f, 0.001f}, kRec709);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], 1.0f, 1e-3f) << c;
  for (int c = 3; c < 6; ++c) EXPECT_NEAR(out[c], 0.461f, 1e-3f) << c;
  // A saturated colour checks the primaries, not only the neutral axis.
  EXPECT_NEAR(out[6], srgbEncode(0.5f), 1e-3f);
  EXPECT_NEAR(out[7], srgbEncode(0.02f), 1e-3f);
  EXPECT_NEAR(out[8], srgbEncode(0.001f), 1e-3f);
  // Role names resolve to the colour space they stand for.
  const auto viaRole = convert(t, {0.18f, 0.18f, 0.18f}, "scene_linear");
  EXPECT_NEAR(viaRole[0], 0.461f, 1e-3f);
}

TEST(DisplayTransform, AcesCgWhiteMapsToDisplayWhite) {
  const DisplayTransform t = DisplayTransform::builtIn();
  const auto out = convert(t, {1.0f, 1.0f, 1.0f}, "ACEScg");
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], 1.0f, 1e-3f) << c;
}

TEST(DisplayTransform, RawViewPassesValuesThrough) {
  const DisplayTransform t = DisplayTransform::builtIn();
  const auto out = convert(t, {0.25f, 0.5f, 2.0f}, kXyz, "Raw");
  EXPECT_EQ(out, (std::vector<float>{0.25f, 0.5f, 2.0f}));
}

TEST(DisplayTransform, UnknownViewDisplayOrSpaceErrorListsTheAvailableOnes) {
  const DisplayTransform t = DisplayTransform::builtIn();
  const float rgb[3] = {0.5f, 0.5f, 0.5f};
  const std::string view = errorOf([&] { t.toDisplay8(rgb, 1, 1, kRec709, "sRGB", "Filmic"); });
  EXPECT_NE(view.find("'Filmic'"), std::string::npos) << view;
  EXPECT_NE(view.find("'Standard'"), std::string::npos) << view;
  EXPECT_NE(view.find("'Raw'"), std::string::npos) << view;
  const std::string display = errorOf([&] { t.toDisplay8(rgb, 1, 1, kRec709, "P3", "Standard"); });
  EXPECT_NE(display.find("'P3'"), std::string::npos) << display;
  EXPECT_NE(display.find("'sRGB'"), std::string::npos) << display;
  const std::string space =
      errorOf([&] { t.toDisplay8(rgb, 1, 1, "Rec.2020", "sRGB", "Standard"); });
  EXPECT_NE(space.find("'Rec.2020'"), std::string::npos) << space;
  EXPECT_NE(space.find("'ACEScg'"), std::string::npos) << space;
}

TEST(DisplayTransform, NonFiniteAndOutOfRangeValuesAreClamped) {
  const DisplayTransform t = DisplayTransform::builtIn();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> rgb{nan, nan, nan, inf, 5.0f, -1.0f, 0.0f, 1.0f, -inf};
  const auto bytes = t.toDisplay8(rgb.data(), 3, 1, kRec709, "sRGB", "Standard");
  ASSERT_EQ(bytes.size(), 9u);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[4], 255);
  EXPECT_EQ(bytes[5], 0);
  EXPECT_EQ(bytes[6], 0);
  EXPECT_EQ(bytes[7], 255);
}

TEST(DisplayTransform, Quantize8RoundsToNearestAndClamps) {
  EXPECT_EQ(DisplayTransform::quantize8(0.0f), 0);
  EXPECT_EQ(DisplayTransform::quantize8(1.0f), 255);
  EXPECT_EQ(DisplayTransform::quantize8(0.4f / 255.0f), 0);
  EXPECT_EQ(DisplayTransform::quantize8(0.6f / 255.0f), 1);
  EXPECT_EQ(DisplayTransform::quantize8(127.6f / 255.0f), 128);
  EXPECT_EQ(DisplayTransform::quantize8(-0.5f), 0);
  EXPECT_EQ(DisplayTransform::quantize8(1.5f), 255);
  EXPECT_EQ(DisplayTransform::quantize8(std::numeric_limits<float>::quiet_NaN()), 0);
}

// A minimal OCIO v2 config with a display the built-in one does not have.
constexpr const char* kConfigYaml = R"(ocio_profile_version: 2
roles:
  default: lin
  scene_linear: lin
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  Test Display:
    - !<View> {name: Half, colorspace: half}
active_displays: []
active_views: []
colorspaces:
  - !<ColorSpace>
    name: lin
  - !<ColorSpace>
    name: half
    from_scene_reference: !<MatrixTransform> {matrix: [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1]}
)";

class DisplayTransformFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("prisme-ocio-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    configPath_ = (dir_ / "test.ocio").string();
    std::ofstream(configPath_) << kConfigYaml;
    if (const char* env = std::getenv("OCIO")) savedOcio_ = env;
  }
  void TearDown() override {
    if (savedOcio_) {
      ::setenv("OCIO", savedOcio_->c_str(), 1);
    } else {
      ::unsetenv("OCIO");
    }
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  std::string configPath_;
  std::optional<std::string> savedOcio_;
};

TEST_F(DisplayTransformFile, LoadsConfigFromFile) {
  const DisplayTransform t = DisplayTransform::fromFile(configPath_);
  EXPECT_EQ(t.source(), configPath_);
  EXPECT_EQ(t.displays(), std::vector<std::string>{"Test Display"});
  const float rgb[3] = {1.0f, 0.5f, 0.25f};
  const auto out = t.toDisplayFloat(rgb, 1, 1, "lin", "Test Display", "Half");
  EXPECT_EQ(out, (std::vector<float>{0.5f, 0.25f, 0.125f}));
}

TEST_F(DisplayTransformFile, MissingOrBrokenConfigErrorNamesThePath) {
  const std::string missing = (dir_ / "missing.ocio").string();
  const std::string message = errorOf([&] { DisplayTransform::fromFile(missing); });
  EXPECT_NE(message.find(missing), std::string::npos) << message;
  const std::string broken = (dir_ / "broken.ocio").string();
  std::ofstream(broken) << "ocio_profile_version: 2\ncolorspaces: [[[\n";
  EXPECT_NE(errorOf([&] { DisplayTransform::fromFile(broken); }).find(broken), std::string::npos);
}

TEST_F(DisplayTransformFile, ExplicitPathThenEnvironmentThenBuiltIn) {
  ::setenv("OCIO", "/nonexistent/env.ocio", 1);
  EXPECT_EQ(DisplayTransform::fromEnvironmentOr(configPath_).source(), configPath_);
  EXPECT_THROW(DisplayTransform::fromEnvironmentOr(std::nullopt), Error);
  ::setenv("OCIO", configPath_.c_str(), 1);
  EXPECT_EQ(DisplayTransform::fromEnvironmentOr(std::nullopt).source(), configPath_);
  ::unsetenv("OCIO");
  EXPECT_EQ(DisplayTransform::fromEnvironmentOr(std::nullopt).source(), "<built-in>");
  ::setenv("OCIO", "", 1);
  EXPECT_EQ(DisplayTransform::fromEnvironmentOr(std::nullopt).source(), "<built-in>");
}

}  // namespace
}  // namespace prisme
