#include "textures/image_file.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace prisme {

float srgbToLinear(float e) {
  return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
}

bool decodesSrgb(TextureEncoding encoding, int basetype) {
  const bool integer = basetype != OIIO::TypeDesc::HALF && basetype != OIIO::TypeDesc::FLOAT &&
                       basetype != OIIO::TypeDesc::DOUBLE;
  return encoding == TextureEncoding::Srgb || (encoding == TextureEncoding::Auto && integer);
}

namespace {

// The one opener of texture files: the same refusals, named alike, for both readers.
OIIO::ImageInput::unique_ptr openTextureFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("texture file '" + path + "' does not exist or is not a file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw Error("cannot read texture '" + path + "': " + OIIO::geterror());
  return in;
}

}  // namespace

TextureFileInfo probeTextureFile(const std::string& path, TextureEncoding encoding) {
  const auto in = openTextureFile(path);
  const OIIO::ImageSpec& spec = in->spec();
  // A texel's index in a level is an int (TexelTaps).
  const long long texels = static_cast<long long>(spec.width) * spec.height;
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 ||
      texels > std::numeric_limits<int>::max())
    throw Error("texture '" + path + "' has " + std::to_string(spec.width) + " x " +
                std::to_string(spec.height) + " texels of " + std::to_string(spec.nchannels) +
                " channels (at least 1 x 1 with a channel, at most 2^31 - 1 texels)");
  return {spec.width, spec.height, spec.nchannels, decodesSrgb(encoding, spec.format.basetype),
          spec.x,     spec.y};
}

DecodedImage readTextureFile(const std::string& path, TextureEncoding encoding) {
  const auto in = openTextureFile(path);
  const OIIO::ImageSpec& spec = in->spec();
  DecodedImage out;
  out.width = spec.width;
  out.height = spec.height;
  out.channels = spec.nchannels;
  // 2^28 texels (7.5 GB once fitted) is far past any texture a scene needs; a corrupt header
  // claiming more must not turn into an allocation of that size.
  const long long texels = static_cast<long long>(spec.width) * spec.height;
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || texels > (1ll << 28))
    throw Error("texture '" + path + "' has " + std::to_string(spec.width) + " x " +
                std::to_string(spec.height) + " texels of " + std::to_string(spec.nchannels) +
                " channels (at least 1 x 1 with a channel, at most 2^28 texels)");
  const int nc = spec.nchannels;
  std::vector<float> pixels(static_cast<size_t>(texels) * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw Error("cannot read the pixels of texture '" + path + "': " + in->geterror());
  in->close();
  out.srgbDecoded = decodesSrgb(encoding, spec.format.basetype);
  out.rgb.resize(static_cast<size_t>(texels));
  for (int y = 0; y < spec.height; ++y) {
    // The file's first row is the top of the image; v = 0 is the bottom.
    const float* row = pixels.data() + static_cast<size_t>(spec.height - 1 - y) * spec.width * nc;
    for (int x = 0; x < spec.width; ++x) {
      Vec3 c = decodeTexel(row + static_cast<size_t>(x) * nc, nc, out.srgbDecoded);
      if (!isFinite(c)) ++out.nonFinite;
      out.rgb[static_cast<size_t>(y) * spec.width + x] = c;
    }
  }
  return out;
}

}  // namespace prisme
