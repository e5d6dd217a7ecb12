#include "scene/texture_value.h"

#include <array>
#include <cmath>
#include <sstream>

#include "scene/json_reader.h"
#include "scene/spectral_texture_value.h"
#include "scene/spectrum_value.h"
#include "scene/texture_options.h"
#include "textures/image_file.h"

namespace prisme {
namespace {

// "scale": a number or [r, g, b], each finite and >= 0.
Vec3 scale(json::ObjectReader& r, const char* key) {
  const json::Value* v = r.optional("scale");
  if (!v) return Vec3(1.0f);
  auto one = [&](const json::Value& x) {
    if (!x.isNumber() || !(x.asNumber() >= 0.0 && x.asNumber() <= 1e30))
      throw x.error(std::string(key) + " texture scale must be a finite number >= 0");
    return static_cast<float>(x.asNumber());
  };
  if (v->isNumber()) return Vec3(one(*v));
  if (!v->isArray() || v->size() != 3)
    throw v->error(std::string(key) + " texture scale: expected a number or [r, g, b]");
  return Vec3(one((*v)[0]), one((*v)[1]), one((*v)[2]));
}

std::shared_ptr<const TextureImage> loadImage(const json::Value& file, const char* key,
                                              TextureEncoding encoding, Vec3 s, bool pyramid) {
  const std::string path = resolveScenePath(file, file.asString()).string();
  std::ostringstream id;
  id << path << '|' << static_cast<int>(encoding) << '|' << s.x << ',' << s.y << ',' << s.z << '|'
     << pyramid;
  return sharedImage<TextureImage>(id.str(), [&]() -> std::shared_ptr<const TextureImage> {
    if (tiledSceneTexture(file, key, path, encoding, TextureImage::residentBytes, pyramid))
      return tiledSceneImage<TextureImage>(
          file, key, path, encoding, "a reflectance",
          [&](std::shared_ptr<const TexelFile> f, size_t& nonFinite) {
            return TextureImage::tiled(std::move(f), s, pyramid, nonFinite);
          });
    DecodedImage d = readSceneTexture(file, key, path, encoding, "a reflectance");
    for (Vec3& c : d.rgb) c *= s;
    return std::make_shared<const TextureImage>(d.width, d.height, std::move(d.rgb), pyramid);
  });
}

TexturePtr imageTexture(const json::Value& v, const char* key) {
  json::ObjectReader r(v, std::string(key) + " texture");
  const json::Value& file = r.required("texture");
  if (!file.isString())
    throw file.error("expected the texture's file name, found " +
                     std::string(json::describe(file.type())));
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::Image;
  Vec3 s = scale(r, key);
  t->mapping = textureMapping(r);
  t->wrap = textureWrap(r);
  t->filter = textureFilter(r);
  TextureEncoding encoding = textureEncoding(r, TextureEncoding::Auto);
  r.finish();
  const bool pyramid = t->filter == TextureFilter::Trilinear;
  if (isSpectralTextureFile(resolveScenePath(file, file.asString()).string())) {
    t->kind = SpectrumTexture::Kind::SpectralImage;
    t->spectral = loadSpectralTexture(v, file, key, pyramid);
    return t;
  }
  t->image = loadImage(file, key, encoding, s, pyramid);
  return t;
}

TexturePtr checkerboard(const json::Value& v, const char* key) {
  json::ObjectReader r(v, std::string(key) + " checkerboard");
  const json::Value& squares = checkerboardSquares(r, "spectra");
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::Checkerboard;
  t->mapping = textureMapping(r);
  r.finish();
  std::array<CurvePtr, 2> curves;
  for (size_t i = 0; i < 2; ++i) {
    const json::Value& sq = squares[i];
    if (isTextureValue(sq)) throw sq.error("a checkerboard square takes a spectrum, not a texture");
    curves[i] = parseSpectrum(sq, SpectrumRole::Reflectance);
    if (curves[i]->maxValue() > 1.0)
      throw sq.error(std::string(key) + " checkerboard square exceeds 1 at some wavelength: a " +
                     "surface cannot reflect more light than it receives");
  }
  t->a = curves[0];
  t->b = curves[1];
  return t;
}

}  // namespace

bool isTextureValue(const json::Value& v) {
  return v.isObject() && (v.find("texture") || v.find("checkerboard"));
}

TexturePtr parseTexture(const json::Value& v, const char* key) {
  if (v.find("texture") && v.find("checkerboard"))
    throw v.keyError("checkerboard",
                     "give either 'texture' (an image) or 'checkerboard', not both");
  return v.find("texture") ? imageTexture(v, key) : checkerboard(v, key);
}

}  // namespace prisme
