#include "scene/material_value.h"

#include <cfloat>
#include <sstream>

#include "scene/json_reader.h"
#include "scene/spectrum_value.h"

namespace prisme {
namespace {

std::string formatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// parseSpectrum already rejects negative values; what is left for a reflectance is the
// upper bound. maxValue() is exact for tables and constants and a tight bound for the RGB
// curves, so it is what the message quotes.
CurvePtr reflectance(json::ObjectReader& r, const char* key, bool required) {
  const json::Value* v = required ? &r.required(key) : r.optional(key);
  if (!v) return nullptr;
  CurvePtr curve = parseSpectrum(*v, SpectrumRole::Reflectance);
  if (curve->maxValue() > 1.0)
    throw v->error(std::string(key) + " exceeds 1 at some wavelength (max " +
                   formatNumber(curve->maxValue()) +
                   "): a surface cannot reflect more light than it receives");
  return curve;
}

// Phong's diffuse and specular lobes share the incoming energy, so their albedos must add
// up to at most 1 at every wavelength that any representation samples.
void checkPhongEnergy(const SpectralCurve& kd, const SpectralCurve& ks, const json::Value& at) {
  double worst = -1.0, worstNm = 0.0;
  for (double nm = kLambdaMinUv; nm <= kLambdaMax; nm += 1.0) {
    double sum = kd.eval(nm) + ks.eval(nm);
    if (sum > worst) worst = sum, worstNm = nm;
  }
  // A little slack: kd = 0.6, ks = 0.4 must not fail on the last bit of rounding.
  if (worst > 1.0 + 1e-9)
    throw at.error("phong kd + ks exceeds 1 at " + formatNumber(worstNm) + " nm (kd " +
                   formatNumber(kd.eval(worstNm)) + " + ks " + formatNumber(ks.eval(worstNm)) +
                   " = " + formatNumber(worst) +
                   "): the material would reflect more light than it receives");
}

}  // namespace

MaterialDescription parseMaterial(const std::string& name, const json::Value& value) {
  std::string what = "material '" + name + "'";
  json::ObjectReader r(value, what);
  MaterialDescription m;
  m.name = name;
  m.where =
      SourceLocation{value.doc() ? value.doc()->fileName() : "", value.line(), value.column()};
  const json::Value& typeValue = r.required("type");
  std::string type = r.requiredString("type");
  if (type == "lambert") {
    declareKeys(r, {"kd"});
    m.type = MaterialType::Lambert;
    m.kd = reflectance(r, "kd", true);
  } else if (type == "phong") {
    declareKeys(r, {"kd", "ks", "n", "ka"});
    m.type = MaterialType::Phong;
    m.kd = reflectance(r, "kd", true);
    m.ks = reflectance(r, "ks", true);
    double n = r.number("n", 1.0);
    if (!(n >= 0.0 && n <= FLT_MAX))
      throw value.find("n")->error("phong exponent n " + formatNumber(n) + " must be >= 0");
    m.exponent = static_cast<float>(n);
    if (const json::Value* ka = r.optional("ka"))
      m.ka = parseSpectrum(*ka, SpectrumRole::Reflectance);
    checkPhongEnergy(*m.kd, *m.ks, *value.find("ks"));
  } else {
    throw typeValue.error("unknown material type '" + type + "' for " + what +
                          "; known types: lambert, phong");
  }
  // The local (ambient) model needs some ka; the diffuse colour is the classic default.
  if (!m.ka) m.ka = m.kd;
  return m;
}

std::vector<MaterialDescription> parseMaterials(const json::Value& materials) {
  std::vector<MaterialDescription> result;
  for (const json::Member& member : materials.members())
    result.push_back(parseMaterial(member.key, member.value));
  return result;
}

}  // namespace prisme
