#include "scene/spectral_texture_value.h"

#include <map>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "scene/spectrum_value.h"
#include "textures/spectral_image_file.h"

namespace prisme {
namespace {

struct SpectralCache {
  std::mutex mutex;
  std::map<std::string, std::weak_ptr<const SpectralImage>> images;
};
SpectralCache& spectralCache() {
  static SpectralCache c;
  return c;
}

float spectralScale(const json::Value& texture, const char* key) {
  const json::Value* v = texture.find("scale");
  if (!v) return 1.0f;
  // The RGB texture reader has checked a number (finite, >= 0) already.
  if (!v->isNumber())
    throw v->error(std::string(key) +
                   " spectral texture scale must be a number: [r, g, b] scales colour "
                   "channels, which a spectral image does not have");
  return static_cast<float>(v->asNumber());
}

}  // namespace

bool isSpectralTextureFile(const std::string& path) {
  return isSpectralExr(path);
}

std::shared_ptr<const SpectralImage> loadSpectralTexture(const json::Value& texture,
                                                         const json::Value& file, const char* key,
                                                         bool pyramid) {
  const float scale = spectralScale(texture, key);
  if (const json::Value* e = texture.find("encoding");
      e && e->isString() && e->asString() == "srgb")
    throw e->error(std::string(key) +
                   ": a spectral texture holds linear reflectances; \"encoding\": \"srgb\" "
                   "applies to 8 and 16-bit colour images only");
  const std::string path = resolveScenePath(file, file.asString()).string();
  std::ostringstream id;
  id << path << '|' << scale << '|' << pyramid;
  SpectralCache& cache = spectralCache();
  {
    std::lock_guard lock(cache.mutex);
    if (auto found = cache.images[id.str()].lock()) return found;
  }
  SpectralTexels t;
  try {
    t = readSpectralTexture(path, scale, pyramid);
  } catch (const Error& e) {
    throw file.error(std::string(key) + ": " + e.what());
  }
  auto image = std::make_shared<const SpectralImage>(t.width, t.height, std::move(t.nm),
                                                     std::move(t.values), pyramid);
  std::lock_guard lock(cache.mutex);
  cache.images[id.str()] = image;
  return image;
}

}  // namespace prisme
