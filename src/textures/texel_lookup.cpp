#include "textures/texel_lookup.h"

#include <algorithm>
#include <cmath>

namespace prisme {
namespace {

// Texel index along one axis of `n` texels, or -1 outside a black border.
int wrapIndex(int i, int n, TextureWrap wrap) {
  if (i >= 0 && i < n) return i;
  switch (wrap) {
    case TextureWrap::Repeat: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
    case TextureWrap::Clamp:
      return std::clamp(i, 0, n - 1);
    case TextureWrap::Black:
      return -1;
  }
  return -1;
}

// floor() that stays an int for any finite coordinate (a huge uv_scale), as in TextureImage.
int floorIndex(float x) {
  constexpr float kLimit = 1 << 30;
  return static_cast<int>(std::floor(std::clamp(x, -kLimit, kLimit)));
}

}  // namespace

void nearestTaps(int lv, LevelSize l, Vec2 uv, TextureWrap wrap, TexelTaps& taps) {
  int x = wrapIndex(floorIndex(uv.x * static_cast<float>(l.width)), l.width, wrap);
  int y = wrapIndex(floorIndex(uv.y * static_cast<float>(l.height)), l.height, wrap);
  if (x >= 0 && y >= 0) taps.add(lv, y * l.width + x, 1.0f);
}

// Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed., section 10.4.3.
void bilinearTaps(int lv, LevelSize l, Vec2 uv, TextureWrap wrap, float scale, TexelTaps& taps) {
  float s = uv.x * static_cast<float>(l.width) - 0.5f;
  float t = uv.y * static_cast<float>(l.height) - 0.5f;
  int x0 = floorIndex(s), y0 = floorIndex(t);
  float fx = s - static_cast<float>(x0), fy = t - static_cast<float>(y0);
  if (!(fx >= 0.0f && fx <= 1.0f)) fx = 0.0f;
  if (!(fy >= 0.0f && fy <= 1.0f)) fy = 0.0f;
  int xs[2] = {wrapIndex(x0, l.width, wrap), wrapIndex(x0 + 1, l.width, wrap)};
  int ys[2] = {wrapIndex(y0, l.height, wrap), wrapIndex(y0 + 1, l.height, wrap)};
  float wx[2] = {1.0f - fx, fx}, wy[2] = {1.0f - fy, fy};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      float w = wx[i] * wy[j] * scale;
      if (xs[i] < 0 || ys[j] < 0 || w == 0.0f) continue;
      taps.add(lv, ys[j] * l.width + xs[i], w);
    }
}

TexelTaps lookupTaps(const std::vector<LevelSize>& levels, Vec2 uv, TextureWrap wrap,
                     TextureFilter filter, float footprint) {
  TexelTaps taps;
  if (filter == TextureFilter::Nearest) {
    nearestTaps(0, levels[0], uv, wrap, taps);
    return taps;
  }
  const int count = static_cast<int>(levels.size());
  float level =
      filter == TextureFilter::Trilinear && footprint > 1.0f ? std::log2(footprint) : 0.0f;
  level = std::min(level, static_cast<float>(count - 1));
  int fine = static_cast<int>(level);
  float f = level - static_cast<float>(fine);
  bilinearTaps(fine, levels[static_cast<size_t>(fine)], uv, wrap, 1.0f - f, taps);
  if (f > 0.0f && fine + 1 < count)
    bilinearTaps(fine + 1, levels[static_cast<size_t>(fine) + 1], uv, wrap, f, taps);
  return taps;
}

}  // namespace prisme
