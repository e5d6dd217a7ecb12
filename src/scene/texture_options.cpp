#include "scene/texture_options.h"

#include <cmath>

#include "core/memory_budget.h"
#include "scene/spectrum_value.h"
#include "textures/tile_cache.h"

namespace prisme {
namespace {

Vec2 pair(json::ObjectReader& r, const char* key, Vec2 fallback) {
  const json::Value* v = r.optional(key);
  if (!v) return fallback;
  if (!v->isArray() || v->size() != 2)
    throw v->error(std::string("expected ") + key + " as [u, v], found " +
                   (v->isArray() ? "an array of " + std::to_string(v->size()) + " elements"
                                 : std::string(json::describe(v->type()))));
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    const json::Value& x = (*v)[static_cast<size_t>(i)];
    if (!x.isNumber() || !(std::abs(x.asNumber()) <= 1e30))
      throw x.error(std::string(key) + ": expected a finite number");
    out[i] = static_cast<float>(x.asNumber());
  }
  return out;
}

}  // namespace

TextureMapping textureMapping(json::ObjectReader& r) {
  return {pair(r, "uv_scale", Vec2(1.0f)), pair(r, "uv_offset", Vec2(0.0f))};
}

TextureWrap textureWrap(json::ObjectReader& r) {
  return namedChoice<TextureWrap, 3>(r, "wrap",
                                     {{{"repeat", TextureWrap::Repeat},
                                       {"clamp", TextureWrap::Clamp},
                                       {"black", TextureWrap::Black}}},
                                     TextureWrap::Repeat);
}

TextureFilter textureFilter(json::ObjectReader& r) {
  return namedChoice<TextureFilter, 3>(r, "filter",
                                       {{{"nearest", TextureFilter::Nearest},
                                         {"bilinear", TextureFilter::Bilinear},
                                         {"trilinear", TextureFilter::Trilinear}}},
                                       TextureFilter::Bilinear);
}

TextureEncoding textureEncoding(json::ObjectReader& r, TextureEncoding fallback) {
  return namedChoice<TextureEncoding, 2>(
      r, "encoding", {{{"srgb", TextureEncoding::Srgb}, {"linear", TextureEncoding::Linear}}},
      fallback);
}

const json::Value& checkerboardSquares(json::ObjectReader& r, const std::string& what) {
  const json::Value& squares = r.required("checkerboard");
  if (!squares.isArray() || squares.size() != 2)
    throw squares.error("expected [A, B]: the two " + what + " of the checkerboard, found " +
                        (squares.isArray()
                             ? "an array of " + std::to_string(squares.size()) + " elements"
                             : std::string(json::describe(squares.type()))));
  return squares;
}

Error locatedTextureError(const json::Value& file, const char* key, const std::string& path,
                          const Error& e) {
  return file.error(std::string(key) + ": " + e.what() + " (resolved to " + displayPath(path) +
                    ")");
}

Error nonFiniteTextureError(const json::Value& file, const char* key, size_t nonFinite,
                            long long texels, const std::string& what) {
  return file.error(std::string(key) + ": texture '" + file.asString() + "' has " +
                    std::to_string(nonFinite) + " of " + std::to_string(texels) +
                    " texels that are not finite (NaN or Inf); " + what + " must be a number");
}

DecodedImage readSceneTexture(const json::Value& file, const char* key, const std::string& path,
                              TextureEncoding encoding, const std::string& what) {
  DecodedImage d;
  try {
    d = readTextureFile(path, encoding);
  } catch (const Error& e) {
    throw locatedTextureError(file, key, path, e);
  }
  if (d.nonFinite > 0)
    throw nonFiniteTextureError(file, key, d.nonFinite, static_cast<long long>(d.rgb.size()), what);
  return d;
}

bool tiledSceneTexture(const json::Value& file, const char* key, const std::string& path,
                       TextureEncoding encoding, size_t (*residentBytes)(int, int, bool),
                       bool pyramid) {
  TextureFileInfo info;
  try {
    info = probeTextureFile(path, encoding);
  } catch (const Error& e) {
    throw locatedTextureError(file, key, path, e);
  }
  return holdsTiled(info.width, info.height, residentBytes(info.width, info.height, pyramid));
}

bool holdsTiled(int width, int height, size_t residentBytes) {
  return static_cast<long long>(width) * height > (1ll << 28) ||
         residentBytes > TileCache::textures().budget() ||
         exceedsMemory(residentBytes, "", "").has_value();
}

}  // namespace prisme
