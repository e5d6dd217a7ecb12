#pragma once
// An image as CIE XYZ (D65-referred, the renderer's film space) in double precision: the
// common currency of the accuracy tools, whether it came from a render or an EXR file.
#include <string>
#include <vector>

#include "core/math.h"
#include "image/exr_io.h"
#include "image/film.h"

namespace prisme::analysis {

struct XyzImage {
  int width = 0;
  int height = 0;
  std::vector<Vec3d> pixels;  // row-major

  XyzImage() = default;
  XyzImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, Vec3d(0.0)) {}
  size_t size() const { return pixels.size(); }
  const Vec3d& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
  bool sameSize(const XyzImage& o) const { return width == o.width && height == o.height; }
};

XyzImage fromFilm(const Film& film);

// wa * a + wb * b; the images must have the same size (throws prisme::Error otherwise).
// Combining independent renders weighted by their sample counts gives the image a single
// render with all the samples would have estimated.
XyzImage blend(const XyzImage& a, double wa, const XyzImage& b, double wb);

// X, Y, Z channels (named prefix + "X", ...) when present, otherwise R, G, B as linear
// Rec.709 or, when the file's prisme:workingSpace says so, ACEScg. Throws prisme::Error
// naming what is missing.
XyzImage fromExr(const ExrImage& exr, const std::string& prefix = "");
XyzImage readXyzExr(const std::string& path);

// Appends prefix + X, Y, Z channels (float) to an EXR image of the same size.
void addXyzChannels(ExrImage& exr, const XyzImage& image, const std::string& prefix = "");
// A stand-alone EXR with linear Rec.709 R, G, B and X, Y, Z.
ExrImage toExr(const XyzImage& image);

// Linear Rec.709 values, interleaved, for the display transform.
std::vector<float> toLinearRec709(const XyzImage& image);

}  // namespace prisme::analysis
