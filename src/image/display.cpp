#include "image/display.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <utility>

#include "core/error.h"
#include "core/math.h"

namespace OCIO = OCIO_NAMESPACE;

namespace prisme {

struct DisplayTransform::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string source;
};

namespace {

constexpr const char* kXyz = "CIE-XYZ-D65";
constexpr const char* kRec709 = "Linear Rec.709 (sRGB)";
constexpr const char* kAcescg = "ACEScg";
constexpr const char* kAces = "ACES2065-1";
constexpr const char* kRaw = "Raw";
constexpr const char* kSrgbDisplay = "sRGB - Display";
constexpr const char* kXyzDisplay = "CIE-XYZ-D65 - Display";
constexpr const char* kUntonemapped = "Un-tone-mapped";

struct Chromaticity {
  double x, y;
};

Vec3d xyzOf(Chromaticity c) {
  return {c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y};
}

// RGB -> XYZ from primaries and white (SMPTE RP 177). Computed rather than typed in so
// it matches, to double precision, the matrix OCIO derives inside the
// "DISPLAY - CIE-XYZ-D65_to_sRGB" builtin from the same chromaticities; Rec.709 white
// then lands exactly on display white. Returned as OCIO's row-major 4x4.
std::array<double, 16> rgbToXyz(Chromaticity r, Chromaticity g, Chromaticity b, Chromaticity w) {
  const Mat3d primaries(xyzOf(r), xyzOf(g), xyzOf(b));  // columns
  const Vec3d scale = glm::inverse(primaries) * xyzOf(w);
  std::array<double, 16> m44{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m44[row * 4 + col] = primaries[col][row] * scale[col];
  }
  m44[15] = 1.0;
  return m44;
}

OCIO::ConstTransformRcPtr builtin(const char* style) {
  auto t = OCIO::BuiltinTransform::Create();
  t->setStyle(style);
  return t;
}

OCIO::ColorSpaceRcPtr sceneSpace(const char* name, const char* family, const char* encoding,
                                 const char* description) {
  auto cs = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_SCENE);
  cs->setName(name);
  cs->setFamily(family);
  cs->setEncoding(encoding);
  cs->setDescription(description);
  return cs;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "(none)" : out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

OCIO::ConstConfigRcPtr buildConfig() {
  auto config = OCIO::Config::Create();
  config->setName("prisme-built-in");
  config->setDescription("prisme's default config: CIE XYZ D65 scene reference, sRGB display");

  // XYZ is the reference because the spectral integrator produces XYZ and every OCIO
  // DISPLAY builtin starts from CIE-XYZ-D65, so the common path is one transform.
  config->addColorSpace(sceneSpace(kXyz, "Utility", "scene-linear",
                                   "CIE 1931 XYZ, D65 white; the scene reference space"));

  auto rec709 = sceneSpace(kRec709, "Scene-linear", "scene-linear",
                           "Linear Rec.709 / sRGB primaries, D65 white");
  auto matrix = OCIO::MatrixTransform::Create();
  matrix->setMatrix(rgbToXyz({0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.3127, 0.3290}).data());
  rec709->setTransform(matrix, OCIO::COLORSPACE_DIR_TO_REFERENCE);
  config->addColorSpace(rec709);

  auto acescg = sceneSpace(kAcescg, "Scene-linear", "scene-linear",
                           "ACES AP1 primaries, D60 white (Bradford-adapted to D65)");
  acescg->setTransform(builtin("UTILITY - ACES-AP1_to_CIE-XYZ-D65_BFD"),
                       OCIO::COLORSPACE_DIR_TO_REFERENCE);
  config->addColorSpace(acescg);

  // Needed for the aces_interchange role, which lets OCIO convert between this config
  // and studio configs (GetProcessorFromConfigs).
  auto aces = sceneSpace(kAces, "Scene-linear", "scene-linear",
                         "ACES AP0 primaries, D60 white (Bradford-adapted to D65)");
  aces->setTransform(builtin("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD"),
                     OCIO::COLORSPACE_DIR_TO_REFERENCE);
  config->addColorSpace(aces);

  auto raw = sceneSpace(kRaw, "Utility", "data", "Values passed through unchanged");
  raw->setIsData(true);
  config->addColorSpace(raw);

  // Display reference is XYZ D65 too, so the view transform between the two references
  // is the identity: no tone mapping, values above 1 clip on the display.
  auto srgb = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_DISPLAY);
  srgb->setName(kSrgbDisplay);
  srgb->setFamily("Display");
  srgb->setEncoding("sdr-video");
  srgb->setDescription("sRGB monitor: Rec.709 primaries, piecewise sRGB encoding");
  srgb->setTransform(builtin("DISPLAY - CIE-XYZ-D65_to_sRGB"), OCIO::COLORSPACE_DIR_FROM_REFERENCE);
  config->addColorSpace(srgb);

  // The display reference itself, for the cie_xyz_d65_interchange role (display-referred
  // conversions between configs).
  auto xyzDisplay = OCIO::ColorSpace::Create(OCIO::REFERENCE_SPACE_DISPLAY);
  xyzDisplay->setName(kXyzDisplay);
  xyzDisplay->setFamily("Display");
  xyzDisplay->setEncoding("display-linear");
  xyzDisplay->setDescription("CIE 1931 XYZ, D65 white; the display reference space");
  config->addColorSpace(xyzDisplay);

  auto view = OCIO::ViewTransform::Create(OCIO::REFERENCE_SPACE_SCENE);
  view->setName(kUntonemapped);
  view->setDescription("Scene XYZ to display XYZ unchanged");
  view->setTransform(builtin("IDENTITY"), OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE);
  config->addViewTransform(view);

