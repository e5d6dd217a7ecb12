#pragma once
// Textures of a conductor's complex index n + ik (pbrt-v4's ConductorMaterial takes "eta" and
// "k" as spectrum textures): an image of RGB indices ({"texture": "eta.exr", "scale", ...},
// the options of colour textures) or a checkerboard of two INDEX spectra
// ({"checkerboard": [INDEX, INDEX], "uv_scale", "uv_offset"}); README, "Textures".
//
// An index is not bounded by 1, so an image is not read as an albedo: its texels, times
// "scale", are divided by twice the largest channel of the image, which leaves each in
// [0, 1/2] (none is clamped), and each is upsampled with the Jakob-Hanika sigmoid of that
// colour; a lookup is multiplied back (SpectrumTexture::valueScale). The brightest texel gets
// pbrt-v4's RGBUnboundedSpectrum, the others the same construction with the image's scale.
// Such images are always held whole (they are small; README, "Textures", Memory).
#include "scene/index_value.h"
#include "scene/json.h"
#include "textures/texture.h"

namespace prisme {

// `key` ("eta" or "k") names it in messages; `sign`: eta > 0 at every wavelength of every
// texel and MIP level (k >= 0 holds by construction). Each value must fit indexFitsFloat.
// Sets `standIn` to the curve that stands for the texture where one curve is needed (the
// scene analysis): an image's mean, or the checkerboard's spectral square if it has one.
// Throws a located Error.
TexturePtr parseIndexTexture(const json::Value& v, const char* key, IndexSign sign,
                             CurvePtr& standIn);

}  // namespace prisme
