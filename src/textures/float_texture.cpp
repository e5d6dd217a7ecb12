#include "textures/float_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace prisme {
namespace {

// The box mean of each (up to) 2 x 2 block, as TextureImage's levels.
ScalarImage::Level halve(const ScalarImage::Level& fine) {
  ScalarImage::Level coarse;
  coarse.width = std::max(1, (fine.width + 1) / 2);
  coarse.height = std::max(1, (fine.height + 1) / 2);
  coarse.values.resize(static_cast<size_t>(coarse.width) * coarse.height);
  for (int y = 0; y < coarse.height; ++y)
    for (int x = 0; x < coarse.width; ++x) {
      double sum = 0.0;
      int n = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          int fx = 2 * x + dx, fy = 2 * y + dy;
          if (fx >= fine.width || fy >= fine.height) continue;
          sum += fine.values[static_cast<size_t>(fy) * fine.width + fx];
          ++n;
        }
      coarse.values[static_cast<size_t>(y) * coarse.width + x] = static_cast<float>(sum / n);
    }
  return coarse;
}

}  // namespace

ScalarImage::ScalarImage(int width, int height, std::vector<float> values, bool pyramid) {
  if (width <= 0 || height <= 0 || values.size() != static_cast<size_t>(width) * height)
    throw std::logic_error("ScalarImage: expected width * height texels");
  double sum = 0.0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) throw std::logic_error("ScalarImage: a texel is not finite");
    if (values[i] < values[min_]) min_ = i;
    if (values[i] > values[max_]) max_ = i;
    sum += values[i];
  }
  mean_ = sum / static_cast<double>(values.size());
  levels_.push_back({width, height, std::move(values)});
  while (pyramid && (levels_.back().width > 1 || levels_.back().height > 1))
    levels_.push_back(halve(levels_.back()));
}

TexelTaps ScalarImage::lookup(Vec2 uv, TextureWrap wrap, TextureFilter filter,
                              float footprint) const {
  auto sizeOf = [this](int lv) {
    const Level& l = levels_[static_cast<size_t>(lv)];
    return LevelSize{l.width, l.height};
  };
  return lookupTaps(levels(), sizeOf, uv, wrap, filter, footprint);
}

float FloatTexture::minValue() const {
  if (kind == Kind::Checkerboard) return applyRemap(remap, std::min(a, b));
  float lo = image->texel(image->minTexel());
  // Outside a black border the weights fall short of 1: the value tends to 0.
  if (wrap == TextureWrap::Black) lo = std::min(lo, 0.0f);
  return applyRemap(remap, lo);
}

float FloatTexture::maxValue() const {
  if (kind == Kind::Checkerboard) return applyRemap(remap, std::max(a, b));
  float hi = image->texel(image->maxTexel());
  if (wrap == TextureWrap::Black) hi = std::max(hi, 0.0f);
  return applyRemap(remap, hi);
}

}  // namespace prisme
