#pragma once
// Spectral image textures of a scene file: {"texture": "paint.exr", ...} where the EXR holds
// reflective channels of the spectral layout (textures/spectral_image_file.h). The members
// are those of an RGB texture; "scale" must be a number and "encoding" cannot be "srgb".
#include <memory>
#include <string>

#include "scene/json.h"
#include "textures/spectral_image.h"

namespace prisme {

// True when the texture file at `path` (resolved) is a spectral EXR.
bool isSpectralTextureFile(const std::string& path);

// `texture`: the texture object; `file`: its "texture" member, where errors about the file
// are located (scale and encoding errors at those members). `key` names the parameter. The
// image is read once per (file, scale, pyramid) and shared while anything holds it.
std::shared_ptr<const SpectralImage> loadSpectralTexture(const json::Value& texture,
                                                         const json::Value& file, const char* key,
                                                         bool pyramid);

}  // namespace prisme
