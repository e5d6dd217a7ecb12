#include "scene/camera_value.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "core/format.h"
#include "core/memory_budget.h"
#include "core/suggest.h"
#include "integrators/integrator_registry.h"
#include "scene/filter_value.h"
#include "scene/json_reader.h"
#include "scene/scene_effects.h"
#include "scene/transform_value.h"
#include "spectral/representation_dispatch.h"

namespace prisme {
namespace {

double degrees(double radians) {
  return radians * 180.0 / 3.14159265358979323846;
}

// Positive and finite, with the key in the message.
double positive(const json::Value& v, const char* key, const char* unit) {
  double x = v.asNumber();
  if (!(x > 0.0 && std::isfinite(x)))
    throw v.error(std::string(key) + " " + formatNumber(x) + unit + " must be positive");
  return x;
}

// "resolution": [w, h], whole numbers; also the film aspect ratio check needs it.
void parseResolution(const json::Value& v, CameraDescription& camera) {
  if (!v.isArray() || v.size() != 2)
    throw v.error("expected [width, height] in pixels for 'resolution'");
  int size[2];
  for (int i = 0; i < 2; ++i) {
    double x = v[i].asNumber();
    if (x != std::floor(x) || x < 1.0 || x > 65536.0)
      throw v[i].error("resolution " + std::string(i == 0 ? "width" : "height") + " " +
                       formatNumber(x) + " must be a whole number of pixels in [1, 65536]");
    size[i] = static_cast<int>(x);
  }
  camera.width = size[0];
  camera.height = size[1];
  // Per pixel the film accumulates XYZ in double precision (24 bytes) and the outputs hold
  // RGBA floats for the EXR, the display image and its 8-bit copy (16 + 12 + 3 bytes).
  constexpr uint64_t kBytesPerPixel = 24 + 16 + 12 + 3;
  uint64_t pixels = static_cast<uint64_t>(size[0]) * static_cast<uint64_t>(size[1]);
  if (auto why =
          exceedsMemory(saturatingBytes(pixels, kBytesPerPixel),
                        "resolution " + std::to_string(size[0]) + "x" + std::to_string(size[1]),
                        "the film and its output images"))
    throw v.error(*why);
}

// "aperture_radius" and "focus_distance" (scene units). Without an aperture the camera is a
// pinhole and a focus distance changes nothing; with one, the focus distance is needed:
// there is no distance a user would expect by default, so the message suggests the
// look_at point's, the usual choice.
void parseLens(const json::Value* aperture, const json::Value* focus, std::optional<Vec3> lookAt,
               CameraDescription& camera) {
  if (aperture) {
    double a = aperture->asNumber();
    if (!(a >= 0.0 && a <= json::kMaxCoordinate))
      throw aperture->error("aperture_radius " + formatNumber(a) + " must be in [0, " +
                            formatNumber(json::kMaxCoordinate) +
                            "] (the lens radius in scene units; 0 is a pinhole)");
    camera.apertureRadius = static_cast<float>(a);
  }
  if (focus) {
    double f = focus->asNumber();
    if (!(f > 0.0 && f <= json::kMaxCoordinate))
      throw focus->error("focus_distance " + formatNumber(f) +
                         " must be positive (the distance of the sharp plane along the view "
                         "axis, in scene units) and at most " +
                         formatNumber(json::kMaxCoordinate));
    camera.focusDistance = static_cast<float>(f);
  }
  if (camera.apertureRadius > 0.0f && !focus) {
    std::string hint;
    if (lookAt) {
      double d = glm::length(glm::dvec3(*lookAt) - glm::dvec3(camera.position));
      hint = " (look_at is " + formatNumber(d) + " away)";
    }
    throw aperture->error("aperture_radius " + formatNumber(aperture->asNumber()) +
                          " needs 'focus_distance', the distance along the view axis that is "
                          "sharp" +
                          hint);
  }
}

}  // namespace

CameraDescription parseCamera(const json::Value& value) {
  json::ObjectReader r(value, "camera");
  CameraDescription camera;
  camera.position = r.point("position", camera.position);

  const json::Value* lookAt = r.optional("look_at");
  const json::Value* direction = r.optional("direction");
  if (lookAt && direction)
    throw value.keyError("direction", "give the camera either 'look_at' or 'direction', not both");
  if (lookAt) {
    camera.lookAt = r.point("look_at", camera.lookAt);
    if (camera.lookAt == camera.position)
      throw lookAt->error(
          "the camera looks at its own position: 'look_at' must differ from "
          "'position'");
  } else {
    Vec3 d = r.direction("direction", Vec3(0.0f, 0.0f, 1.0f));
    // One unit ahead would round back onto a position far from the origin (1e12 + 1 == 1e12
    // in float), so the point looked at is as far ahead as the position is from the origin.
    float reach = std::max({1.0f, std::abs(camera.position.x), std::abs(camera.position.y),
                            std::abs(camera.position.z)});
    camera.lookAt = camera.position + reach * d;
  }

  const json::Value* up = r.optional("up");
  if (up) camera.up = r.direction("up", camera.up);
  // What the Camera will compute, in the same float arithmetic: a view direction or a right
  // vector that is not finite would reach Embree as a NaN ray.
  Vec3 view = glm::normalize(camera.lookAt - camera.position);
  Vec3 right = glm::cross(view, glm::normalize(camera.up));
  if (!isFinite(view))
    throw(lookAt ? *lookAt : value)
        .error("the camera's view direction is not finite in single precision");
  if (!(glm::length(right) >= 1e-3f)) {
    if (up)
      throw up->error(
          "the camera 'up' vector must be non-zero and not parallel to the view direction");
    // The default up: the view is what the scene gave, so the message points there.
    const json::Value* given = lookAt ? lookAt : direction;
    throw(given ? *given : value)
        .error(
            "the camera looks straight up or down, along the default 'up' [0, 1, 0]; give "
            "an 'up' that is not parallel to the view direction");
  }

  const json::Value* fov = r.optional("fov");
  const json::Value* focal = r.optional("focal_length");
  const json::Value* film = r.optional("film_size");
  if (const json::Value* res = r.optional("resolution")) parseResolution(*res, camera);
  const json::Value* aperture = r.optional("aperture_radius");
  const json::Value* focus = r.optional("focus_distance");
  if (const json::Value* filter = r.optional("filter")) camera.filter = parseFilter(*filter);
  r.finish();
  parseLens(aperture, focus, lookAt ? std::optional<Vec3>(camera.lookAt) : std::nullopt, camera);

  if (fov && (focal || film))
    throw value.keyError(focal ? "focal_length" : "film_size",
                         "give the camera either 'fov' or 'focal_length' with 'film_size', "
                         "not both");
  if (fov) {
    double f = fov->asNumber();
    if (!(f > 0.0 && f < 180.0))
      throw fov->error("fov " + formatNumber(f) +
                       " degrees must be in (0, 180) (it is the vertical field of view)");
    camera.verticalFovDegrees = static_cast<float>(f);
  } else if (focal || film) {
    if (!focal) throw film->error("'film_size' needs 'focal_length' to give a field of view");
    if (!film)
      throw focal->error(
          "'focal_length' needs 'film_size' (the film height in mm, or "
          "[width, height]) to give a field of view");
    double f = positive(*focal, "focal_length", " mm");
    double height;
    if (film->isArray()) {
      if (film->size() != 2) throw film->error("expected film_size as [width, height] in mm");
      double w = positive((*film)[0], "film width", " mm");
      height = positive((*film)[1], "film height", " mm");
      // A film of another shape than the image would stretch it: say so instead.
      double filmAspect = w / height;
      double imageAspect = static_cast<double>(camera.width) / camera.height;
      if (std::abs(filmAspect / imageAspect - 1.0) > 0.01)
        throw film->error("film aspect ratio " + formatNumber(filmAspect) +
                          " differs from the resolution's " + formatNumber(imageAspect));
    } else {
      height = positive(*film, "film_size", " mm");
    }
    // As the renderer holds it (a float): a focal length short enough rounds to 180
    // degrees, one long enough to 0, and neither is a field of view.
    const float fovDegrees = static_cast<float>(2.0 * degrees(std::atan(0.5 * height / f)));
    if (!(fovDegrees > 0.0f && fovDegrees < 180.0f))
      throw focal->error("focal_length " + formatNumber(f) + " mm with a film " +
                         formatNumber(height) + " mm high gives a vertical field of view of " +
                         formatNumber(fovDegrees) + " degrees; it must be in (0, 180)");
    camera.verticalFovDegrees = fovDegrees;
  }
  return camera;
}

// "effects": ["shadows", "reflection", ...]: what the render must simulate, in place of
// what prisme would derive from the scene's content (scene/scene_effects.h).
static unsigned parseEffects(const json::Value& list) {
  if (!list.isArray())
    throw list.error("expected a list of effects, e.g. [\"shadows\", \"reflection\"]");
  EffectSet set;
  const std::vector<std::string> names = effectNames();
  for (const json::Value& item : list.items()) {
    std::string name = item.asString();
    std::optional<Effect> e = parseEffect(name);
    if (!e) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      const std::string* close = closestMatch(name, names);
      throw item.error("unknown effect '" + name + "' (known: " + known + ")" +
                       (close ? "; did you mean '" + *close + "'?" : ""));
    }
    if (set.has(*e)) throw item.error("effect '" + name + "' is listed twice");
    set.add(*e);
  }
  return set.bits;
}

