#pragma once
// The options colour and scalar textures share in a scene file: "uv_scale", "uv_offset",
// "wrap", "filter", "encoding" (README, "Textures"), and the reading of texture files they
// name, with the images shared between parameters and scenes while anything holds them.
#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "scene/json_choice.h"
#include "textures/image_file.h"
#include "textures/texel_file.h"
#include "textures/texel_taps.h"
#include "textures/texture.h"

namespace prisme {

TextureMapping textureMapping(json::ObjectReader& r);
TextureWrap textureWrap(json::ObjectReader& r);
TextureFilter textureFilter(json::ObjectReader& r);
TextureEncoding textureEncoding(json::ObjectReader& r, TextureEncoding fallback);

// The [A, B] of a checkerboard object ({"checkerboard": [A, B], "uv_scale", ...}) read
// through `r`: an array of two (`what`: what they are, "spectra", for the message).
const json::Value& checkerboardSquares(json::ObjectReader& r, const std::string& what);

// The file `path` (the scene value `file` resolved) decoded, with errors located at `file`:
// an unreadable file, and texels that are not finite (`what`: what a texel must be, "a
// reflectance").
DecodedImage readSceneTexture(const json::Value& file, const char* key, const std::string& path,
                              TextureEncoding encoding, const std::string& what);

// The errors of readSceneTexture, for the tiled reader: `e` located at `file`, and the
// refusal of `nonFinite` of `texels` texels.
Error locatedTextureError(const json::Value& file, const char* key, const std::string& path,
                          const Error& e);
Error nonFiniteTextureError(const json::Value& file, const char* key, size_t nonFinite,
                            long long texels, const std::string& what);

// How the image of `path` is held: whole when its resident texels (`residentBytes`) fit the
// tile cache's budget, the machine's memory and the whole-file reader's 2^28 texels, else
// tiled (README, "Textures", Memory). Reads the header only; errors located as
// readSceneTexture's.
bool tiledSceneTexture(const json::Value& file, const char* key, const std::string& path,
                       TextureEncoding encoding, size_t (*residentBytes)(int, int, bool),
                       bool pyramid);
// The rule itself, for a width x height image whose resident texels take `residentBytes`.
bool holdsTiled(int width, int height, size_t residentBytes);
// The tiled image make() builds from the file of `path`, its errors located as
// readSceneTexture's: an unreadable file or pixels, texels that are not finite (make() sets
// its count and returns null).
template <class Image, class Make>
std::shared_ptr<const Image> tiledSceneImage(const json::Value& file, const char* key,
                                             const std::string& path, TextureEncoding encoding,
                                             const std::string& what, Make&& make) {
  std::shared_ptr<const Image> image;
  size_t nonFinite = 0;
  long long texels = 0;
  try {
    auto texelFile = std::make_shared<const TexelFile>(path, encoding);
    texels = static_cast<long long>(texelFile->width()) * texelFile->height();
    image = make(texelFile, nonFinite);
  } catch (const Error& e) {
    throw locatedTextureError(file, key, path, e);
  }
  if (!image) throw nonFiniteTextureError(file, key, nonFinite, texels, what);
  return image;
}

// The image of `id` (a file and the options it was decoded with) if one is still held,
// else make()'s, kept for the next lookup of the same id.
template <class Image, class Make>
std::shared_ptr<const Image> sharedImage(const std::string& id, Make&& make) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const Image>> images;
  {
    std::lock_guard lock(mutex);
    if (auto found = images[id].lock()) return found;
  }
  std::shared_ptr<const Image> image = make();
  std::lock_guard lock(mutex);
  images[id] = image;
  return image;
}

}  // namespace prisme
