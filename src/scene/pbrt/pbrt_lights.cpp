// LightSource: point, spot, distant and infinite. Intensities follow pbrt-v4's photometric
// normalisation (pbrt_spectrum.cpp) and its "power" and "illuminance" parameters.
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "image/exr_io.h"
#include "scene/pbrt/pbrt_converter.h"

namespace prisme::pbrt {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 point(const ParamList& params, const char* key, glm::dvec3 fallback) {
  std::optional<std::vector<double>> v = params.getPoint3(key);
  return v ? glm::dvec3((*v)[0], (*v)[1], (*v)[2]) : fallback;
}

}  // namespace

void Converter::light(const std::string& type, const ParamList& params, const Loc& at) {
  const std::string what = "LightSource \"" + type + "\"";
  const Mat4d m = world(gs_.ctm);
  JsonOut l;
  double scale = params.getFloat("scale", 1.0);
  if (type == "point" || type == "spot") {
    glm::dvec3 from(m * glm::dvec4(point(params, "from", glm::dvec3(0.0)), 1.0));
    l.set("type", type);
    l.set("position", JsonOut::numbers({from.x, from.y, from.z}));
    l.set("intensity", lightSpectrum(params, "I", scale, what));
    double solidAngle = 4.0 * kPi;
    if (type == "spot") {
      glm::dvec3 a = point(params, "from", glm::dvec3(0.0)), b = point(params, "to", {0, 0, 1});
      glm::dvec3 dir = glm::dvec3(m * glm::dvec4(b - a, 0.0));
      if (glm::length(dir) == 0.0) throw at.error(what + ": 'from' and 'to' coincide");
      dir = glm::normalize(dir);
      double cone = params.getFloat("coneangle", 30.0);
      double delta = params.getFloat("conedelta", 5.0);
      if (!(cone > 0.0 && cone <= 180.0)) throw at.error(what + ": coneangle must be in (0, 180]");
      double falloff = std::clamp(cone - delta, 0.0, cone);
      l.set("direction", JsonOut::numbers({dir.x, dir.y, dir.z}));
      l.set("cone_angle", cone);
      l.set("falloff_angle", falloff);
      // pbrt-v4's spot light: the smoothstep falloff integrates to this solid angle.
      double c0 = std::cos(glm::radians(falloff)), c1 = std::cos(glm::radians(cone));
      solidAngle = 2.0 * kPi * (1.0 - 0.5 * (c0 + c1));
    }
    double power = params.getFloat("power", -1.0);
    if (power > 0.0) scale *= power / solidAngle;
  } else if (type == "distant") {
    glm::dvec3 a = point(params, "from", glm::dvec3(0.0)), b = point(params, "to", {0, 0, 1});
    glm::dvec3 dir = glm::dvec3(m * glm::dvec4(b - a, 0.0));
    if (glm::length(dir) == 0.0) throw at.error(what + ": 'from' and 'to' coincide");
    dir = glm::normalize(dir);
    l.set("type", "directional");
    l.set("direction", JsonOut::numbers({dir.x, dir.y, dir.z}));
    l.set("irradiance", lightSpectrum(params, "L", scale, what));
    double e = params.getFloat("illuminance", -1.0);
    if (e > 0.0) scale *= e;
  } else if (type == "infinite") {
    infinite(params, at, what);
    return;
  } else {
    unsupported(at, "LightSource/" + type, what + " is not supported; skipped");
    for (const Param& p : params.params) p.used = true;
    return;
  }
  if (!(scale >= 0.0 && std::isfinite(scale))) throw at.error(what + ": scale must be >= 0");
  if (scale != 1.0) l.set("scale", scale);
  reportUnused(params, what);
  if (l.hasNonFinite())
    throw at.error(what +
                   " transformed goes beyond a double's range (its transformation "
                   "scales or moves it too far)");
  l.setComment(at.where());
  lights_.push(l);
}

void Converter::infinite(const ParamList& params, const Loc& at, const std::string& what) {
  JsonOut l;
  l.set("type", "environment");
  double scale = params.getFloat("scale", 1.0);
  const Param* file = params.find("filename");
  if (!file) {
    l.set("radiance", lightSpectrum(params, "L", scale, what));
  } else {
    if (params.find("L")) throw at.error(what + " takes either 'L' or 'filename', not both");
    std::string name = params.getString("filename", "");
    std::filesystem::path path = resolveAsset(name);
    ExrImage header;
    try {
      header = readExr(path.string(), ExrContent::HeaderOnly);
    } catch (const Error& e) {
      throw file->loc.error("environment map '" + name +
                            "' is not a readable OpenEXR image: " + e.what());
    }
    const bool equalArea = header.width == header.height;
    if (!equalArea && header.width != 2 * header.height)
      throw file->loc.error("environment map '" + name + "' is " + std::to_string(header.width) +
                            " x " + std::to_string(header.height) +
                            "; pbrt-v4's infinite light takes a square equal-area octahedral "
                            "map, and prisme also reads equirectangular (2:1) ones");
    l.set("map", assetPath(name));
    glm::dmat3 lightToWorld(world(gs_.ctm));
    for (int i = 0; i < 3; ++i) lightToWorld[i] = glm::normalize(lightToWorld[i]);
    glm::dmat3 q = lightToWorld;
    if (equalArea) {
      // pbrt-v4's own layout (EqualAreaSquareToSphere in light space), which prisme reads
      // as it is: only the light's transform remains.
      l.set("layout", "equal_area");
    } else {
      // pbrt's equirectangular map (pbrt-v3's InfiniteAreaLight): texel (u, v) looks along
      // (sin θ cos φ, sin θ sin φ, cos θ) with θ = π v, φ = 2π u, in light space. prisme's
      // (environment_map.h) looks along (sin θ sin φ, cos θ, -sin θ cos φ); this matrix
      // takes prisme's map direction to pbrt's light-space one.
      glm::dmat3 toPbrt(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0));
      q = lightToWorld * toPbrt;
    }
    if (glm::determinant(q) < 0.0) {
      unsupported(file->loc, "mirrored environment",
                  "this environment map's orientation in prisme's world is a mirror image of "
                  "pbrt's, which a rotation cannot express: it renders mirrored left to right");
      q = q * glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    }
    glm::dquat rot = glm::quat_cast(q);
    double angle = glm::degrees(glm::angle(rot));
    if (angle > 1e-9) {
      glm::dvec3 axis = glm::axis(rot);
      JsonOut r, step;
      r.set("axis", JsonOut::numbers({axis.x, axis.y, axis.z}));
      r.set("angle", angle);
      step.set("rotate", r);
      l.set("rotation", JsonOut(JsonOut::Array{step}));
    }
  }
  if (!(scale >= 0.0 && std::isfinite(scale))) throw at.error(what + ": scale must be >= 0");
  if (scale != 1.0) l.set("scale", scale);
  reportUnused(params, what);
  if (l.hasNonFinite())
    throw at.error(what +
                   " transformed goes beyond a double's range (its transformation "
                   "scales or moves it too far)");
  l.setComment(at.where());
  lights_.push(l);
}

}  // namespace prisme::pbrt
