#include "scene/material_spectrum.h"

#include <string>

#include "scene/texture_value.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// The embedded metal tables have two value columns (n and k), which a spectrum given by name
// cannot pick from; without this check the library would throw an error with no location.
void rejectMultiColumnName(const json::Value& v, const char* key) {
  const json::Value* name = v.isString() ? &v : v.isObject() ? v.find("name") : nullptr;
  if (!name || !name->isString() || !hasNamedSpectrum(name->asString())) return;
  const SpectrumTable& t = embeddedTable(name->asString());
  if (t.columns.size() <= 1) return;
  std::string columns;
  for (const std::string& c : t.columnNames) columns += (columns.empty() ? "" : ", ") + c;
  throw name->error(std::string(key) + ": the compiled-in table '" + name->asString() + "' has " +
                    std::to_string(t.columns.size()) + " value columns (" + columns +
                    ") and a spectrum name cannot pick one; for a measured metal use "
                    "\"metal\": \"gold\" (or silver, copper, aluminium)");
}

// The parameters a texture may stand for, quoted when one is given elsewhere.
const char* const kTexturable =
    "kd, ks (lambert, phong, phong_classic, blinn_phong, cook_torrance, ward), reflectance "
    "(mirror, conductor), ka (phong, phong_classic, blinn_phong), eta and k (conductor, "
    "cook_torrance with a conductor Fresnel), and as scalar textures n "
    "(phong, phong_classic, blinn_phong), "
    "roughness (cook_torrance, ward, a rough dielectric) and a mix's weight";

Error noTexture(const json::Value& v, const std::string& key) {
  return v.error(key + " does not take a texture; textures apply to " + kTexturable);
}

}  // namespace

CurvePtr parameterSpectrum(const json::Value& v, SpectrumRole role, const char* key) {
  if (isTextureValue(v)) throw noTexture(v, key);
  rejectMultiColumnName(v, key);
  return parseSpectrum(v, role);
}

}  // namespace prisme
