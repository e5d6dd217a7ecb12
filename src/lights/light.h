#pragma once
// Lights bound to a representation. Point, spot and directional lights are delta lights
// (no MIS possible); area lights are emitting shapes; the environment is constant or, with
// a map, varies with direction (lights/environment_map.h).
// Units: point/spot intensity W sr^-1 nm^-1; directional irradiance W m^-2 nm^-1;
// area and environment radiance W m^-2 sr^-1 nm^-1.
#include <memory>
#include <optional>

#include "core/math.h"
#include "core/warp.h"
#include "geometry/shape_sampler.h"
#include "lights/environment_map.h"
#include "spectral/spectrum_param.h"

namespace prisme {

template <int N>
struct LightSample {
  Vec3 wi{0.0f};                  // from the shading point towards the light
  Vec3 p{0.0f};                   // point on the light (area, point, spot)
  Vec3 n{0.0f};                   // light normal at p (area)
  Vec3 pError{0.0f};              // bound on p's error per coordinate (area)
  float distance = 0;             // infinity for directional and environment
  SampledSpectrum<N> radiance{};  // arriving radiance (or intensity/d², irradiance)
  float pdf = 0.0f;  // solid angle, excluding the light selection probability; 1 for delta
  bool delta = false;
};

enum class LightKind { Point, Spot, Directional, Area, Environment };

template <class R>
struct Light {
  using Spectrum = typename R::Spectrum;
  using Wl = Wavelengths<R::kCapacity>;

  LightKind kind = LightKind::Point;
  SpectrumParam<R> spectrum;
  Vec3 position{0.0f};
  Vec3 direction{0.0f, -1.0f, 0.0f};
  float cosTotalWidth = 0.0f, cosFalloffStart = 1.0f;
  float sceneRadius = 1.0f;  // directional/environment: bounding sphere of the scene
  std::shared_ptr<const ShapeSampler> shape;  // area
  // Environment: the radiance map, whose texels multiply `spectrum` (then D65 white of the
  // light's scale); none for a constant environment.
  std::shared_ptr<const EnvironmentMap> map;
  uint32_t shapeId = 0;
  bool twoSided = false;

  // Whether an area light's surface point emits towards -w (w = ray direction).
  bool emitsTowards(const Vec3& n, const Vec3& w) const {
    return twoSided || glm::dot(n, w) < 0.0f;
  }

  float spotFalloff(const Vec3& wFromLight) const {
    float c = glm::dot(wFromLight, direction);
    if (c >= cosFalloffStart) return 1.0f;
    if (c <= cosTotalWidth) return 0.0f;
    float t = (c - cosTotalWidth) / (cosFalloffStart - cosTotalWidth);
    return t * t * (3.0f - 2.0f * t);  // smoothstep, as pbrt-v4
  }

  // What an environment sends back along -w (w the direction away from the scene), given
  // its spectrum at the path's wavelengths.
  Spectrum environmentRadiance(const Spectrum& emission, const Vec3& w, const Wl& wl) const {
    if (!map) return emission;
    return emission * texelFactor<R>(*map, map->texelAt(w), wl);
  }
  // Solid-angle pdf of sample() choosing direction w of an environment.
  float environmentPdf(const Vec3& w) const { return map ? map->pdf(w) : warp::uniformSpherePdf(); }

  // `emission` is this light's spectrum at the path's wavelengths `wl` (spectrum(repr, wl)),
  // which the tracer evaluates once per path.
  std::optional<LightSample<R::kCapacity>> sample(const Spectrum& emission, const Vec3& ref, Vec2 u,
                                                  float uComponent, const Wl& wl) const {
    LightSample<R::kCapacity> s;
    switch (kind) {
      case LightKind::Point:
      case LightKind::Spot: {
        Vec3 d = position - ref;
        float d2 = glm::dot(d, d);
        if (!(d2 > 0.0f)) return std::nullopt;
        s.distance = std::sqrt(d2);
        s.wi = d / s.distance;
        s.p = position;
        float falloff = kind == LightKind::Spot ? spotFalloff(-s.wi) : 1.0f;
        if (falloff == 0.0f) return std::nullopt;
        s.radiance = emission * (falloff / d2);
        s.pdf = 1.0f;
        s.delta = true;
        return s;
      }
      case LightKind::Directional:
        s.wi = -direction;
        s.distance = std::numeric_limits<float>::infinity();
        s.radiance = emission;
        s.pdf = 1.0f;
        s.delta = true;
        return s;
      case LightKind::Environment: {
        s.distance = std::numeric_limits<float>::infinity();
        if (map) {
          std::optional<EnvironmentSample> es = map->sample(u);
          if (!es) return std::nullopt;
          s.wi = es->wi;
          s.radiance = emission * texelFactor<R>(*map, es->texel, wl);
          s.pdf = es->pdf;
          return s;
        }
        s.wi = warp::squareToUniformSphere(u);
        s.radiance = emission;
        s.pdf = warp::uniformSpherePdf();
        return s;
      }
      case LightKind::Area: {
        ConeSample cone;
        if (shape->isSphere() && shape->sampleSphereCone(ref, u, cone)) {
          s.p = cone.p;
          s.pError = cone.pError;
          s.n = cone.n;
          s.wi = cone.wi;
          s.distance = cone.distance;
          s.pdf = cone.pdfSolidAngle;
        } else {
          ShapeSample ps = shape->sample(u, uComponent);
          Vec3 d = ps.p - ref;
          float d2 = glm::dot(d, d);
          if (!(d2 > 0.0f)) return std::nullopt;
          s.distance = std::sqrt(d2);
          s.wi = d / s.distance;
          s.p = ps.p;
          s.pError = ps.pError;
          s.n = ps.n;
          float cosLight = std::abs(glm::dot(ps.n, s.wi));
          if (cosLight < 1e-7f) return std::nullopt;
          s.pdf = ps.pdfArea * d2 / cosLight;
        }
        if (!emitsTowards(s.n, s.wi) || !(s.pdf > 0.0f) || !std::isfinite(s.pdf))
          return std::nullopt;
        s.radiance = emission;
        return s;
      }
    }
    return std::nullopt;
  }

  // Whether sample() reads its uComponent: the sampler then spends no dimension on it.
  bool usesComponent() const { return kind == LightKind::Area && shape->usesComponent(); }

  // Solid-angle pdf that sample() would have produced the point p (normal n) from ref.
  float pdfArea(const Vec3& ref, const Vec3& p, const Vec3& n) const {
    if (shape->isSphere()) {
      float cone = shape->sphereConePdf(ref);
      if (cone > 0.0f) return cone;
    }
    Vec3 d = p - ref;
    float d2 = glm::dot(d, d);
    float cosLight = std::abs(glm::dot(n, d)) / std::sqrt(d2);
    if (cosLight < 1e-7f) return 0.0f;
    return shape->pdfArea() * d2 / cosLight;
  }
};

}  // namespace prisme
