#include "textures/texture_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "spectral/rgb_upsampling.h"
#include "spectral/spectral_curve.h"
#include "textures/pyramid_filter.h"

namespace prisme {
namespace {

bool grey(const Vec3& c) {
  return c.x == c.y && c.y == c.z;
}

void fillSpectra(TextureImage::Level& level) {
  level.spectra.resize(level.rgb.size());
  tbb::parallel_for(size_t(0), level.rgb.size(),
                    [&](size_t i) { level.spectra[i] = albedoTexel(level.rgb[i]); });
}

// The next level: each texel the box filter of the finer texels under it
// (textures/pyramid_filter.h), in float.
TextureImage::Level halve(const TextureImage::Level& fine) {
  TextureImage::Level coarse;
  coarse.width = std::max(1, (fine.width + 1) / 2);
  coarse.height = std::max(1, (fine.height + 1) / 2);
  coarse.rgb.resize(static_cast<size_t>(coarse.width) * coarse.height);
  for (int y = 0; y < coarse.height; ++y)
    for (int x = 0; x < coarse.width; ++x) {
      Vec3 sum(0.0f);
      const int total = forEachPyramidTap(
          pyramidTaps(fine.width, x), pyramidTaps(fine.height, y), [&](int fx, int fy, int w) {
            sum += static_cast<float>(w) * fine.rgb[static_cast<size_t>(fy) * fine.width + fx];
          });
      coarse.rgb[static_cast<size_t>(y) * coarse.width + x] = sum / static_cast<float>(total);
    }
  return coarse;
}

std::vector<double> envelopeWavelengths() {
  std::vector<double> nm;
  for (double x = kLambdaMinUv; x < kLambdaMax; x += TextureImage::kEnvelopeStepNm) nm.push_back(x);
  nm.push_back(kLambdaMax);
  return nm;
}

}  // namespace

TexelSpectrum albedoTexel(const Vec3& rgb) {
  Vec3d c(rgb);
  SigmoidPolynomial p =
      grey(rgb) ? SigmoidPolynomial::constant(c.x) : RgbToSpectrumTable::srgb().lookup(c);
  // Re-centred on t = (λ - 595) / 235 (see TexelSpectrum); a constant keeps its +-inf c, which
  // eval() clamps to exactly 0 or 1.
  const double m = TexelSpectrum::kCentreNm, h = TexelSpectrum::kHalfRangeNm;
  TexelSpectrum s;
  s.a = static_cast<float>(p.c0 * h * h);
  s.b = static_cast<float>((2.0 * p.c0 * m + p.c1) * h);
  s.c = static_cast<float>(p.c0 == 0.0 && p.c1 == 0.0 ? p.c2 : (p.c0 * m + p.c1) * m + p.c2);
  s.scale = 1.0f;
  return s;
}

TextureImage::TextureImage(int width, int height, std::vector<Vec3> rgb, bool pyramid) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height)
    throw std::logic_error("TextureImage: expected width * height texels");
  Level base;
  base.width = width;
  base.height = height;
  base.rgb = std::move(rgb);
  Vec3d sum(0.0);
  for (Vec3& c : base.rgb) {
    if (!isFinite(c)) throw std::logic_error("TextureImage: a texel is not finite");
    Vec3 clamped = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
    if (clamped != c) ++clamped_;
    c = clamped;
    sum += Vec3d(c);
  }
  mean_ = Vec3(sum / static_cast<double>(base.rgb.size()));
  levels_.push_back(std::move(base));
  while (pyramid && (levels_.back().width > 1 || levels_.back().height > 1))
    levels_.push_back(halve(levels_.back()));
  for (Level& level : levels_) fillSpectra(level);
  envelopeNm_ = envelopeWavelengths();
  envelope_.assign(envelopeNm_.size(), 0.0);
  computeBounds(levels_[0].rgb, levels_[0].spectra);
}

// A fitted sigmoid may peak above its largest channel: the bounds are taken from the curves.
// Both are maxima, so the tiled image's pass, strip by strip, gives the same bounds.
void TextureImage::computeBounds(const std::vector<Vec3>& rgb,
                                 const std::vector<TexelSpectrum>& spectra) {
  using Envelope = std::vector<double>;
  Envelope strip = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, spectra.size()), Envelope(envelopeNm_.size(), 0.0),
      [&](const tbb::blocked_range<size_t>& range, Envelope e) {
        for (size_t i = range.begin(); i != range.end(); ++i)
          for (size_t k = 0; k < e.size(); ++k)
            e[k] = std::max(
                e[k], static_cast<double>(spectra[i].eval(static_cast<float>(envelopeNm_[k]))));
        return e;
      },
      [](Envelope a, const Envelope& b) {
        for (size_t k = 0; k < a.size(); ++k) a[k] = std::max(a[k], b[k]);
        return a;
      });
  for (size_t k = 0; k < strip.size(); ++k) envelope_[k] = std::max(envelope_[k], strip[k]);
  for (const Vec3& c : rgb) {
    if (grey(c)) {
      maxReflectance_ = std::max(maxReflectance_, static_cast<double>(c.x));
      continue;
    }
    maxReflectance_ =
        std::max(maxReflectance_, RgbToSpectrumTable::srgb().lookup(Vec3d(c)).maxValue());
  }
}

