// Writes the spectral texture of scenes/textures/spectral_patches.json (run by hand):
//   prisme_make_spectral_texture scenes/textures/tcs_patches.exr
// A 4 x 2 texel reflectance image in the spectral layout of Fichet, Pacanowski and Wilkie
// (2021): the CIE test colour samples TCS01-TCS08 (CIE 13.3), one a texel, top row first,
// sampled every 10 nm from 380 to 780 nm into T.<wavelength> channels. 41 float channels of
// 8 texels: a file of under 3 kB.
#include <cstdio>
#include <exception>
#include <string>

#include "image/exr_io.h"
#include "image/spectral_channels.h"
#include "spectral/spectrum_library.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: prisme_make_spectral_texture OUT.exr\n");
    return 2;
  }
  try {
    prisme::ExrImage image;
    image.width = 4;
    image.height = 2;
    for (int nm = 380; nm <= 780; nm += 10) {
      image.channelNames.push_back(prisme::reflectiveChannelName(nm));
      std::vector<float> plane;
      for (int i = 1; i <= 8; ++i) {
        std::string name = "tcs0" + std::to_string(i);
        plane.push_back(static_cast<float>(prisme::namedSpectrum(name)->eval(nm)));
      }
      image.channels.push_back(plane);
    }
    image.stringAttributes["spectralLayoutVersion"] = "1.0";
    prisme::writeExr(argv[1], image);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prisme_make_spectral_texture: %s\n", e.what());
    return 1;
  }
  return 0;
}
