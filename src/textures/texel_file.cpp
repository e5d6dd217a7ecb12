#include "textures/texel_file.h"

#include <filesystem>
#include <limits>

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace prisme {
namespace {

// One private ImageCache for every tiled texture (a shared one would mix with a host
// application's settings), never torn down while a texture may still read from it.
OIIO::ImageCache& imageCache() {
  static OIIO::ImageCache* cache = [] {
    OIIO::ImageCache* c = OIIO::ImageCache::create(false);
    c->attribute("max_memory_MB", TexelFile::kImageCacheMB);
    c->attribute("autotile", 64);
    // Full-width strips: a PNG or JPEG decodes a row once, not once per 64-column tile.
    c->attribute("autoscanline", 1);
    return c;
  }();
  return *cache;
}

void checkSize(const std::string& path, int width, int height, int channels) {
  // A texel's index in a level is an int (TexelTaps).
  const long long texels = static_cast<long long>(width) * height;
  if (width <= 0 || height <= 0 || channels <= 0 || texels > std::numeric_limits<int>::max())
    throw Error("texture '" + path + "' has " + std::to_string(width) + " x " +
                std::to_string(height) + " texels of " + std::to_string(channels) +
                " channels (at least 1 x 1 with a channel, at most 2^31 - 1 texels)");
}

}  // namespace

TextureFileInfo probeTextureFile(const std::string& path, TextureEncoding encoding) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("texture file '" + path + "' does not exist or is not a file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw Error("cannot read texture '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  checkSize(path, spec.width, spec.height, spec.nchannels);
  return {spec.width, spec.height, spec.nchannels, decodesSrgb(encoding, spec.format.basetype)};
}

TexelFile::TexelFile(std::string path, TextureEncoding encoding) : path_(std::move(path)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec))
    throw Error("texture file '" + path_ + "' does not exist or is not a file");
  OIIO::ImageSpec spec;
  if (!imageCache().get_imagespec(OIIO::ustring(path_), spec))
    throw Error("cannot read texture '" + path_ + "': " + imageCache().geterror());
  checkSize(path_, spec.width, spec.height, spec.nchannels);
  info_ = {spec.width, spec.height, spec.nchannels, decodesSrgb(encoding, spec.format.basetype)};
  originX_ = spec.x;
  originY_ = spec.y;
}

void TexelFile::read(int x0, int x1, int y0, int y1, std::vector<Vec3>& out) const {
  const int nc = info_.channels, w = x1 - x0, h = y1 - y0;
  std::vector<float> pixels(static_cast<size_t>(w) * h * nc);
  // Bottom rows [y0, y1) are the file's rows [H - y1, H - y0), top first.
  const int fileY0 = info_.height - y1;
  if (!imageCache().get_pixels(OIIO::ustring(path_), 0, 0, originX_ + x0, originX_ + x1,
                               originY_ + fileY0, originY_ + fileY0 + h, 0, 1, 0, nc,
                               OIIO::TypeDesc::FLOAT, pixels.data()))
    throw Error("cannot read the pixels of texture '" + path_ + "': " + imageCache().geterror());
  out.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const float* row = pixels.data() + static_cast<size_t>(h - 1 - y) * w * nc;
    for (int x = 0; x < w; ++x)
      out[static_cast<size_t>(y) * w + x] =
          decodeTexel(row + static_cast<size_t>(x) * nc, nc, info_.srgbDecoded);
  }
}

}  // namespace prisme
