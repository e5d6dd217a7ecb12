#pragma once
// Spectral reflectance EXRs for the tests, in the layout of Fichet, Pacanowski and Wilkie
// (2021), written with prisme's own EXR writer.
#include <filesystem>
#include <string>
#include <vector>

#include "image/exr_io.h"
#include "image/spectral_channels.h"

namespace prisme::testing {

// `texels`: width * height spectra, top row first (as files store them), each with one value
// per channel. `channels`: the channel names, in any order.
inline void writeSpectralExr(const std::filesystem::path& path, int width, int height,
                             const std::vector<std::string>& channels,
                             const std::vector<std::vector<float>>& texels) {
  ExrImage image;
  image.width = width;
  image.height = height;
  image.channelNames = channels;
  image.channels.assign(channels.size(), std::vector<float>(texels.size()));
  for (size_t t = 0; t < texels.size(); ++t)
    for (size_t c = 0; c < channels.size(); ++c) image.channels[c][t] = texels[t][c];
  writeExr(path.string(), image);
}

// T.<nm>nm names for each wavelength.
inline std::vector<std::string> reflectiveChannels(const std::vector<double>& nm) {
  std::vector<std::string> names;
  for (double x : nm) names.push_back(reflectiveChannelName(x));
  return names;
}

}  // namespace prisme::testing