  config->addDisplayView("sRGB", "Standard", kUntonemapped, kSrgbDisplay, "", "", "");
  config->addDisplayView("sRGB", "Raw", "", kRaw, "", "", "");
  config->setActiveDisplays("sRGB");
  config->setActiveViews("Standard, Raw");

  config->setRole(OCIO::ROLE_SCENE_LINEAR, kRec709);
  config->setRole(OCIO::ROLE_DEFAULT, kRec709);
  config->setRole(OCIO::ROLE_REFERENCE, kXyz);
  config->setRole(OCIO::ROLE_DATA, kRaw);
  config->setRole(OCIO::ROLE_INTERCHANGE_SCENE, kAces);
  config->setRole(OCIO::ROLE_INTERCHANGE_DISPLAY, kXyzDisplay);

  config->validate();
  return config;
}

}  // namespace

DisplayTransform::DisplayTransform(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

DisplayTransform DisplayTransform::builtIn() {
  try {
    return DisplayTransform(std::make_shared<const Impl>(Impl{buildConfig(), "<built-in>"}));
  } catch (const std::exception& e) {
    throw Error(std::string("built-in OpenColorIO config is invalid: ") + e.what());
  }
}

DisplayTransform DisplayTransform::fromFile(const std::string& path) {
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
    config->validate();
    return DisplayTransform(std::make_shared<const Impl>(Impl{config, path}));
  } catch (const std::exception& e) {
    throw Error("cannot load OpenColorIO config '" + path + "': " + e.what());
  }
}

DisplayTransform DisplayTransform::fromEnvironmentOr(const std::optional<std::string>& path) {
  if (path) return fromFile(*path);
  const char* env = std::getenv("OCIO");
  if (env != nullptr && *env != '\0') return fromFile(env);
  return builtIn();
}

const std::string& DisplayTransform::source() const {
  return impl_->source;
}

std::vector<std::string> DisplayTransform::colorSpaces() const {
  std::vector<std::string> out;
  const int n = impl_->config->getNumColorSpaces();
  for (int i = 0; i < n; ++i) out.emplace_back(impl_->config->getColorSpaceNameByIndex(i));
  return out;
}

std::vector<std::string> DisplayTransform::displays() const {
  std::vector<std::string> out;
  const int n = impl_->config->getNumDisplays();
  for (int i = 0; i < n; ++i) out.emplace_back(impl_->config->getDisplay(i));
  return out;
}

std::vector<std::string> DisplayTransform::views(const std::string& display) const {
  std::vector<std::string> out;
  const int n = impl_->config->getNumViews(display.c_str());
  for (int i = 0; i < n; ++i) out.emplace_back(impl_->config->getView(display.c_str(), i));
  return out;
}

std::string DisplayTransform::defaultDisplay() const {
  return impl_->config->getDefaultDisplay();
}

std::string DisplayTransform::defaultView(const std::string& display) const {
  return impl_->config->getDefaultView(display.c_str());
}

void DisplayTransform::checkDisplayView(const std::string& display, const std::string& view) const {
  const std::vector<std::string> known = displays();
  if (!contains(known, display)) {
    throw Error("unknown OCIO display '" + display + "' in config " + source() +
                "; available displays: " + joined(known));
  }
  const std::vector<std::string> knownViews = views(display);
  if (!contains(knownViews, view)) {
    throw Error("unknown OCIO view '" + view + "' for display '" + display + "' in config " +
                source() + "; available views: " + joined(knownViews));
  }
}

std::vector<float> DisplayTransform::toDisplayFloat(const float* rgb, int width, int height,
                                                    const std::string& inputSpace,
                                                    const std::string& display,
                                                    const std::string& view) const {
  if (rgb == nullptr || width <= 0 || height <= 0) {
    throw Error("display transform: invalid image " + std::to_string(width) + "x" +
                std::to_string(height));
  }
  // getColorSpace also resolves role names such as "scene_linear".
  if (!impl_->config->getColorSpace(inputSpace.c_str())) {
    throw Error("unknown OCIO colour space '" + inputSpace + "' in config " + source() +
                "; available colour spaces: " + joined(colorSpaces()));
  }
  checkDisplayView(display, view);

  const std::size_t count = static_cast<std::size_t>(width) * height * 3;
  std::vector<float> out(rgb, rgb + count);
  try {
    auto processor = impl_->config->getProcessor(inputSpace.c_str(), display.c_str(), view.c_str(),
                                                 OCIO::TRANSFORM_DIR_FORWARD);
    OCIO::PackedImageDesc desc(out.data(), width, height, 3);
    processor->getDefaultCPUProcessor()->apply(desc);
  } catch (const std::exception& e) {
    throw Error("OpenColorIO cannot convert '" + inputSpace + "' to display '" + display +
                "', view '" + view + "': " + e.what());
  }
  return out;
}

std::uint8_t DisplayTransform::quantize8(float v) {
  // Written so that NaN fails the comparison and maps to 0.
  const float clamped = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
  return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

std::vector<std::uint8_t> DisplayTransform::toDisplay8(const float* rgb, int width, int height,
                                                       const std::string& inputSpace,
                                                       const std::string& display,
                                                       const std::string& view) const {
  const std::vector<float> values = toDisplayFloat(rgb, width, height, inputSpace, display, view);
  std::vector<std::uint8_t> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = quantize8(values[i]);
  return out;
}

}  // namespace prisme
