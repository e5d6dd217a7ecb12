#include "scene/float_texture_value.h"

#include <cmath>
#include <sstream>

#include "core/format.h"
#include "scene/json_reader.h"
#include "scene/spectrum_value.h"
#include "scene/texture_options.h"

namespace prisme {
namespace {

std::shared_ptr<const ScalarImage> loadScalarImage(const json::Value& file, const char* key,
                                                   TextureEncoding encoding, TextureChannel channel,
                                                   float s, bool pyramid) {
  const std::string path = resolveScenePath(file, file.asString()).string();
  std::ostringstream id;
  id << path << '|' << static_cast<int>(encoding) << '|' << static_cast<int>(channel) << '|' << s
     << '|' << pyramid;
  return sharedImage<ScalarImage>(id.str(), [&]() -> std::shared_ptr<const ScalarImage> {
    if (tiledSceneTexture(file, key, path, encoding, ScalarImage::residentBytes, pyramid))
      return tiledSceneImage<ScalarImage>(
          file, key, path, encoding, std::string("a ") + key,
          [&](std::shared_ptr<const TexelFile> f, size_t& nonFinite) {
            return ScalarImage::tiled(
                std::move(f), [channel, s](const Vec3& c) { return channelValue(c, channel) * s; },
                pyramid, nonFinite);
          });
    DecodedImage d = readSceneTexture(file, key, path, encoding, std::string("a ") + key);
    std::vector<float> values(d.rgb.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = channelValue(d.rgb[i], channel) * s;
    return std::make_shared<const ScalarImage>(d.width, d.height, std::move(values), pyramid);
  });
}

FloatRemap remap(json::ObjectReader& r) {
  return namedChoice<FloatRemap, 3>(
      r, "remap",
      {{{"none", FloatRemap::None}, {"sqrt", FloatRemap::Sqrt}, {"square", FloatRemap::Square}}},
      FloatRemap::None);
}

FloatTexturePtr imageTexture(const json::Value& v, const char* key,
                             const FloatTextureDefaults& defaults) {
  json::ObjectReader r(v, std::string(key) + " texture");
  const json::Value& file = r.required("texture");
  if (!file.isString())
    throw file.error("expected the texture's file name, found " +
                     std::string(json::describe(file.type())));
  auto t = std::make_shared<FloatTexture>();
  t->kind = FloatTexture::Kind::Image;
  float s = 1.0f;
  if (const json::Value* sv = r.optional("scale")) {
    if (!sv->isNumber() || !(sv->asNumber() >= 0.0 && sv->asNumber() <= 1e30))
      throw sv->error(std::string(key) + " texture scale must be a finite number >= 0");
    s = static_cast<float>(sv->asNumber());
  }
  t->mapping = textureMapping(r);
  t->wrap = textureWrap(r);
  t->filter = textureFilter(r);
  TextureEncoding encoding = textureEncoding(r, defaults.encoding);
  TextureChannel channel =
      namedChoice<TextureChannel, 4>(r, "channel",
                                     {{{"luminance", TextureChannel::Luminance},
                                       {"r", TextureChannel::R},
                                       {"g", TextureChannel::G},
                                       {"b", TextureChannel::B}}},
                                     defaults.channel);
  t->remap = remap(r);
  r.finish();
  t->image =
      loadScalarImage(file, key, encoding, channel, s, t->filter == TextureFilter::Trilinear);
  return t;
}

FloatTexturePtr checkerboard(const json::Value& v, const char* key) {
  json::ObjectReader r(v, std::string(key) + " checkerboard");
  const json::Value& squares = checkerboardSquares(r, "numbers");
  auto t = std::make_shared<FloatTexture>();
  t->kind = FloatTexture::Kind::Checkerboard;
  t->mapping = textureMapping(r);
  t->remap = remap(r);
  r.finish();
  float ab[2];
  for (size_t i = 0; i < 2; ++i) {
    const json::Value& sq = squares[i];
    if (!sq.isNumber() || !(std::abs(sq.asNumber()) <= 1e30))
      throw sq.error(std::string("a ") + key +
                     " checkerboard square takes a finite number, found " +
                     std::string(json::describe(sq.type())));
    ab[i] = static_cast<float>(sq.asNumber());
  }
  t->a = ab[0];
  t->b = ab[1];
  return t;
}

}  // namespace

float channelValue(const Vec3& rgb, TextureChannel channel) {
  switch (channel) {
    case TextureChannel::R:
      return rgb.x;
    case TextureChannel::G:
      return rgb.y;
    case TextureChannel::B:
      return rgb.z;
    case TextureChannel::Luminance:
      break;
  }
  // Rec. 709 / sRGB luminance of linear values (ITU-R BT.709); exactly the grey of a grey texel.
  if (rgb.x == rgb.y && rgb.y == rgb.z) return rgb.x;
  return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z;
}

FloatTexturePtr parseFloatTexture(const json::Value& v, const char* key,
                                  const FloatTextureDefaults& defaults) {
  if (v.find("texture") && v.find("checkerboard"))
    throw v.keyError("checkerboard",
                     "give either 'texture' (an image) or 'checkerboard', not both");
  return v.find("texture") ? imageTexture(v, key, defaults) : checkerboard(v, key);
}

std::array<FloatTextureExtreme, 2> floatTextureExtremes(const json::Value& v,
                                                        const FloatTexture& t) {
  const std::string remapped = t.remap == FloatRemap::Sqrt     ? ", after its sqrt remap"
                               : t.remap == FloatRemap::Square ? ", after its square remap"
                                                               : "";
  std::array<FloatTextureExtreme, 2> out;
  out[0].value = t.minValue();
  out[1].value = t.maxValue();
  if (t.kind == FloatTexture::Kind::Checkerboard) {
    const json::Value& squares = *v.find("checkerboard");
    const bool aSmaller = t.a <= t.b;
    out[0].at = &squares[aSmaller ? 0 : 1];
    out[1].at = &squares[aSmaller ? 1 : 0];
    out[0].note = " (the checkerboard's smaller square" + remapped + ")";
    out[1].note = " (the checkerboard's larger square" + remapped + ")";
    return out;
  }
  const ScalarImage& image = *t.image;
  const json::Value& file = *v.find("texture");
  auto texel = [&](size_t i, const char* which) {
    const int x = static_cast<int>(i % static_cast<size_t>(image.width()));
    const int y = static_cast<int>(i / static_cast<size_t>(image.width()));
    // Rows count from the top in image viewers; row 0 here is the bottom (v = 0).
    return std::string(" (the ") + which + " texel of '" + file.asString() + "', " +
           formatNumber(image.texel(i)) + " at column " + std::to_string(x) + ", row " +
           std::to_string(image.height() - 1 - y) + " from the top" + remapped + ")";
  };
  out[0].at = out[1].at = &file;
  out[0].note = texel(image.minTexel(), "smallest");
  out[1].note = texel(image.maxTexel(), "largest");
  if (t.wrap == TextureWrap::Black && out[0].value == 0.0 && image.texel(image.minTexel()) > 0.0f)
    out[0].note = " (the black border of '" + file.asString() + "')";
  return out;
}

}  // namespace prisme
