#include "scene/light_value.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "core/format.h"
#include "core/suggest.h"
#include "scene/environment_value.h"
#include "scene/json_reader.h"
#include "scene/spectrum_value.h"

namespace prisme {
namespace {

// The spectrum under `key` times "scale".
// `what` names the value in messages ("point light intensity").
CurvePtr scaledSpectrum(json::ObjectReader& r, const char* key, const std::string& what) {
  CurvePtr curve = parseSpectrum(r.required(key), SpectrumRole::Emission);
  double scale = r.number("scale", 1.0);
  const json::Value* scaleValue = r.object().find("scale");
  if (!(scale >= 0.0 && std::isfinite(scale)))
    throw scaleValue->error("light scale " + formatNumber(scale) + " must be >= 0");
  if (scale != 1.0) curve = std::make_shared<ScaledCurve>(curve, scale);
  checkEmissionFits(*curve, scaleValue ? *scaleValue : *r.object().find(key), what);
  return curve;
}

// Normalised in double precision: a direction such as [1e38, 1e38, 0] is valid, and
// normalising it in float would give NaN and a light that silently vanishes.
Vec3 unitDirection(json::ObjectReader& r, const char* key) {
  return r.direction(key, Vec3(0.0f));
}

double angle(json::ObjectReader& r, const char* key, double fallback, double max) {
  double a = r.number(key, fallback);
  if (!(a >= 0.0 && a <= max))
    throw r.object().find(key)->error(
        std::string(key) + " " + formatNumber(a) + " degrees must be in " +
        (std::string(key) == "cone_angle" ? "(0, " : "[0, ") + formatNumber(max) + "]");
  return a;
}

void parseSpot(json::ObjectReader& r, LightDescription& light) {
  const json::Value& v = r.object();
  const json::Value* lookAt = r.optional("look_at");
  const json::Value* direction = r.optional("direction");
  if (lookAt && direction)
    throw v.keyError("direction", "give the spot light either 'look_at' or 'direction', not both");
  if (!lookAt && !direction)
    throw v.error("a spot light needs 'look_at' or 'direction' to know where it points");
  if (lookAt) {
    Vec3 target = r.point("look_at", Vec3(0.0f));
    if (target == light.position) throw lookAt->error("the spot light looks at its own position");
    light.direction = glm::normalize(target - light.position);
  } else {
    light.direction = unitDirection(r, "direction");
  }
  double cone = angle(r, "cone_angle", 30.0, 180.0);
  if (const json::Value* c = v.find("cone_angle"); c && cone == 0.0)
    throw c->error("cone_angle must be positive (it is the half angle of the light cone)");
  // Without a falloff the edge of the cone is hard, which is what a user who gives only a
  // cone angle asks for.
  double falloff = angle(r, "falloff_angle", cone, 180.0);
  if (falloff > cone)
    throw v.find("falloff_angle")
        ->error("falloff_angle " + formatNumber(falloff) + " exceeds cone_angle " +
                formatNumber(cone) + ": full intensity must end inside the cone");
  light.cosTotalWidth = static_cast<float>(std::cos(glm::radians(cone)));
  light.cosFalloffStart = static_cast<float>(std::cos(glm::radians(falloff)));
}

}  // namespace

LightDescription parseLight(const json::Value& value, size_t index) {
  std::string what = listItemName(value, "light", index);

  json::ObjectReader r(value, what);
  const json::Value& typeValue = r.required("type");
  std::string type = r.requiredString("type");
  LightDescription light;
  light.where = value.location();
  if (type == "point")
    declareKeys(r, {"position", "intensity", "scale"});
  else if (type == "spot")
    declareKeys(r, {"position", "look_at", "direction", "intensity", "scale", "cone_angle",
                    "falloff_angle"});
  else if (type == "directional")
    declareKeys(r, {"direction", "irradiance", "scale"});
  else if (type == "environment")
    declareKeys(r, {"radiance", "map", "scale", "rotation", "layout"});
  else
    throw typeValue.error("unknown light type '" + type +
                          "'; known types: point, spot, directional, environment" +
                          didYouMean(type, {"point", "spot", "directional", "environment"}));

  if (type == "point" || type == "spot") {
    light.kind = type == "point" ? LightDescription::Kind::Point : LightDescription::Kind::Spot;
    r.required("position");
    light.position = r.point("position", Vec3(0.0f));
    light.spectrum = scaledSpectrum(r, "intensity", type + " light intensity");
    if (light.kind == LightDescription::Kind::Spot) parseSpot(r, light);
  } else if (type == "directional") {
    light.kind = LightDescription::Kind::Directional;
    r.required("direction");
    light.direction = unitDirection(r, "direction");
    light.spectrum = scaledSpectrum(r, "irradiance", "directional light irradiance");
  } else {
    const json::Value* radiance = r.optional("radiance");
    const json::Value* map = r.optional("map");
    if (radiance && map)
      throw value.keyError("map",
                           "give the environment either 'radiance' (the same in every direction) "
                           "or 'map' (a lat-long EXR), not both");
    if (map) {
      parseEnvironmentMap(r, light);
    } else {
      if (!radiance)
        throw value.error(
            "an environment light needs 'radiance' (the same in every direction) or 'map' (a "
            "lat-long EXR)");
      if (r.optional("layout"))
        throw value.keyError("layout",
                             "'layout' says how a 'map' covers the sphere; a constant environment "
                             "has no map");
      if (r.optional("rotation"))
        throw value.keyError("rotation",
                             "'rotation' turns a 'map'; a constant environment looks the same in "
                             "every direction");
      light.kind = LightDescription::Kind::Environment;
      light.spectrum = scaledSpectrum(r, "radiance", "environment light radiance");
    }
  }
  return light;
}

}  // namespace prisme
