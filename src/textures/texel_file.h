#pragma once
// A texture file read a rectangle at a time through OpenImageIO's ImageCache (in the image
// module, textures/image_codec.h), for textures too large to hold whole (TextureImage's
// tiled store). The ImageCache keeps its own small cache of the file's stored tiles (or of 64-row
// strips of a scanline file: "autotile" with "autoscanline"), bounded at kImageCacheMB; the texels
// fitted from them live in TileCache.
//
// The texels are decoded as readTextureFile decodes them (decodeTexel), rows bottom first.
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "textures/image_file.h"

namespace prisme {

class TexelFile {
 public:
  static constexpr float kImageCacheMB = 32.0f;

  // The file's header read by probeTextureFile; throws prisme::Error as it does.
  TexelFile(std::string path, TextureEncoding encoding);

  const std::string& path() const { return path_; }
  const TextureFileInfo& info() const { return info_; }
  int width() const { return info_.width; }
  int height() const { return info_.height; }

  // Texels of columns [x0, x1) and rows [y0, y1) (counted from the bottom), decoded to
  // linear, into `out` row by row from (x0, y0); non-finite ones are left as they are. Throws
  // prisme::Error naming the file when the pixels cannot be read (a truncated file).
  void read(int x0, int x1, int y0, int y1, std::vector<Vec3>& out) const;

 private:
  std::string path_;
  TextureFileInfo info_;
};

}  // namespace prisme
