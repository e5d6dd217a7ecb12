#pragma once
// Indices of refraction of a scene's materials (docs/scene_format.md, INDEX): a dielectric's
// eta (a glass preset, a Cauchy or Sellmeier law, any SPECTRUM) and a conductor's complex
// index n + ik (a measured metal, or eta and k). Each is checked where the renderer's float
// arithmetic needs it: positive (k non-negative), and with a square and inverse square that
// fit a float, or a valid-looking index (1e20) would turn into NaN directions.
#include <optional>
#include <string>
#include <string_view>

#include "scene/json.h"
#include "scene/json_reader.h"
#include "scene/scene_description.h"

namespace prisme {

enum class IndexSign { Positive, NonNegative };  // eta > 0, k >= 0

// An index given as a SPECTRUM (unbounded: indices are not reflectances), each value of the
// sign and fitting indexFitsFloat. `key` names it in messages. Throws a located Error.
CurvePtr parseIndexSpectrum(const json::Value& v, const char* key, IndexSign sign);

// The renderer computes with an index as a float, and the Fresnel and Snell formulas use x²
// and 1/x²: true when both are finite (x = 0 passes; its sign is checked apart).
bool indexFitsFloat(double x);

// A dielectric's "eta". Throws a located Error.
CurvePtr parseDielectricEta(const json::Value& v);

// The complex index of a conductor or of a cook_torrance conductor Fresnel, into m.eta and
// m.k: "metal" or "eta" with "k" (the keys must already be declared to `r`).
void parseConductorIndex(json::ObjectReader& r, MaterialDescription& m);

// The measured complex index n + ik of a metal named in a scene ("gold" or "au", "silver" or
// "ag", "copper" or "cu", "aluminium", "aluminum" or "al"; case-insensitive), from the
// embedded tables spectra/metal_*.spd; nullopt for any other name.
struct MetalIndex {
  std::string table;  // embedded table name, e.g. "metal_au"
  CurvePtr eta, k;
};
std::optional<MetalIndex> metalIndex(std::string_view name);

}  // namespace prisme
