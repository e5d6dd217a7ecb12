#pragma once
// A spectral reflectance image for material parameters: per texel a reflectance sampled at
// the image's wavelengths (K of them, strictly increasing), read as the piecewise-linear
// curve through those samples, constant beyond the first and last (as prisme's tables are).
//
// Layout: row 0 is the bottom row (v = 0), as in TextureImage. Texel i of a level holds
// values[i K .. i K + K - 1].
//
// Memory: 4 K bytes per texel (full:5's 95 bins are not stored per texel: every
// representation's value is a fixed linear map of the K samples, see spectral_texel_param.h),
// times 4/3 for the pyramid when one is built.
//
// Filtering and MIP levels are exact: a level's texel is the box mean of the texels under it
// (textures/pyramid_filter.h), and a filtered lookup the weighted mean of its texels, both
// sample by sample, which is the mean of the texels' curves since the curves share their
// knots.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "spectral/spectral_curve.h"
#include "textures/texel_taps.h"

namespace prisme {

class SpectralImage {
 public:
  struct Level {
    int width = 0, height = 0;
    std::vector<float> values;
  };

  // `values`: width * height * nm.size() samples, bottom row first, each finite and in [0, 1]
  // (the reader refuses others; here they are a logic error). At least two wavelengths.
  SpectralImage(int width, int height, std::vector<double> nm, std::vector<float> values,
                bool pyramid);

  // What the texels take before anything is allocated, for the memory check.
  static uint64_t bytesFor(int width, int height, size_t wavelengths, bool pyramid);

  int levels() const { return static_cast<int>(levels_.size()); }
  const Level& level(int i) const { return levels_[static_cast<size_t>(i)]; }
  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  int wavelengthCount() const { return static_cast<int>(nm_.size()); }
  const std::vector<double>& wavelengths() const { return nm_; }
  const std::vector<float>& wavelengthsFloat() const { return nmFloat_; }
  const float* texel(int level, int index) const {
    return levels_[static_cast<size_t>(level)].values.data() +
           static_cast<size_t>(index) * nm_.size();
  }
  // One texel's curve (tests, the energy bound).
  CurvePtr texelCurve(int level, int index) const;

  // The largest reflectance of any texel at each wavelength of the image, and overall: exact
  // bounds, since a piecewise-linear curve peaks at a knot and the levels are means of level 0.
  const std::vector<double>& envelope() const { return envelope_; }
  double maxReflectance() const { return maxReflectance_; }
  // The mean of the level-0 texels: what stands for the texture where one curve is needed.
  CurvePtr meanCurve() const { return mean_; }
  size_t bytes() const;

  TexelTaps lookup(Vec2 uv, TextureWrap wrap, TextureFilter filter, float footprint = 0.0f) const {
    return lookupTaps(
        static_cast<int>(sizes_.size()), [&](int i) { return sizes_[static_cast<size_t>(i)]; }, uv,
        wrap, filter, footprint);
  }

 private:
  std::vector<double> nm_;
  std::vector<float> nmFloat_;
  std::vector<Level> levels_;
  std::vector<LevelSize> sizes_;
  std::vector<double> envelope_;
  double maxReflectance_ = 0.0;
  CurvePtr mean_;
};

}  // namespace prisme
