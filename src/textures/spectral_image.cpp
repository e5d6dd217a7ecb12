#include "textures/spectral_image.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/memory_budget.h"
#include "textures/pyramid_filter.h"

namespace prisme {
namespace {

// The next level, filtered as TextureImage's levels (textures/pyramid_filter.h), in double.
SpectralImage::Level halve(const SpectralImage::Level& fine, size_t k) {
  SpectralImage::Level coarse;
  coarse.width = std::max(1, (fine.width + 1) / 2);
  coarse.height = std::max(1, (fine.height + 1) / 2);
  coarse.values.assign(static_cast<size_t>(coarse.width) * coarse.height * k, 0.0f);
  std::vector<double> sum(k);
  for (int y = 0; y < coarse.height; ++y)
    for (int x = 0; x < coarse.width; ++x) {
      std::fill(sum.begin(), sum.end(), 0.0);
      const int total = forEachPyramidTap(
          pyramidTaps(fine.width, x), pyramidTaps(fine.height, y), [&](int fx, int fy, int w) {
            const float* t = fine.values.data() + (static_cast<size_t>(fy) * fine.width + fx) * k;
            for (size_t i = 0; i < k; ++i) sum[i] += w * double(t[i]);
          });
      // Rounding is monotonic and the weights are exact: a mean of samples in [0, 1] stays
      // in [0, 1].
      float* out = coarse.values.data() + (static_cast<size_t>(y) * coarse.width + x) * k;
      for (size_t i = 0; i < k; ++i) out[i] = static_cast<float>(sum[i] / total);
    }
  return coarse;
}

}  // namespace

SpectralImage::SpectralImage(int width, int height, std::vector<double> nm,
                             std::vector<float> values, bool pyramid)
    : nm_(std::move(nm)) {
  const size_t k = nm_.size();
  if (width <= 0 || height <= 0 || k < 2 ||
      values.size() != static_cast<size_t>(width) * height * k)
    throw std::logic_error("SpectralImage: expected width * height * wavelengths samples");
  for (size_t i = 1; i < k; ++i)
    if (!(nm_[i] > nm_[i - 1]) || !std::isfinite(nm_[i]))
      throw std::logic_error("SpectralImage: wavelengths must increase strictly");
  for (float v : values)
    if (!(v >= 0.0f && v <= 1.0f))
      throw std::logic_error("SpectralImage: a sample is not in [0, 1]");
  for (double x : nm_) nmFloat_.push_back(static_cast<float>(x));
  envelope_.assign(k, 0.0);
  std::vector<double> mean(k, 0.0);
  const size_t texels = static_cast<size_t>(width) * height;
  for (size_t t = 0; t < texels; ++t)
    for (size_t i = 0; i < k; ++i) {
      const double v = values[t * k + i];
      envelope_[i] = std::max(envelope_[i], v);
      mean[i] += v;
    }
  for (double& m : mean) m /= static_cast<double>(texels);
  maxReflectance_ = *std::max_element(envelope_.begin(), envelope_.end());
  mean_ = std::make_shared<PiecewiseLinearCurve>(nm_, std::move(mean), "spectral texture mean");
  levels_.push_back({width, height, std::move(values)});
  while (pyramid && (levels_.back().width > 1 || levels_.back().height > 1))
    levels_.push_back(halve(levels_.back(), k));
  for (const Level& l : levels_) sizes_.push_back({l.width, l.height});
}

uint64_t SpectralImage::bytesFor(int width, int height, size_t wavelengths, bool pyramid) {
  const uint64_t perTexel = saturatingBytes(wavelengths, sizeof(float));
  uint64_t total = 0;
  for (int w = width, h = height;; w = std::max(1, (w + 1) / 2), h = std::max(1, (h + 1) / 2)) {
    const uint64_t level = saturatingBytes(
        saturatingBytes(static_cast<uint64_t>(w), static_cast<uint64_t>(h)), perTexel);
    total = total + level < total ? UINT64_MAX : total + level;
    if (!pyramid || (w == 1 && h == 1)) break;
  }
  return total;
}

CurvePtr SpectralImage::texelCurve(int level, int index) const {
  const float* t = texel(level, index);
  return std::make_shared<PiecewiseLinearCurve>(nm_, std::vector<double>(t, t + nm_.size()),
                                                "spectral texel");
}

size_t SpectralImage::bytes() const {
  size_t n = 0;
  for (const Level& l : levels_) n += l.values.size() * sizeof(float);
  return n;
}

}  // namespace prisme
