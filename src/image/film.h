#pragma once
// The film accumulates XYZ per pixel (and, for full:STEP on request, the spectral
// radiance of every bin). Each pixel is written by exactly one task, so no locking and
// the sums are the same whatever the thread count.
#include <string>
#include <vector>

#include "core/math.h"

namespace prisme {

class Film {
 public:
  Film(int width, int height, int spectralChannels = 0)
      : width_(width),
        height_(height),
        channels_(spectralChannels),
        xyz_(static_cast<size_t>(width) * height, Vec3d(0.0)),
        spectral_(static_cast<size_t>(width) * height * spectralChannels, 0.0) {}

  void add(int x, int y, const Vec3d& xyz) { xyz_[index(x, y)] += xyz; }
  // The reradiated layer: the part of each pixel's XYZ that fluorescence moved from one
  // wavelength to another. Off unless enabled.
  void enableReradiatedLayer() { reradiated_.assign(xyz_.size(), Vec3d(0.0)); }
  bool hasReradiatedLayer() const { return !reradiated_.empty(); }
  void addReradiated(int x, int y, const Vec3d& xyz) { reradiated_[index(x, y)] += xyz; }
  const Vec3d& reradiated(int x, int y) const { return reradiated_[index(x, y)]; }
  void addSpectral(int x, int y, int channel, double value) {
    spectral_[index(x, y) * channels_ + channel] += value;
  }
  // Divides one pixel's sums by the number of samples it kept: a sample dropped as
  // non-finite must not darken its pixel.
  void normalisePixel(int x, int y, int samplesKept) {
    double s = samplesKept > 0 ? 1.0 / samplesKept : 0.0;
    xyz_[index(x, y)] *= s;
    if (!reradiated_.empty()) reradiated_[index(x, y)] *= s;
    for (int c = 0; c < channels_; ++c) spectral_[index(x, y) * channels_ + c] *= s;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int spectralChannels() const { return channels_; }
  const Vec3d& xyz(int x, int y) const { return xyz_[index(x, y)]; }
  double spectral(int x, int y, int c) const { return spectral_[index(x, y) * channels_ + c]; }
  Vec3d meanXyz() const {
    Vec3d s(0.0);
    for (const Vec3d& v : xyz_) s += v;
    return s / static_cast<double>(xyz_.size());
  }

 private:
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
  int width_, height_, channels_;
  std::vector<Vec3d> xyz_, reradiated_;
  std::vector<double> spectral_;
};

}  // namespace prisme
