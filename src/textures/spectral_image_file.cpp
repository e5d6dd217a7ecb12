#include "textures/spectral_image_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/memory_budget.h"
#include "image/exr_io.h"
#include "image/spectral_channels.h"
#include "spectral/spectral_curve.h"
#include "textures/spectral_image.h"

namespace prisme {
namespace {

bool reflective(const std::string& name) {
  return name.size() >= 2 && name[0] == 'T' && name[1] == '.';
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

struct Channel {
  double nm;
  std::string name;
  int index;  // in ExrImage::channels
};

}  // namespace

bool isSpectralExr(const std::string& path) {
  {
    std::ifstream in(path, std::ios::binary);
    unsigned char magic[4] = {};
    if (!in.read(reinterpret_cast<char*>(magic), 4)) return false;
    // OpenEXR file layout: the magic number 20000630 as a little-endian int.
    if (magic[0] != 0x76 || magic[1] != 0x2f || magic[2] != 0x31 || magic[3] != 0x01) return false;
  }
  try {
    ExrImage header = readExr(path, ExrContent::HeaderOnly);
    for (const std::string& name : header.channelNames)
      if (reflective(name) || parseSpectralChannel(name)) return true;
  } catch (const Error&) {
  }
  return false;
}

SpectralTexels readSpectralTexture(const std::string& path, float scale, bool pyramid) {
  const std::string what = "spectral texture '" + path + "'";
  ExrImage header = readExr(path, ExrContent::HeaderOnly);
  std::vector<Channel> channels;
  std::string emissive;
  for (size_t i = 0; i < header.channelNames.size(); ++i) {
    const std::string& name = header.channelNames[i];
    if (!reflective(name)) {
      if (emissive.empty() && parseSpectralChannel(name)) emissive = name;
      continue;
    }
    std::optional<double> nm = parseSpectralChannel(name);
    if (!nm)
      throw Error(what + ": channel '" + name +
                  "' is not a reflective channel of the spectral layout (T.<value><unit>, e.g. "
                  "T.550,000000nm); bispectral T.<in>.<out> channels are not read");
    channels.push_back({*nm, name, static_cast<int>(i)});
  }
  if (channels.empty())
    throw Error(what + " has no reflective channel T.<wavelength>" +
                (emissive.empty() ? std::string()
                                  : " (its spectral channels, such as '" + emissive +
                                        "', are emissive ones: radiance, not a reflectance)"));
  std::sort(channels.begin(), channels.end(),
            [](const Channel& a, const Channel& b) { return a.nm < b.nm; });
  for (size_t i = 1; i < channels.size(); ++i)
    // Unit conversions round ("T.0,5um" is 500.00000000000006 nm): a millionth of a nm apart
    // is one wavelength.
    if (channels[i].nm - channels[i - 1].nm < 1e-6)
      throw Error(what + ": channels '" + channels[i - 1].name + "' and '" + channels[i].name +
                  "' are both " + number(channels[i].nm) + " nm");
  if (channels.size() < 2)
    throw Error(what + " has one reflective channel, '" + channels[0].name +
                "': a spectrum needs samples at two wavelengths at least");
  if (channels.back().nm < kLambdaMinUv || channels.front().nm > kLambdaMax)
    throw Error(what + ": its wavelengths (" + number(channels.front().nm) + " to " +
                number(channels.back().nm) + " nm) lie outside " + number(kLambdaMinUv) + "-" +
                number(kLambdaMax) + " nm, where prisme renders");
  if (std::optional<std::string> why = exceedsMemory(
          SpectralImage::bytesFor(header.width, header.height, channels.size(), pyramid),
          what + " (" + std::to_string(header.width) + "x" + std::to_string(header.height) +
              " texels of " + std::to_string(channels.size()) + " wavelengths)",
          "its texels"))
    throw Error(*why);

  ExrImage image = readExr(path);
  SpectralTexels out;
  out.width = image.width;
  out.height = image.height;
  const size_t k = channels.size();
  for (const Channel& c : channels) out.nm.push_back(c.nm);
  out.values.resize(static_cast<size_t>(image.width) * image.height * k);
  for (size_t c = 0; c < k; ++c) {
    const std::vector<float>& plane = image.channels[static_cast<size_t>(channels[c].index)];
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const float v = plane[static_cast<size_t>(y) * image.width + x];
        const float scaled = v * scale;
        if (!(std::isfinite(v) && v >= 0.0f && scaled <= 1.0f)) {
          const std::string at = "channel '" + channels[c].name + "' at pixel (" +
                                 std::to_string(x) + ", " + std::to_string(y) +
                                 ") (column, row from the top left) is " + number(v);
          if (!std::isfinite(v)) throw Error(what + ": " + at + "; a reflectance must be a number");
          if (v < 0.0f) throw Error(what + ": " + at + "; a reflectance cannot be negative");
          throw Error(what + ": " + at +
                      (scale != 1.0f
                           ? " (" + number(scaled) + " with the scale " + number(scale) + ")"
                           : std::string()) +
                      ", above 1: a surface cannot reflect more light than it receives");
        }
        // The file's first row is the top of the image; v = 0 is the bottom.
        const size_t texel = static_cast<size_t>(image.height - 1 - y) * image.width + x;
        out.values[texel * k + c] = scaled;
      }
  }
  return out;
}

}  // namespace prisme
