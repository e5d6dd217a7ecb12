#pragma once
// Scalar texture values of a scene file, where a material takes a roughness or a Phong
// exponent: an image read as one channel ({"texture": "rough.png", "channel": "g", ...}) or
// a checkerboard of two numbers ({"checkerboard": [0.05, 0.4], ...}); README, "Textures".
#include <array>
#include <string>

#include "scene/json.h"
#include "textures/float_texture.h"
#include "textures/image_file.h"

namespace prisme {

// How the texels of an image become one number.
enum class TextureChannel { Luminance, R, G, B };

struct FloatTextureDefaults {
  // Data, not colour: no sRGB decoding unless the scene says "encoding": "srgb".
  TextureEncoding encoding = TextureEncoding::Linear;
  TextureChannel channel = TextureChannel::Luminance;
};

// `key` names the parameter in messages ("roughness"). Image paths are resolved against the
// scene file's directory; the image is read once per (file, encoding, channel, scale, pyramid)
// and shared.
FloatTexturePtr parseFloatTexture(const json::Value& v, const char* key,
                                  const FloatTextureDefaults& defaults = {});

// The smallest ([0]) and largest ([1]) value `t` (parsed from `v`) returns, where to report
// each (the checkerboard's square, the image's "texture") and a note saying which texel or
// square it is, for a range check to append to its message.
struct FloatTextureExtreme {
  double value = 0.0;
  const json::Value* at = nullptr;
  std::string note;
};
std::array<FloatTextureExtreme, 2> floatTextureExtremes(const json::Value& v,
                                                        const FloatTexture& t);

// The single channel of a linear RGB texel.
float channelValue(const Vec3& rgb, TextureChannel channel);

}  // namespace prisme
