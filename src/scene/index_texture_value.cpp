#include "scene/index_texture_value.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "core/format.h"
#include "scene/json_reader.h"
#include "scene/spectral_texture_value.h"
#include "scene/spectrum_value.h"
#include "scene/texture_options.h"
#include "scene/texture_value.h"
#include "spectral/rgb_upsampling.h"

namespace prisme {
namespace {

// The smallest value of a texel's spectrum over [kLambdaMinUv, kLambdaMax]: the sigmoid is
// increasing in its quadratic, so the minimum lies at an end of the range or at the
// quadratic's vertex when that is a minimum inside it.
double texelMinimum(const TexelSpectrum& s) {
  auto at = [&](double nm) { return static_cast<double>(s.eval(static_cast<float>(nm))); };
  double low = std::min(at(kLambdaMinUv), at(kLambdaMax));
  if (s.a > 0.0f) {
    const double vertex =
        TexelSpectrum::kCentreNm - TexelSpectrum::kHalfRangeNm * s.b / (2.0 * s.a);
    if (vertex > kLambdaMinUv && vertex < kLambdaMax) low = std::min(low, at(vertex));
  }
  return low;
}

std::string texelName(const TextureImage& image, int level, size_t i) {
  const TextureImage::Level& l = image.level(level);
  const int x = static_cast<int>(i % static_cast<size_t>(l.width));
  const int row = l.height - 1 - static_cast<int>(i / static_cast<size_t>(l.width));
  return "texel at column " + std::to_string(x) + ", row " + std::to_string(row) + " from the top" +
         (level > 0 ? " of MIP level " + std::to_string(level) : "");
}

// An index image as held for every material that names it: the texels divided by
// `divisor` (twice the largest channel) so that nothing is clamped, checked to be indices.
struct IndexImage {
  std::shared_ptr<const TextureImage> image;
  float divisor;
};

std::shared_ptr<const IndexImage> readIndexImage(const json::Value& file, const char* key,
                                                 const std::string& path, TextureEncoding encoding,
                                                 double scale, IndexSign sign, bool pyramid) {
  DecodedImage d = readSceneTexture(file, key, path, encoding, "an index of refraction");
  float largest = 0.0f;
  for (size_t i = 0; i < d.rgb.size(); ++i) {
    const Vec3 c = d.rgb[i] * static_cast<float>(scale);
    const float low = std::min({c.x, c.y, c.z});
    if (low < 0.0f || (sign == IndexSign::Positive && low == 0.0f))
      throw file.error(
          std::string(key) + ": texture '" + file.asString() + "' has a " +
          (low < 0.0f ? "negative" : "zero") + " channel (" + formatNumber(low) + ") at column " +
          std::to_string(i % static_cast<size_t>(d.width)) + ", row " +
          std::to_string(d.height - 1 - static_cast<int>(i / static_cast<size_t>(d.width))) +
          " from the top; " + key +
          (sign == IndexSign::Positive ? " must be positive" : " must be >= 0"));
    largest = std::max({largest, c.x, c.y, c.z});
  }
  // A black k image is k = 0 everywhere: any divisor serves.
  const float divisor = largest > 0.0f ? 2.0f * largest : 1.0f;
  if (!indexFitsFloat(divisor))
    throw file.error(std::string(key) + ": texture '" + file.asString() + "' reaches " +
                     formatNumber(largest) +
                     ", out of range: its fourth power does not fit a float (indices of real "
                     "materials are below 100)");
  for (Vec3& c : d.rgb) c = c * static_cast<float>(scale) / divisor;
  auto image = std::make_shared<const TextureImage>(d.width, d.height, std::move(d.rgb), pyramid);
  // Every value a lookup returns is a convex combination of the texels' spectra of its levels.
  for (int level = 0; level < image->levels(); ++level) {
    const std::vector<TexelSpectrum>& spectra = image->level(level).spectra;
    for (size_t i = 0; i < spectra.size(); ++i) {
      const double low = divisor * texelMinimum(spectra[i]);
      if (sign == IndexSign::Positive && !(low > 0.0 && indexFitsFloat(low)))
        throw file.error(std::string(key) + ": texture '" + file.asString() + "' upsamples to " +
                         formatNumber(low) + " at some wavelength at its " +
                         texelName(*image, level, i) + "; " + key +
                         " must be positive, with an inverse square that fits a float (a "
                         "saturated colour has a spectrum near 0 somewhere)");
    }
  }
  return std::make_shared<const IndexImage>(IndexImage{std::move(image), divisor});
}

TexturePtr indexImage(const json::Value& v, const char* key, IndexSign sign, CurvePtr& standIn) {
  json::ObjectReader r(v, std::string(key) + " texture");
  const json::Value& file = r.required("texture");
  if (!file.isString())
    throw file.error("expected the texture's file name, found " +
                     std::string(json::describe(file.type())));
  double scale = 1.0;
  if (const json::Value* sv = r.optional("scale")) {
    if (!sv->isNumber() || !(sv->asNumber() > 0.0 && sv->asNumber() <= 1e30))
      throw sv->error(std::string(key) + " texture scale must be a finite number > 0");
    scale = sv->asNumber();
  }
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::Image;
  t->mapping = textureMapping(r);
  t->wrap = textureWrap(r);
  t->filter = textureFilter(r);
  TextureEncoding encoding = textureEncoding(r, TextureEncoding::Auto);
  r.finish();
  const std::string path = resolveScenePath(file, file.asString()).string();
  if (isSpectralTextureFile(path))
    throw file.error(std::string(key) + ": '" + file.asString() +
                     "' is a spectral image of reflectances; an index texture takes an RGB image");
  const bool pyramid = t->filter == TextureFilter::Trilinear;
  std::ostringstream id;
  id << path << "|index|" << static_cast<int>(encoding) << '|' << scale << '|' << pyramid << '|'
     << static_cast<int>(sign);
  // Read and checked once while any material holds it: the checks depend only on the id.
  std::shared_ptr<const IndexImage> held = sharedImage<IndexImage>(
      id.str(), [&] { return readIndexImage(file, key, path, encoding, scale, sign, pyramid); });
  // Aliasing: the texture holds the cache entry, so the entry lives as long as any texture.
  t->image = std::shared_ptr<const TextureImage>(held, held->image.get());
  t->valueScale = held->divisor;
  const TextureImage& image = *t->image;
  const float divisor = held->divisor;
  const Vec3 mean = image.meanRgb();
  if (mean.x == mean.y && mean.y == mean.z)
    standIn = std::make_shared<ConstantCurve>(static_cast<double>(divisor) * mean.x);
  else
    standIn = std::make_shared<ScaledCurve>(std::make_shared<RgbAlbedoCurve>(Vec3d(mean)),
                                            static_cast<double>(divisor));
  return t;
}

TexturePtr indexCheckerboard(const json::Value& v, const char* key, IndexSign sign,
                             CurvePtr& standIn) {
  json::ObjectReader r(v, std::string(key) + " checkerboard");
  const json::Value& squares = checkerboardSquares(r, "indices");
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::Checkerboard;
  t->mapping = textureMapping(r);
  r.finish();
  for (size_t i = 0; i < 2; ++i)
    if (isTextureValue(squares[i]))
      throw squares[i].error("a checkerboard square takes an index, not a texture");
  t->a = parseIndexSpectrum(squares[0], key, sign);
  t->b = parseIndexSpectrum(squares[1], key, sign);
  standIn = t->a->sourceRgb() || dynamic_cast<const ConstantCurve*>(t->a.get()) ? t->b : t->a;
  return t;
}

}  // namespace

TexturePtr parseIndexTexture(const json::Value& v, const char* key, IndexSign sign,
                             CurvePtr& standIn) {
  if (v.find("texture") && v.find("checkerboard"))
    throw v.keyError("checkerboard",
                     "give either 'texture' (an image) or 'checkerboard', not both");
  return v.find("texture") ? indexImage(v, key, sign, standIn)
                           : indexCheckerboard(v, key, sign, standIn);
}

}  // namespace prisme