size_t TextureImage::residentBytes(int width, int height, bool pyramid) {
  size_t n = 0;
  for (;;) {
    n += static_cast<size_t>(width) * height * (sizeof(Vec3) + sizeof(TexelSpectrum));
    if (!pyramid || (width == 1 && height == 1)) return n;
    width = std::max(1, (width + 1) / 2);
    height = std::max(1, (height + 1) / 2);
  }
}

size_t TextureImage::bytes() const {
  size_t n = 0;
  for (const Level& l : levels_)
    n += l.rgb.size() * sizeof(Vec3) + l.spectra.size() * sizeof(TexelSpectrum);
  return n;
}

std::shared_ptr<const TextureImage> TextureImage::tiled(std::shared_ptr<const TexelFile> file,
                                                        Vec3 scale, bool pyramid,
                                                        size_t& nonFinite) {
  std::shared_ptr<TextureImage> image(new TextureImage());
  TextureImage& im = *image;
  std::vector<LevelSize> sizes{{file->width(), file->height()}};
  while (pyramid && (sizes.back().width > 1 || sizes.back().height > 1))
    sizes.push_back(
        {std::max(1, (sizes.back().width + 1) / 2), std::max(1, (sizes.back().height + 1) / 2)});
  const size_t share = TileCache::textures().budget() / kResidentShare;
  im.tiledLevels_ = 1;
  while (im.tiledLevels_ < static_cast<int>(sizes.size()) &&
         residentBytes(sizes[im.tiledLevels_].width, sizes[im.tiledLevels_].height, false) > share)
    ++im.tiledLevels_;

  // The statistics in one pass of full-width strips, bottom row first: the order in which
  // the resident image sums its mean.
  im.envelopeNm_ = envelopeWavelengths();
  im.envelope_.assign(im.envelopeNm_.size(), 0.0);
  const int width = sizes[0].width, height = sizes[0].height;
  const int rows = std::clamp(kStripTexels / width, 1, height);
  std::vector<Vec3> strip;
  std::vector<TexelSpectrum> spectra;
  Vec3d sum(0.0);
  nonFinite = 0;
  for (int y0 = 0; y0 < height; y0 += rows) {
    file->read(0, width, y0, std::min(height, y0 + rows), strip);
    for (Vec3& c : strip) {
      if (!isFinite(c)) ++nonFinite;
      if (nonFinite > 0) continue;  // only counting them from here on
      c *= scale;
      Vec3 clamped = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
      if (clamped != c) ++im.clamped_;
      c = clamped;
      sum += Vec3d(c);
    }
    if (nonFinite > 0) continue;
    spectra.resize(strip.size());
    tbb::parallel_for(size_t(0), strip.size(),
                      [&](size_t i) { spectra[i] = albedoTexel(strip[i]); });
    im.computeBounds(strip, spectra);
  }
  if (nonFinite > 0) return nullptr;
  im.mean_ = Vec3(sum / (static_cast<double>(width) * height));

  for (const LevelSize& s : sizes) {
    Level l;
    l.width = s.width;
    l.height = s.height;
    im.levels_.push_back(std::move(l));
  }
  const int t = im.tiledLevels_;
  im.tiles_ = std::make_shared<TiledTexels>(
      file, std::vector<LevelSize>(sizes.begin(), sizes.begin() + t), scale);
  if (t == static_cast<int>(sizes.size())) return image;
  // The first resident level from the last tiled one, then the others as resident.
  im.levels_[static_cast<size_t>(t)].rgb = im.tiles_->nextLevel<Vec3>();
  for (size_t l = static_cast<size_t>(t) + 1; l < sizes.size(); ++l)
    im.levels_[l] = halve(im.levels_[l - 1]);
  for (size_t l = static_cast<size_t>(t); l < sizes.size(); ++l) fillSpectra(im.levels_[l]);
  return image;
}

void TextureImage::nearest(int lv, Vec2 uv, TextureWrap wrap, TexelTaps& taps) const {
  const Level& l = levels_[static_cast<size_t>(lv)];
  nearestTaps({l.width, l.height}, lv, uv, wrap, taps);
}

void TextureImage::bilinear(int lv, Vec2 uv, TextureWrap wrap, float scale, TexelTaps& taps) const {
  const Level& l = levels_[static_cast<size_t>(lv)];
  bilinearTaps({l.width, l.height}, lv, uv, wrap, scale, taps);
}

TexelTaps TextureImage::lookup(Vec2 uv, TextureWrap wrap, TextureFilter filter,
                               float footprint) const {
  auto sizeOf = [this](int lv) {
    const Level& l = levels_[static_cast<size_t>(lv)];
    return LevelSize{l.width, l.height};
  };
  return lookupTaps(levels(), sizeOf, uv, wrap, filter, footprint);
}

}  // namespace prisme
