#pragma once
// The texel taps of a lookup in a pyramid given only its level sizes, for images whose texels
// are not TextureImage's (spectral ones). The same conventions as TextureImage::lookup: row 0
// at v = 0, texel centres at (i + 1/2) / W, the wrap modes, trilinear's two levels.
#include <vector>

#include "core/math.h"
#include "textures/texture_image.h"

namespace prisme {

struct LevelSize {
  int width = 0, height = 0;
};

void nearestTaps(int level, LevelSize size, Vec2 uv, TextureWrap wrap, TexelTaps& taps);
void bilinearTaps(int level, LevelSize size, Vec2 uv, TextureWrap wrap, float scale,
                  TexelTaps& taps);
// `footprint`: the lookup's width in level-0 texels (0 reads level 0).
TexelTaps lookupTaps(const std::vector<LevelSize>& levels, Vec2 uv, TextureWrap wrap,
                     TextureFilter filter, float footprint = 0.0f);

}  // namespace prisme
