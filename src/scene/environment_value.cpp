#include "scene/environment_value.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/format.h"
#include "core/memory_budget.h"
#include "core/suggest.h"
#include "image/exr_io.h"
#include "lights/environment_map.h"
#include "scene/spectrum_value.h"
#include "scene/transform_value.h"
#include "spectral/rgb_upsampling.h"

namespace prisme {
namespace {

// What the map holds per texel once loaded: the RGB, its fitted spectrum, the two levels
// of the sampling distribution and, while building, their double-precision weights.
constexpr uint64_t kBytesPerTexel = 12 + 16 + 8 + 16;

struct TexelProblems {
  uint64_t nonFinite = 0, negative = 0;
  std::string first;  // the first bad value, in reading order
};

TexelProblems findBadTexels(const ExrImage& image, const int channels[3]) {
  static constexpr const char* kNames[3] = {"R", "G", "B"};
  TexelProblems p;
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    bool nonFinite = false, negative = false;
    for (int c = 0; c < 3; ++c) {
      float v = image.channels[channels[c]][i];
      bool bad = !std::isfinite(v) || v < 0.0f;
      if (bad && p.first.empty())
        p.first = "texel (" + std::to_string(i % image.width) + ", " +
                  std::to_string(i / image.width) + ") has " + kNames[c] + " = " + formatNumber(v);
      nonFinite |= !std::isfinite(v);
      negative |= v < 0.0f;
    }
    p.nonFinite += nonFinite;
    p.negative += negative && !nonFinite;
  }
  return p;
}

std::shared_ptr<const EnvironmentMap> loadMap(const json::Value& at, const std::string& file,
                                              const Mat3& rotation, EnvironmentLayout layout) {
  std::filesystem::path path = resolveScenePath(at, file);
  std::error_code ec;
  const std::string where = " (resolved to " + displayPath(path) + ")";
  if (!std::filesystem::exists(path, ec))
    throw at.error("environment map '" + file + "' not found" + where);
  if (std::filesystem::is_directory(path, ec))
    throw at.error("environment map '" + file + "' is a directory" + where);
  ExrImage image;
  try {
    image = readExr(path.string());
  } catch (const Error& e) {
    throw at.error("environment map '" + file + "' is not a readable OpenEXR image: " + e.what());
  }
  int channels[3];
  std::string found;
  for (const std::string& name : image.channelNames) found += (found.empty() ? "" : ", ") + name;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    channels[c] = image.findChannel(names[c]);
    if (channels[c] < 0)
      throw at.error("environment map '" + file + "' has no " + names[c] +
                     " channel (it has: " + (found.empty() ? "none" : found) +
                     "); the map must hold linear Rec.709 R, G and B");
  }
  if (layout == EnvironmentLayout::LatLong && image.width != 2 * image.height)
    throw at.error("environment map '" + file + "' is " + std::to_string(image.width) + " x " +
                   std::to_string(image.height) +
                   "; a latitude-longitude map is exactly twice as wide as it is high" +
                   (image.width == image.height
                        ? " (a square map in pbrt-v4's equal-area layout takes \"layout\": "
                          "\"equal_area\")"
                        : ""));
  if (layout == EnvironmentLayout::EqualArea && image.width != image.height)
    throw at.error("environment map '" + file + "' is " + std::to_string(image.width) + " x " +
                   std::to_string(image.height) + "; an equal-area map is square");
  const uint64_t texels = static_cast<uint64_t>(image.width) * image.height;
  if (auto tooBig = exceedsMemory(saturatingBytes(texels, kBytesPerTexel),
                                  "environment map '" + file + "'", "its texels and distribution"))
    throw at.error(*tooBig);
  TexelProblems bad = findBadTexels(image, channels);
  if (bad.nonFinite + bad.negative > 0)
    throw at.error("environment map '" + file + "' has " + std::to_string(bad.nonFinite) +
                   " non-finite and " + std::to_string(bad.negative) + " negative texel" +
                   (bad.nonFinite + bad.negative == 1 ? "" : "s") + " of " +
                   std::to_string(texels) + " (first: " + bad.first +
                   "); radiance must be finite and >= 0");
  std::vector<Vec3> rgb(texels);
  for (size_t i = 0; i < texels; ++i)
    rgb[i] = Vec3(image.channels[channels[0]][i], image.channels[channels[1]][i],
                  image.channels[channels[2]][i]);
  return std::make_shared<EnvironmentMap>(image.width, image.height, std::move(rgb), rotation,
                                          EnvironmentSampling::Luminance, layout);
}

}  // namespace

Mat3 parseEnvironmentRotation(const json::Value& value) {
  if (!value.isArray())
    throw value.error("expected an array of rotate steps for 'rotation', found " +
                      std::string(json::describe(value.type())));
  for (size_t i = 0; i < value.size(); ++i) {
    const json::Value& step = value[i];
    if (!step.isObject()) continue;  // parseTransform says what a step must be
    for (const json::Member& m : step.members())
      if (m.key != "rotate")
        throw step.keyError(m.key, "an environment 'rotation' takes only 'rotate' steps: '" +
                                       m.key + "' has no meaning for directions at infinity");
  }
  return Mat3(parseTransform(value));
}

void parseEnvironmentMap(json::ObjectReader& r, LightDescription& light) {
  const json::Value& mapValue = r.required("map");
  std::string file = r.requiredString("map");
  double scale = r.number("scale", 1.0);
  if (!(scale >= 0.0 && std::isfinite(scale)))
    throw r.object().find("scale")->error("light scale " + formatNumber(scale) + " must be >= 0");
  Mat3 rotation(1.0f);
  if (const json::Value* rot = r.optional("rotation")) rotation = parseEnvironmentRotation(*rot);
  EnvironmentLayout layout = EnvironmentLayout::LatLong;
  if (const json::Value* l = r.optional("layout")) {
    const std::string name = r.string("layout", "");
    if (name == "equal_area")
      layout = EnvironmentLayout::EqualArea;
    else if (name != "lat_long")
      throw l->error("unknown environment layout '" + name +
                     "'; known: lat_long (2:1 latitude-longitude), equal_area (pbrt-v4's square "
                     "octahedral map)" +
                     didYouMean(name, {"lat_long", "equal_area"}));
  }
  light.kind = LightDescription::Kind::Environment;
  // The colour space's illuminant at the light's scale; the texels multiply it.
  light.spectrum = std::make_shared<RgbIlluminantCurve>(Vec3d(scale));
  light.map = loadMap(mapValue, file, rotation, layout);
  float brightest = 0.0f;
  for (int i = 0; i < light.map->width() * light.map->height(); ++i) {
    const Vec3& t = light.map->rgb(i);
    brightest = std::max({brightest, t.x, t.y, t.z});
  }
  const json::Value* scaleValue = r.object().find("scale");
  checkEmissionFits(ScaledCurve(light.spectrum, brightest), scaleValue ? *scaleValue : mapValue,
                    "the environment map's brightest texel times its scale");
}

}  // namespace prisme
