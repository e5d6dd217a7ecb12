#pragma once
// Which texels a filtered lookup reads and with what weights, for any pyramid of W x H levels:
// shared by the colour images (TextureImage) and the scalar ones (ScalarImage), so that both
// filter, wrap and place texel centres alike.
//
// Layout: row 0 is the bottom row of the image (v = 0, the pbrt-v4 / OBJ convention), so
// texel (x, y) of a W x H level covers s = u W in [x, x + 1), t = v H in [y, y + 1).
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace prisme {

enum class TextureWrap { Repeat, Clamp, Black };
enum class TextureFilter { Nearest, Bilinear, Trilinear };

// The texels a lookup reads (4 for bilinear, 8 for trilinear's two levels): each tap's level,
// its index in that level, and weights that sum to 1 minus what fell outside a "black" border.
struct TexelTaps {
  static constexpr int kMax = 8;
  int count = 0;
  int level[kMax] = {};
  int texel[kMax] = {};
  float weight[kMax] = {};

  void add(int lv, int index, float w) {
    level[count] = lv;
    texel[count] = index;
    weight[count] = w;
    ++count;
  }
};

struct LevelSize {
  int width = 0, height = 0;
};

void nearestTaps(LevelSize size, int level, Vec2 uv, TextureWrap wrap, TexelTaps& taps);
// One level, appended to `taps` with their weights times `scale` (trilinear blends two).
void bilinearTaps(LevelSize size, int level, Vec2 uv, TextureWrap wrap, float scale,
                  TexelTaps& taps);

// `sizeOf(i)`: level i's LevelSize, for i < levels. `footprint`: the lookup's width in level-0
// texels (trilinear chooses its two levels from it; 0 reads level 0).
template <class SizeOf>
TexelTaps lookupTaps(int levels, SizeOf&& sizeOf, Vec2 uv, TextureWrap wrap, TextureFilter filter,
                     float footprint) {
  TexelTaps taps;
  if (filter == TextureFilter::Nearest) {
    nearestTaps(sizeOf(0), 0, uv, wrap, taps);
    return taps;
  }
  // The level whose texels are as wide as the footprint, blended with the next finer one
  // (pbrt-v3's MIPMap::Lookup with a width); at most a texel wide is level 0.
  float level =
      filter == TextureFilter::Trilinear && footprint > 1.0f ? std::log2(footprint) : 0.0f;
  level = std::min(level, static_cast<float>(levels - 1));
  int fine = static_cast<int>(level);
  float f = level - static_cast<float>(fine);
  bilinearTaps(sizeOf(fine), fine, uv, wrap, 1.0f - f, taps);
  if (f > 0.0f && fine + 1 < levels) bilinearTaps(sizeOf(fine + 1), fine + 1, uv, wrap, f, taps);
  return taps;
}

}  // namespace prisme
