#include "analysis/xyz_image.h"

#include <cmath>

#include "core/error.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {

XyzImage fromFilm(const Film& film) {
  XyzImage img(film.width(), film.height());
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x)
      img.pixels[static_cast<size_t>(y) * film.width() + x] = film.xyz(x, y);
  return img;
}

XyzImage blend(const XyzImage& a, double wa, const XyzImage& b, double wb) {
  if (!a.sameSize(b))
    throw Error("cannot combine a " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                " image with a " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                " one");
  XyzImage out(a.width, a.height);
  for (size_t i = 0; i < out.size(); ++i) out.pixels[i] = wa * a.pixels[i] + wb * b.pixels[i];
  return out;
}

XyzImage fromExr(const ExrImage& exr, const std::string& prefix) {
  auto find = [&](const char* c) { return exr.findChannel(prefix + c); };
  Mat3d toXyz(1.0);
  int c0 = find("X"), c1 = find("Y"), c2 = find("Z");
  if (c0 < 0 || c1 < 0 || c2 < 0) {
    c0 = find("R"), c1 = find("G"), c2 = find("B");
    if (c0 < 0 || c1 < 0 || c2 < 0)
      throw Error("image has neither " + prefix + "X,Y,Z nor " + prefix + "R,G,B channels");
    auto ws = exr.stringAttributes.find("prisme:workingSpace");
    bool aces = ws != exr.stringAttributes.end() && ws->second == "ACEScg";
    toXyz = aces ? color::acescgToXyzD65() : color::linearSrgbToXyz();
  }
  XyzImage img(exr.width, exr.height);
  for (size_t i = 0; i < img.size(); ++i)
    img.pixels[i] = toXyz * Vec3d(exr.channels[c0][i], exr.channels[c1][i], exr.channels[c2][i]);
  return img;
}

XyzImage readXyzExr(const std::string& path) {
  ExrImage exr = readExr(path);
  XyzImage image;
  try {
    image = fromExr(exr);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  // A colour difference with a NaN is NaN, and statistics that skip it (or a max that
  // compares false) would report a perfect match: such an image is refused, with a count.
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < image.size(); ++i) {
    const Vec3d& p = image.pixels[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
    if (bad++ == 0) first = i;
  }
  if (bad > 0)
    throw Error(path + ": " + std::to_string(bad) + " of " + std::to_string(image.size()) +
                " pixels are NaN or infinite (the first at x " +
                std::to_string(first % static_cast<size_t>(image.width)) + ", y " +
                std::to_string(first / static_cast<size_t>(image.width)) +
                "); colour differences are undefined there");
  return image;
}

void addXyzChannels(ExrImage& exr, const XyzImage& image, const std::string& prefix) {
  for (int c = 0; c < 3; ++c) {
    exr.channelNames.push_back(prefix + "XYZ"[c]);
    std::vector<float> plane(image.size());
    for (size_t i = 0; i < image.size(); ++i) plane[i] = static_cast<float>(image.pixels[i][c]);
    exr.channels.push_back(std::move(plane));
  }
}

ExrImage toExr(const XyzImage& image) {
  ExrImage exr;
  exr.width = image.width;
  exr.height = image.height;
  Mat3d m = color::xyzToLinearSrgb();
  for (int c = 0; c < 3; ++c) {
    exr.channelNames.push_back(std::string(1, "RGB"[c]));
    std::vector<float> plane(image.size());
    for (size_t i = 0; i < image.size(); ++i)
      plane[i] = static_cast<float>((m * image.pixels[i])[c]);
    exr.channels.push_back(std::move(plane));
  }
  addXyzChannels(exr, image);
  return exr;
}

std::vector<float> toLinearRec709(const XyzImage& image) {
  std::vector<float> rgb(image.size() * 3);
  Mat3d m = color::xyzToLinearSrgb();
  for (size_t i = 0; i < image.size(); ++i) {
    Vec3d v = m * image.pixels[i];
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = static_cast<float>(v[c]);
  }
  return rgb;
}

}  // namespace prisme::analysis
