#include "scene/index_value.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "core/format.h"
#include "core/suggest.h"
#include "scene/index_texture_value.h"
#include "scene/material_spectrum.h"
#include "scene/spectrum_value.h"
#include "scene/texture_value.h"
#include "spectral/curve_checks.h"
#include "spectral/dispersion.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

Error signError(const json::Value& at, const char* key, IndexSign sign, double x, double nm) {
  std::string where = std::isnan(nm) ? "" : " at " + formatNumber(nm) + " nm";
  return at.error(std::string(key) +
                  (sign == IndexSign::Positive ? " must be positive" : " must be >= 0") +
                  "; found " + formatNumber(x) + where);
}

bool signOk(double x, IndexSign sign) {
  return std::isfinite(x) && (sign == IndexSign::Positive ? x > 0.0 : x >= 0.0);
}

}  // namespace

// 1/η² is what a ray sees from inside; it must not underflow either, or a valid-looking index
// (1e20) turns into NaN directions that reach Embree.
// A tiny index is the mirror case: 1e-20 squares to nothing and its inverse square
// overflows, and 1e-300 is 0 as a float (an eta that passed as positive).
// A conductor's Fresnel term squares n² - k² and takes 4 n² k² (fresnel.cpp): an index whose
// fourth power, times 4, overflows (above ~3.04e9) made NaN samples and a black object.
bool indexFitsFloat(double x) {
  if (x == 0.0) return true;  // k = 0; a zero eta is refused as non-positive
  const float f = static_cast<float>(x);
  const float inverse = 1.0f / f;
  return f != 0.0f && std::isfinite(4.0f * (f * f) * (f * f)) && std::isfinite(inverse * inverse) &&
         inverse * inverse >= FLT_MIN && f * f >= FLT_MIN;
}

namespace {

void checkSign(const SpectralCurve& curve, const json::Value& at, const char* key, IndexSign sign,
               double extraNm = -1.0) {
  std::vector<double> where = checkWavelengths(curve);
  if (extraNm >= kLambdaMinUv && extraNm <= kLambdaMax) where.push_back(extraNm);
  for (double nm : where) {
    double x = curve.eval(nm);
    if (!signOk(x, sign)) throw signError(at, key, sign, x, nm);
    if (!indexFitsFloat(x))
      throw at.error(std::string(key) + " " + formatNumber(x) + " at " + formatNumber(nm) +
                     " nm is out of range: its fourth power or inverse square does not fit a float "
                     "(indices of real materials are below 100)");
  }
}

// Inline tables entry by entry, so that the caret lands on the offending number rather than
// on the table (parseSpectrum would also reject a negative entry, as a spectrum, not an index).
void checkTableEntries(const json::Value& v, const char* key, IndexSign sign) {
  const json::Value* table = v.isArray() ? &v : v.isObject() ? v.find("table") : nullptr;
  if (!table || !table->isArray()) return;
  for (const json::Value& pair : table->items()) {
    if (!pair.isArray() || pair.size() != 2 || !pair[0].isNumber() || !pair[1].isNumber()) continue;
    double x = pair[1].asNumber();
    if (!signOk(x, sign)) throw signError(pair[1], key, sign, x, pair[0].asNumber());
  }
}

}  // namespace

CurvePtr parseIndexSpectrum(const json::Value& v, const char* key, IndexSign sign) {
  if (v.isNumber() && !signOk(v.asNumber(), sign))
    throw signError(v, key, sign, v.asNumber(), std::nan(""));
  checkTableEntries(v, key, sign);
  CurvePtr curve = parameterSpectrum(v, SpectrumRole::Unbounded, key);
  checkSign(*curve, v, key, sign);
  return curve;
}

namespace {

std::vector<double> finiteNumbers(const json::Value& v, size_t minCount, size_t maxCount,
                                  const std::string& expected) {
  if (!v.isArray() || v.size() < minCount || v.size() > maxCount)
    throw v.error("expected " + expected + ", found " +
                  (v.isArray() ? "an array of " + std::to_string(v.size()) + " elements"
                               : std::string(json::describe(v.type()))));
  std::vector<double> out;
  for (const json::Value& x : v.items()) {
    if (!x.isNumber() || !std::isfinite(x.asNumber()))
      throw x.error("expected a finite number in " + expected);
    out.push_back(x.asNumber());
  }
  return out;
}

CurvePtr cauchy(const json::Value& object) {
  json::ObjectReader r(object, "Cauchy index");
  const json::Value& c = r.required("cauchy");
  r.finish();
  std::vector<double> a =
      finiteNumbers(c, 2, 3, "[A, B] or [A, B, C] (n = A + B/λ² + C/λ⁴, λ in µm)");
  CurvePtr curve = std::make_shared<CauchyCurve>(a[0], a[1], a.size() > 2 ? a[2] : 0.0);
  // A Cauchy curve with B and C of opposite signs turns once, possibly between grid points.
  checkSign(*curve, c, "eta", IndexSign::Positive,
            cauchyExtremumNm(a[1], a.size() > 2 ? a[2] : 0.0));
  return curve;
}

CurvePtr sellmeier(const json::Value& object) {
  json::ObjectReader r(object, "Sellmeier index");
  const json::Value& s = r.required("sellmeier");
  r.finish();
  json::ObjectReader coefficients(s, "Sellmeier coefficients");
  const json::Value& bv = coefficients.required("b");
  const json::Value& cv = coefficients.required("c");
  coefficients.finish();
  const std::string three = "3 numbers (n² = 1 + Σ Bᵢ λ² / (λ² - Cᵢ), λ in µm, Cᵢ in µm²)";
  std::vector<double> b = finiteNumbers(bv, 3, 3, three), c = finiteNumbers(cv, 3, 3, three);
  for (size_t i = 0; i < 3; ++i)
    if (c[i] < 0.0)
      throw cv[i].error("Sellmeier C" + std::to_string(i + 1) + " = " + formatNumber(c[i]) +
                        " must be >= 0: it is the square of a resonance wavelength in µm");
  // SellmeierCurve clamps n² to keep its square root real; a resonance inside the band would
  // thus pass as a tiny index instead of an error, so n² is checked here unclamped.
  // A 0.1 nm grid: n² changes sign only across a resonance, where it runs off to +-Inf within
  // a few tenths of a nm of √Cᵢ.
  for (int step = 0; step <= 5300; ++step) {
    double nm = kLambdaMinUv + 0.1 * step;
    double l2 = sqr(nm * 1e-3), n2 = 1.0;
    for (size_t i = 0; i < 3; ++i) n2 += b[i] * l2 / (l2 - c[i]);
    if (!(n2 > 0.0) || !std::isfinite(n2))
      throw s.error("eta must be positive; the Sellmeier n² is " + formatNumber(n2) + " at " +
                    formatNumber(nm) +
                    " nm (a resonance, some √Cᵢ, lies in or next to 300-830 nm)");
  }
  CurvePtr curve = std::make_shared<SellmeierCurve>(std::array<double, 3>{b[0], b[1], b[2]},
                                                    std::array<double, 3>{c[0], c[1], c[2]});
  checkSign(*curve, s, "eta", IndexSign::Positive);
  return curve;
}

}  // namespace

