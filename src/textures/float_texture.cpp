#include "textures/float_texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "textures/pyramid_filter.h"
#include "textures/texture_image.h"

namespace prisme {
namespace {

// The next level, filtered as TextureImage's levels (textures/pyramid_filter.h), in double.
ScalarImage::Level halve(const ScalarImage::Level& fine) {
  ScalarImage::Level coarse;
  coarse.width = std::max(1, (fine.width + 1) / 2);
  coarse.height = std::max(1, (fine.height + 1) / 2);
  coarse.values.resize(static_cast<size_t>(coarse.width) * coarse.height);
  for (int y = 0; y < coarse.height; ++y)
    for (int x = 0; x < coarse.width; ++x) {
      double sum = 0.0;
      const int total = forEachPyramidTap(
          pyramidTaps(fine.width, x), pyramidTaps(fine.height, y), [&](int fx, int fy, int w) {
            sum += w * double(fine.values[static_cast<size_t>(fy) * fine.width + fx]);
          });
      coarse.values[static_cast<size_t>(y) * coarse.width + x] = static_cast<float>(sum / total);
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

size_t ScalarImage::residentBytes(int width, int height, bool pyramid) {
  size_t n = 0;
  for (;;) {
    n += static_cast<size_t>(width) * height * sizeof(float);
    if (!pyramid || (width == 1 && height == 1)) return n;
    width = std::max(1, (width + 1) / 2);
    height = std::max(1, (height + 1) / 2);
  }
}

std::shared_ptr<const ScalarImage> ScalarImage::tiled(std::shared_ptr<const TexelFile> file,
                                                      TiledTexels::ScalarOf scalarOf, bool pyramid,
                                                      size_t& nonFinite) {
  std::shared_ptr<ScalarImage> image(new ScalarImage());
  ScalarImage& im = *image;
  std::vector<LevelSize> sizes{{file->width(), file->height()}};
  while (pyramid && (sizes.back().width > 1 || sizes.back().height > 1))
    sizes.push_back(
        {std::max(1, (sizes.back().width + 1) / 2), std::max(1, (sizes.back().height + 1) / 2)});
  const size_t share = TileCache::textures().budget() / TextureImage::kResidentShare;
  im.tiledLevels_ = 1;
  while (im.tiledLevels_ < static_cast<int>(sizes.size()) &&
         residentBytes(sizes[im.tiledLevels_].width, sizes[im.tiledLevels_].height, false) > share)
    ++im.tiledLevels_;
  // The statistics in one pass, bottom row first: the resident image's order.
  const int width = sizes[0].width, height = sizes[0].height;
  const int rows = std::clamp(TextureImage::kStripTexels / width, 1, height);
  std::vector<Vec3> strip;
  double sum = 0.0;
  float lo = 0.0f, hi = 0.0f;
  size_t index = 0;
  nonFinite = 0;
  for (int y0 = 0; y0 < height; y0 += rows) {
    file->read(0, width, y0, std::min(height, y0 + rows), strip);
    for (const Vec3& c : strip) {
      if (!isFinite(c)) ++nonFinite;
      if (nonFinite > 0) continue;
      const float v = scalarOf(c);
      if (index == 0 || v < lo) {
        lo = v;
        im.min_ = index;
      }
      if (index == 0 || v > hi) {
        hi = v;
        im.max_ = index;
      }
      sum += v;
      ++index;
    }
  }
  if (nonFinite > 0) return nullptr;
  im.mean_ = sum / (static_cast<double>(width) * height);
  for (const LevelSize& s : sizes) im.levels_.push_back({s.width, s.height, {}});
  const int t = im.tiledLevels_;
  im.tiles_ = std::make_shared<TiledTexels>(
      file, std::vector<LevelSize>(sizes.begin(), sizes.begin() + t), std::move(scalarOf));
  if (t == static_cast<int>(sizes.size())) return image;
  // The first resident level from the last tiled one, then the others as resident.
  im.levels_[static_cast<size_t>(t)].values = im.tiles_->nextLevel<float>();
  for (size_t l = static_cast<size_t>(t) + 1; l < sizes.size(); ++l)
    im.levels_[l] = halve(im.levels_[l - 1]);
  return image;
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
