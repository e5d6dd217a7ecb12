#pragma once
// Per-pixel CIEDE2000 between two XYZ images and its summary statistics.
//
// Lab needs a reference white. Its chromaticity is the scene illuminant's (lab_white.h);
// renders are scene-referred (absolute radiance), so its luminance Y_w is taken from the
// reference image only (the 99th percentile of its Y unless given) so both images are
// measured against the same white and a darker test image is not "normalised away".
#include <vector>

#include "analysis/xyz_image.h"

namespace prisme::analysis {

inline constexpr double kWhitePercentile = 0.99;

// Y of the perfect white for Lab: the given percentile of the image's Y (nearest rank);
// falls back to 1 for an image that is black (or negative) at that rank.
double whiteLuminance(const XyzImage& reference, double percentile = kWhitePercentile);
// Whether whiteLuminance falls back to 1 for this image.
bool whiteLuminanceFallsBack(const XyzImage& reference, double percentile = kWhitePercentile);
// How a report names where the white's luminance came from.
inline constexpr const char* kWhiteFallbackSource =
    "the default, as the reference's 99th percentile of Y is not positive";
// The D65 white point with luminance whiteY.
Vec3d labWhite(double whiteY);
// The white of chromaticity `unitWhite` (XYZ with Y = 1) with luminance whiteY.
Vec3d labWhite(double whiteY, const Vec3d& unitWhite);

struct DeltaEMap {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // row-major dE2000
};

// dE2000 of every pixel of `test` against `reference` (same size; throws otherwise).
DeltaEMap deltaE2000Map(const XyzImage& test, const XyzImage& reference, const Vec3d& whiteXyz);

struct ErrorStats {
  double mean = 0.0;
  double p95 = 0.0;  // nearest-rank 95th percentile
  double max = 0.0;
  double rms = 0.0;  // sqrt(mean of squares): the figure the noise/bias split works with
};

ErrorStats errorStats(const std::vector<float>& values);
// Nearest-rank percentile p in [0, 1] (0 for an empty list).
double percentile(std::vector<float> values, double p);

}  // namespace prisme::analysis