CurvePtr parseDielectricEta(const json::Value& v) {
  if (v.isString()) {
    std::string s = lower(v.asString());
    // Before the spectrum lookup, so that a stray "bk7.spd" cannot shadow the preset.
    if (s == "bk7") return glassBk7();
    if (s == "fused_silica") return glassFusedSilica();
    std::error_code ec;
    if (!hasNamedSpectrum(s) && !std::filesystem::exists(resolveScenePath(v, v.asString()), ec))
      throw v.error("eta '" + v.asString() +
                    "' is neither a glass preset (bk7, fused_silica), a compiled-in spectrum "
                    "nor a spectrum file (resolved to " +
                    displayPath(resolveScenePath(v, v.asString())) + ")");
  }
  if (v.isObject() && v.find("cauchy")) return cauchy(v);
  if (v.isObject() && v.find("sellmeier")) return sellmeier(v);
  return parseIndexSpectrum(v, "eta", IndexSign::Positive);
}

namespace {

struct Metal {
  std::array<const char*, 3> names;  // unused slots are nullptr
  const char* table;
};
constexpr std::array<Metal, 4> kMetals = {{{{"gold", "au", nullptr}, "metal_au"},
                                           {{"silver", "ag", nullptr}, "metal_ag"},
                                           {{"copper", "cu", nullptr}, "metal_cu"},
                                           {{"aluminium", "aluminum", "al"}, "metal_al"}}};

}  // namespace

void parseConductorIndex(json::ObjectReader& r, MaterialDescription& m) {
  const json::Value* metal = r.optional("metal");
  const json::Value* e = r.optional("eta");
  const json::Value* k = r.optional("k");
  const json::Value& object = r.object();
  if (metal && (e || k))
    throw object.keyError(e ? "eta" : "k",
                          "give either 'metal' or 'eta' and 'k' for " + r.what() + ", not both");
  if (metal) {
    std::optional<MetalIndex> found = metalIndex(r.string("metal", ""));
    if (!found) {
      std::vector<std::string> names;
      for (const Metal& known : kMetals)
        for (const char* n : known.names)
          if (n) names.emplace_back(n);
      throw metal->error("unknown metal '" + metal->asString() +
                         "'; known metals: gold (au), silver (ag), copper (cu), aluminium (al)" +
                         didYouMean(metal->asString(), names));
    }
    m.eta = found->eta;
    m.k = found->k;
    return;
  }
  if (!e && !k)
    throw object.error(r.what() +
                       " needs 'metal' (gold, silver, copper, aluminium) or 'eta' and 'k' (the "
                       "complex index n + ik)");
  if (!e || !k)
    throw object.keyError(e ? "eta" : "k", std::string("'") + (e ? "eta" : "k") + "' needs '" +
                                               (e ? "k" : "eta") +
                                               "' too: a conductor's index is complex, n + ik");
  auto index = [](const json::Value& v, const char* key, IndexSign sign, CurvePtr& curve,
                  TexturePtr& texture) {
    if (isTextureValue(v))
      texture = parseIndexTexture(v, key, sign, curve);
    else
      curve = parseIndexSpectrum(v, key, sign);
  };
  index(*e, "eta", IndexSign::Positive, m.eta, m.etaTexture);
  index(*k, "k", IndexSign::NonNegative, m.k, m.kTexture);
}

std::optional<MetalIndex> metalIndex(std::string_view name) {
  std::string s = lower(name);
  for (const Metal& metal : kMetals)
    for (const char* n : metal.names)
      if (n && s == n) {
        const SpectrumTable& t = embeddedTable(metal.table);
        return MetalIndex{metal.table, curveFromTable(t, "n", std::string(metal.table) + " n"),
                          curveFromTable(t, "k", std::string(metal.table) + " k")};
      }
  return std::nullopt;
}

}  // namespace prisme
