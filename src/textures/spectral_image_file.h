#pragma once
// Spectral reflectance textures in the layout of "An OpenEXR Layout for Spectral Images"
// (Fichet, Pacanowski, Wilkie, JCGT 10(3), 2021), read with OpenEXR (image/exr_io.h).
//
// A reflectance is what the layout's reflective channels hold: one "T.<value><unit>" channel
// per wavelength ("T.550,000000nm", "T.0,55um", "T.545THz"). Emissive channels (S0..S3) are
// radiance, not reflectance: an image with only those is refused, and next to T channels
// they (and any other channel: RGB previews, alpha) are ignored.
#include <string>
#include <vector>

namespace prisme {

// True when `path` is an OpenEXR file with a channel named as the layout's spectral ones (a
// T or S0..S3 channel): a spectral texture for readSpectralTexture, not an RGB image. False
// for anything else, including EXRs whose header does not read (the RGB reader says why).
bool isSpectralExr(const std::string& path);

struct SpectralTexels {
  int width = 0, height = 0;
  std::vector<double> nm;     // increasing
  std::vector<float> values;  // bottom row first (v = 0), nm.size() samples per texel
};

// The T channels sorted by wavelength, each sample times `scale`. Refused with a
// prisme::Error naming the file and the offending channel: no T channel, a T channel the
// layout does not define (a bispectral "T.<in>.<out>" one included), two channels of one
// wavelength, fewer than two wavelengths, none inside prisme's range (300-830 nm), a sample
// that is NaN, infinite or negative, or above 1 once scaled; and texels (with the pyramid
// when `pyramid`) that need more memory than the machine has.
SpectralTexels readSpectralTexture(const std::string& path, float scale, bool pyramid);

}  // namespace prisme
