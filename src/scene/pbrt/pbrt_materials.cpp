// Materials and textures. pbrt-v4's microfacet roughness becomes a GGX alpha as pbrt-v4
// computes it: alpha = sqrt(roughness) with remaproughness (the default), else roughness
// (TrowbridgeReitzDistribution::RoughnessToAlpha, pbrt-v4 scattering.h).
#include <algorithm>
#include <cmath>

#include "scene/json.h"
#include "scene/pbrt/pbrt_converter.h"
#include "scene/spectrum_value.h"

namespace prisme::pbrt {
namespace {

// pbrt-v4 treats a distribution with alpha below this as perfectly smooth (EffectivelySmooth).
constexpr double kSmoothAlpha = 1e-3;
// coateddiffuse with a smooth coat is approximated by a microfacet lobe, which needs a width.
constexpr double kMinCoatAlpha = 0.01;

struct Metal {
  const char* symbol;
  const char* prisme;
};
constexpr Metal kMetals[] = {
    {"Cu", "copper"}, {"Au", "gold"}, {"Ag", "silver"}, {"Al", "aluminium"}};

// "metal-Cu-eta" -> "Cu" (with suffix "eta" or "k"), else "".
std::string metalSymbol(const Param* p, const char* suffix) {
  if (!p || p->type != "spectrum" || p->strings.empty()) return "";
  const std::string& s = p->strings[0];
  std::string tail = std::string("-") + suffix;
  if (s.rfind("metal-", 0) != 0 || s.size() <= 6 + tail.size() ||
      s.compare(s.size() - tail.size(), tail.size(), tail) != 0)
    return "";
  return s.substr(6, s.size() - 6 - tail.size());
}

}  // namespace

std::string Converter::addMaterial(const std::string& name, JsonOut m, const Loc& at) {
  m.setComment(at.where());
  materials_.set(name, std::move(m));
  return name;
}

std::string Converter::defaultMaterial() {
  if (defaultMaterial_.empty()) {
    // pbrt-v4's material when none is given: diffuse with reflectance 0.5.
    JsonOut m;
    m.set("type", "lambert");
    m.set("kd", 0.5);
    defaultMaterial_ = "pbrt_default";
    materials_.set(defaultMaterial_, m);
  }
  return defaultMaterial_;
}

std::optional<JsonOut> Converter::textured(const ParamList& params, const std::string& name,
                                           const std::string& what, bool isFloat) {
  const Param* p = params.find(name);
  if (!p) return std::nullopt;
  if (p->type == "texture") {
    const std::string& tex = p->strings[0];
    auto& table = textures_[isFloat ? 1 : 0];
    auto it = table.find(tex);
    if (it == table.end())
      throw p->loc.error("unknown " + std::string(isFloat ? "float" : "spectrum") + " texture '" +
                         tex + "'");
    return it->second;
  }
  return spectrum(*p, what);
}

std::optional<JsonOut> Converter::material(const std::string& type, const ParamList& params,
                                           const Loc& at, const std::string& what) {
  // A roughness is a number or a float texture; a texture becomes prisme's scalar texture
  // with "remap": "sqrt" under remaproughness, which takes the square root after filtering,
  // where pbrt-v4 applies RoughnessToAlpha to the filtered value.
  const bool remap = params.getBool("remaproughness", true);
  auto roughnessOf = [&](const char* key, const JsonOut& fallback) -> JsonOut {
    const Param* p = params.find(key);
    if (!p) return fallback;
    if (p->type != "texture") {
      double r = params.getFloat(key, 0.0);
      if (r < 0.0) throw at.error(what + ": roughness must be >= 0");
      return remap ? std::sqrt(r) : r;
    }
    std::optional<JsonOut> t = textured(params, key, what, true);
    if (!t) {
      unsupported(p->loc, what + "/" + key,
                  what + ": its " + key + " texture was skipped; " + fallback.compact() + " used");
      return fallback;
    }
    if (t->isNumber()) {
      if (t->number() < 0.0) throw at.error(what + ": roughness must be >= 0");
      return remap ? std::sqrt(t->number()) : t->number();
    }
    if (remap) t->set("remap", "sqrt");
    return *t;
  };
  // The (u, v) alphas, each a number or a texture object.
  auto alphas = [&](double fallback) {
    JsonOut r = roughnessOf("roughness", remap ? std::sqrt(fallback) : fallback);
    return std::make_pair(roughnessOf("uroughness", r), roughnessOf("vroughness", r));
  };
  // pbrt-v4's EffectivelySmooth, known at import only for constants: a texture counts as rough.
  auto smooth = [](const std::pair<JsonOut, JsonOut>& a) {
    return a.first.isNumber() && a.second.isNumber() &&
           std::max(a.first.number(), a.second.number()) < kSmoothAlpha;
  };
  auto roughnessJson = [](const std::pair<JsonOut, JsonOut>& a) {
    if (a.first.compact() == a.second.compact()) return a.first;
    return JsonOut(JsonOut::Array{a.first, a.second});
  };

  JsonOut m;
  if (type == "interface") {
    reportUnused(params, what);
    return std::nullopt;
  }
  if (type == "diffuse") {
    m.set("type", "lambert");
    m.set("kd", textured(params, "reflectance", what, false).value_or(JsonOut(0.5)));
  } else if (type == "conductor") {
    const Param* eta = params.find("eta");
    const Param* k = params.find("k");
    std::pair<JsonOut, JsonOut> a = alphas(0.0);
    if (smooth(a)) {
      m.set("type", "conductor");
    } else {
      m.set("type", "cook_torrance");
      m.set("kd", 0.0);
      m.set("ks", 1.0);
      m.set("fresnel", "conductor");
      m.set("distribution", "ggx");
      m.set("roughness", roughnessJson(a));
    }
    std::string se = metalSymbol(eta, "eta"), sk = metalSymbol(k, "k");
    const char* metal = nullptr;
    if (!eta && !k) se = sk = "Cu";  // pbrt-v4's default conductor is copper
    for (const Metal& x : kMetals)
      if (se == x.symbol && sk == x.symbol) metal = x.prisme;
    if (metal) {
      m.set("metal", metal);
    } else {
      // A spectrum texture becomes prisme's index texture (pbrt-v4 evaluates eta and k as
      // unbounded spectrum textures).
      auto index = [&](const Param* p, const char* key,
                       const std::string& symbol) -> std::optional<JsonOut> {
        if (!p || !symbol.empty()) return std::nullopt;
        return p->type == "texture" ? textured(params, key, what, false) : spectrum(*p, what);
      };
      std::optional<JsonOut> je = index(eta, "eta", se), jk = index(k, "k", sk);
      if (je && jk) {
        m.set("eta", *je);
        m.set("k", *jk);
      } else {
        unsupported(eta ? eta->loc
                    : k ? k->loc
                        : at,
                    what + "/eta",
                    what +
                        ": this eta and k pair is not available in prisme (its metals: "
                        "metal-Cu, -Au, -Ag, -Al, or eta and k both given as spectra or "
                        "RGB); copper used");
        m.set("metal", "copper");
      }
    }
  } else if (type == "dielectric") {
    m.set("type", "dielectric");
    const Param* eta = params.find("eta");
    if (eta && eta->type == "spectrum" && !eta->strings.empty() && eta->strings[0] == "glass-BK7") {
      m.set("eta", "bk7");
    } else if (eta) {
      if (std::optional<JsonOut> e = spectrum(*eta, what)) m.set("eta", *e);
    }
    std::pair<JsonOut, JsonOut> a = alphas(0.0);
    if (!smooth(a)) {
      m.set("roughness", roughnessJson(a));
      m.set("distribution", "ggx");
    }
  } else if (type == "coateddiffuse") {
    // Approximation: the coat's specular reflection as a GGX lobe with dielectric Fresnel
    // over the Lambertian base (cook_torrance), without the coat's interreflection and
    // absorption; ks = 1 - max(kd) keeps the sum within the energy bound the loader checks.
    m.set("type", "cook_torrance");
    std::optional<JsonOut> kd = textured(params, "reflectance", what, false);
    JsonOut base = kd.value_or(JsonOut(0.5));
    m.set("kd", base);
    double ks = 0.0;
    if (base.isNumber() || base.isArray()) {
      std::unique_ptr<json::Document> doc =
          json::Document::parse(base.compact(), (jsonDir_ / "<reflectance>").string());
      CurvePtr curve = parseSpectrum(doc->root(), SpectrumRole::Reflectance);
      double peak = 0.0;
      for (double nm = 300.0; nm <= 830.0; nm += 1.0) peak = std::max(peak, curve->eval(nm));
      ks = std::max(0.0, 1.0 - peak - 1e-6);
    } else {
      unsupported(at, what + "/coat",
                  what +
                      ": with a textured or named reflectance the coat "
                      "is dropped (ks = 0)");
    }
    m.set("ks", ks);
    m.set("fresnel", "dielectric");
    m.set("eta", params.getFloat("eta", 1.5));
    m.set("distribution", "ggx");
    std::pair<JsonOut, JsonOut> a = alphas(0.0);
    for (JsonOut* x : {&a.first, &a.second})
      if (x->isNumber()) *x = std::max(x->number(), kMinCoatAlpha);
    m.set("roughness", roughnessJson(a));
    // Thickness and the coat's medium only shape what the approximation leaves out.
    params.find("thickness");
    params.find("maxdepth");
    params.find("nsamples");
    params.find("g");
    if (const Param* albedo = params.find("albedo");
        albedo && albedo->numbers != std::vector<double>(albedo->numbers.size(), 0.0))
      unsupported(albedo->loc, what + "/albedo",
                  what + ": a scattering coat (albedo) is not supported; skipped");
  } else if (type == "mix") {
    const Param* names = params.find("materials");
    if (!names || names->type != "string" || names->strings.size() != 2)
      throw at.error(what + " needs \"string materials\" [ \"a\" \"b\" ]");
    for (const std::string& n : names->strings)
      if (!materials_.find(n))
        throw names->loc.error(what + ": '" + n +
                               "' is not a named material defined before (interface materials "
                               "cannot be mixed)");
    m.set("type", "mix");
    auto pair = [&](int first) {
      return JsonOut(JsonOut::Array{JsonOut(names->strings[static_cast<size_t>(first)]),
                                    JsonOut(names->strings[static_cast<size_t>(1 - first)])});
    };
    // pbrt-v4 picks the second material with probability amount; prisme's weight is the
    // share of the first. A constant becomes 1 - amount; a texture cannot be inverted, so the
    // two materials swap places and the texture is the weight as it stands.
    std::optional<JsonOut> texture;
    if (const Param* p = params.find("amount"); p && p->type == "texture") {
      texture = textured(params, "amount", what, true);
      if (!texture)
        unsupported(p->loc, what + "/amount", what + ": its amount texture was skipped; 0.5 used");
    }
    if (texture && !texture->isNumber()) {
      m.set("materials", pair(1));
      m.set("weight", *texture);
    } else {
      double amount = texture ? texture->number() : params.getFloat("amount", 0.5);
      if (!(amount >= 0.0 && amount <= 1.0)) throw at.error(what + ": amount must be in [0, 1]");
      m.set("materials", pair(0));
      m.set("weight", 1.0 - amount);
    }
  } else {
    unsupported(at, "Material/" + type,
                "material \"" + type + "\" is not supported; pbrt's default diffuse 0.5 used");
    for (const Param& p : params.params) p.used = true;
    m.set("type", "lambert");
    m.set("kd", 0.5);
    return m;
  }
  reportUnused(params, what);
  return m;
}

}  // namespace prisme::pbrt