RenderSettings parseRender(const json::Value& value) {
  json::ObjectReader r(value, "render");
  RenderSettings s;
  s.spp = r.integer("spp", s.spp, 1, 1 << 24);
  s.maxDepth = r.integer("max_depth", s.maxDepth, 0, 1024);
  s.maxDepthGiven = value.find("max_depth") != nullptr;
  s.rouletteDepth = r.integer("roulette_depth", s.rouletteDepth, 0, 1024);
  if (const json::Value* seed = r.optional("seed")) {
    double x = seed->asNumber();
    // Doubles hold whole numbers exactly only up to 2^53.
    if (x != std::floor(x) || x < 0.0 || x > 9007199254740992.0) {
      // Every digit: 9007199254740994 must not read as 9.0072e+15, which looks in range.
      char digits[32];
      std::snprintf(digits, sizeof digits, "%.17g", x);
      throw seed->error("seed " + std::string(digits) + " must be a whole number in [0, 2^53]");
    }
    s.seed = static_cast<uint64_t>(x);
  }
  if (const json::Value* sampler = r.optional("sampler")) {
    std::string name = sampler->asString();
    std::optional<SamplerKind> kind = parseSamplerKind(name);
    if (!kind) {
      const std::vector<std::string> known{"sobol", "independent"};
      const std::string* close = closestMatch(name, known);
      throw sampler->error("unknown sampler '" + name + "' (known: " + kSamplerNames + ")" +
                           (close ? "; did you mean '" + *close + "'?" : ""));
    }
    s.sampler = *kind;
  }
  if (const json::Value* effects = r.optional("effects")) s.effects = parseEffects(*effects);
  if (const json::Value* integrator = r.optional("integrator")) {
    s.integratorGiven = true;
    s.integrator = integrator->asString();
    if (!findIntegrator(s.integrator))
      throw integrator->error(unknownIntegratorMessage(s.integrator));
  }
  if (const json::Value* rep = r.optional("representation")) {
    s.representationGiven = true;
    s.representation = rep->asString();
    try {
      RepresentationSpec::parse(s.representation);
    } catch (const Error& e) {
      throw rep->error(e.what());
    }
  }
  r.finish();
  return s;
}

}  // namespace prisme
