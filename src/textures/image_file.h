#pragma once
// Texture images read through OpenImageIO's ImageInput (any format it reads: PNG, JPEG, TIFF,
// EXR, HDR, ...; textures/image_codec.h) and decoded to linear floats.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "core/math.h"

namespace prisme {

// How stored values become linear ones. Auto: sRGB for integer formats (8 and 16 bit), which
// hold display-encoded colour, linear for half and float, which hold radiometric values.
enum class TextureEncoding { Auto, Srgb, Linear };

// The sRGB electro-optical transfer function (IEC 61966-2-1), for a value in [0, 1].
float srgbToLinear(float encoded);

struct DecodedImage {
  int width = 0, height = 0;
  std::vector<Vec3> rgb;  // bottom row first (v = 0), linear
  size_t nonFinite = 0;   // NaN or Inf texels, left in rgb for the caller to refuse
  bool srgbDecoded = false;
  int channels = 0;  // in the file; 1 or 2 (grey, grey + alpha) become grey RGB, alpha is unused
};

// One texel of `nc` stored channels (as floats, the file's scale) made linear RGB: 1 or 2
// channels become grey, an sRGB one is clamped to [0, 1] and decoded; a non-finite one is
// left as it is, for the caller to refuse. Shared by the whole-file and the tiled readers so
// that both give the same texels.
inline Vec3 decodeTexel(const float* p, int nc, bool srgb) {
  Vec3 c = nc >= 3 ? Vec3(p[0], p[1], p[2]) : Vec3(p[0]);
  if (srgb && isFinite(c))
    for (int i = 0; i < 3; ++i) c[i] = srgbToLinear(std::clamp(c[i], 0.0f, 1.0f));
  return c;
}

// Whether stored values are display-encoded under `encoding`: `integerFormat`, stored as 8-
// or 16-bit integers.
bool decodesSrgb(TextureEncoding encoding, bool integerFormat);

// Throws prisme::Error naming `path` when the file is missing, unreadable or has no pixels.
DecodedImage readTextureFile(const std::string& path, TextureEncoding encoding);

// A file's size and encoding from its header alone, for the tiled reader (TexelFile), which
// reads up to 2^31 - 1 texels. Throws prisme::Error as readTextureFile does for a missing
// or unreadable file or one without pixels.
struct TextureFileInfo {
  int width = 0, height = 0, channels = 0;
  bool srgbDecoded = false;
  int originX = 0, originY = 0;  // the data window's
};
TextureFileInfo probeTextureFile(const std::string& path, TextureEncoding encoding);

}  // namespace prisme
