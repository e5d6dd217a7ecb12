#pragma once
// A textured scalar material parameter (a roughness, a Phong exponent): an image of one
// channel (ScalarImage) or a checkerboard of two numbers, behind the same (u, v) mapping,
// wrap and filters as the colour textures (textures/texture.h). It does not depend on the
// representation: the material evaluates it at the hit's (u, v) and builds its lobe with the
// value, as it would with a constant.
//
// Range: every value a lookup can return lies in [minValue(), maxValue()]. Bilinear and
// trilinear lookups are convex combinations of texels (a "black" border adds 0), the coarser
// levels are box means, and the remap is monotonic; so checking a parameter's bounds at the
// two extremes checks it everywhere.
//
// Memory: 4 bytes per texel, 4/3 of that with the pyramid; one larger than the tile cache's
// budget is tiled, as a colour image (textures/texture_image.h).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/math.h"
#include "textures/texel_taps.h"
#include "textures/texture.h"
#include "textures/tiled_texels.h"
#include "textures/uv_footprint.h"

namespace prisme {

class ScalarImage {
 public:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> values;
  };
  // `values`: width * height finite texels, bottom row first (a logic error otherwise).
  ScalarImage(int width, int height, std::vector<float> values, bool pyramid);
  // The image of `file`, each texel `scalarOf` its decoded RGB, tiled as TextureImage::tiled
  // tiles (textures/tiled_texels.h) and with the same statistics as the resident image, taken
  // in one pass over the file; null with `nonFinite` set when texels are not finite.
  static std::shared_ptr<const ScalarImage> tiled(std::shared_ptr<const TexelFile> file,
                                                  TiledTexels::ScalarOf scalarOf, bool pyramid,
                                                  size_t& nonFinite);
  static size_t residentBytes(int width, int height, bool pyramid);
  bool tiled() const { return tiledLevels_ > 0; }

  // Texel `texel` (its index in the level) of `level`, from the resident array or the tiles.
  float value(int level, int texel) const {
    if (level < tiledLevels_) {
      int at = 0;
      TilePtr t = tiles_->tileOf(level, texel, at);
      return t->values[static_cast<size_t>(at)];
    }
    return levels_[static_cast<size_t>(level)].values[static_cast<size_t>(texel)];
  }

  int levels() const { return static_cast<int>(levels_.size()); }
  const Level& level(int i) const { return levels_[static_cast<size_t>(i)]; }
  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  // Level-0 index of the smallest and the largest texel (the first one if several tie).
  size_t minTexel() const { return min_; }
  size_t maxTexel() const { return max_; }
  float texel(size_t i) const { return value(0, static_cast<int>(i)); }
  double mean() const { return mean_; }

  TexelTaps lookup(Vec2 uv, TextureWrap wrap, TextureFilter filter, float footprint = 0.0f) const;

 private:
  ScalarImage() = default;

  std::vector<Level> levels_;
  std::shared_ptr<const TiledTexels> tiles_;
  int tiledLevels_ = 0;
  size_t min_ = 0, max_ = 0;
  double mean_ = 0.0;
};

// Applied to the filtered value: "sqrt" is pbrt-v4's RoughnessToAlpha (alpha = sqrt(roughness)
// under remaproughness), after filtering as there, so that an imported scene filters the same;
// "square" is glTF 2.0's alpha = roughness². Both are monotonic on [0, inf) and map negative
// values to 0, so the bounds of the texels bound the remapped values.
enum class FloatRemap { None, Sqrt, Square };

inline float applyRemap(FloatRemap remap, float x) {
  switch (remap) {
    case FloatRemap::Sqrt:
      return std::sqrt(std::max(x, 0.0f));
    case FloatRemap::Square:
      return std::max(x, 0.0f) * std::max(x, 0.0f);
    case FloatRemap::None:
      break;
  }
  return x;
}

struct FloatTexture {
  enum class Kind { Image, Checkerboard };
  Kind kind = Kind::Image;
  TextureMapping mapping;
  // Image: texels already multiplied by "scale".
  std::shared_ptr<const ScalarImage> image;
  TextureWrap wrap = TextureWrap::Repeat;
  TextureFilter filter = TextureFilter::Bilinear;
  // Checkerboard (pbrt-v4's): `a` where floor(s) + floor(t) is even, `b` where it is odd.
  float a = 0.0f, b = 0.0f;
  FloatRemap remap = FloatRemap::None;

  // `at`: the hit's uv and, for trilinear filtering, its change per pixel.
  float eval(const UvFootprint& at) const {
    Vec2 st = mapping(at.uv);
    if (kind == Kind::Checkerboard) return checkerSquare(st) == 0 ? a : b;
    const float footprint = filter == TextureFilter::Trilinear
                                ? at.texels(mapping.scale, image->width(), image->height())
                                : 0.0f;
    TexelTaps taps = image->lookup(st, wrap, filter, footprint);
    float out = 0.0f;
    for (int i = 0; i < taps.count; ++i)
      out += taps.weight[i] * image->value(taps.level[i], taps.texel[i]);
    return applyRemap(remap, out);
  }

  // True when a lookup reads the footprint (UvFootprint's derivatives).
  bool filtersByFootprint() const {
    return kind == Kind::Image && filter == TextureFilter::Trilinear;
  }

  // The bounds of eval() over every (u, v), after the remap.
  float minValue() const;
  float maxValue() const;
};
using FloatTexturePtr = std::shared_ptr<const FloatTexture>;

}  // namespace prisme
