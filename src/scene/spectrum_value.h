#pragma once
// SPECTRUM values of a scene file (docs/scene_format.md) turned into curves. Every mistake
// is reported at the JSON value that caused it; errors from a referenced spectrum file keep
// their own file:line and get the scene location appended, so the user sees both ends.
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "core/error.h"
#include "scene/json.h"
#include "scene/json_reader.h"
#include "spectral/spectral_curve.h"

namespace prisme {

// What the spectrum is for decides how an RGB triplet becomes a curve: a reflectance must
// stay within [0, 1] at every wavelength, an emitter's white must be the illuminant's white.
enum class SpectrumRole {
  Reflectance,  // RgbAlbedoCurve; rgb outside [0, 1] is an error
  Emission,     // RgbIlluminantCurve: rgb (1, 1, 1) is D65 with luminance Y = 1
  Unbounded,    // RgbUnboundedCurve: any rgb >= 0, no illuminant factor
};

// Parses any SPECTRUM form; throws a located prisme::Error. Relative file names are
// resolved against the directory of the scene file that holds `value`.
CurvePtr parseSpectrum(const json::Value& value, SpectrumRole role);

// Shared by the other readers of scene values.

// The largest emitted value a light, an emitting shape or an environment map may have, in
// its unit. The renderer multiplies light by geometry and BSDF factors in single precision,
// whose largest number is 3.4e38: 1e39 overflows at once and turned every sample into NaN
// and the image black. The Sun's spectral radiance is about 2e7 W m^-2 sr^-1 nm^-1.
inline constexpr double kMaxEmission = 1e20;
// The smallest peak a light that emits at all may have: its products with BSDF values and
// pdfs would fall below float's normal range (1.2e-38) and flush to zero, a black image (or,
// in rgb, a partly black one) from a light the scene gives.
inline constexpr double kMinEmission = 1e-30;
// Throws, located at `at`, when `curve` (already scaled) exceeds kMaxEmission somewhere in
// 300-830 nm, or `largest` when given (an environment map's largest texel times its scale),
// or when its peak is above 0 but below kMinEmission.
void checkEmissionFits(const SpectralCurve& curve, const json::Value& at, const std::string& what,
                       double largest = 0.0);

// `relative` resolved against the directory of the scene file holding `at` (absolute paths
// are kept). Scenes parsed from a string without a path resolve against the working dir.
std::filesystem::path resolveScenePath(const json::Value& at, const std::string& relative);

// Absolute and normalised, for "(resolved to ...)" in messages.
std::string displayPath(const std::filesystem::path& path);

// `error`'s message followed by "referenced from scene.json:L:C" and the scene line with a
// caret: for errors located in another file (an OBJ, a spectrum file) that the scene named.
Error referencedFrom(const std::exception& error, const json::Value& at);

// Marks `keys` as allowed and runs finish() before any required key is read, so that a typo
// ("kD") is reported as an unknown key with a suggestion rather than as a missing "kd".
void declareKeys(json::ObjectReader& reader, std::initializer_list<std::string_view> keys);

// "shape 3 (quad)": the item's kind and index, with its "type" when it has one, so that
// every message about it says which one is meant (peeked before the schema is read).
std::string listItemName(const json::Value& item, std::string_view kind, size_t index);

}  // namespace prisme
