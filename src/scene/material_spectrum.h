#pragma once
// Material parameters given as a SPECTRUM where no texture may stand (docs/scene_format.md,
// "materials"): a texture there is refused, saying which parameters take one, and so is a
// compiled-in table of several value columns named as if it were one spectrum.
#include "scene/json.h"
#include "scene/spectrum_value.h"
#include "spectral/spectral_curve.h"

namespace prisme {

// `key` names the parameter in messages. Throws a located Error.
CurvePtr parameterSpectrum(const json::Value& v, SpectrumRole role, const char* key);

}  // namespace prisme
