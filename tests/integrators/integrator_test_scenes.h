#pragma once
// Shared by the local and Whitted integrator tests: flat spectra (every representation
// then agrees exactly) and the camera sample the render loop draws for a pixel, so that a
// closed form can be evaluated at the very point the renderer shaded.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/rng.h"
#include "image/filter_sampler.h"
#include "scene/camera.h"
#include "scene/scene_description.h"
#include "spectral/spectrum_param.h"

namespace prisme::testing {

// gtest names for tests parameterised by a representation: "hero:4" becomes "hero_4".
inline std::string representationParamName(const ::testing::TestParamInfo<const char*>& p) {
  std::string n = p.param;
  for (char& c : n)
    if (c == ':') c = '_';
  return n;
}

inline CurvePtr flat(double v) {
  return std::make_shared<ConstantCurve>(v);
}

// The scene the integrator tests start from: a unit sphere at the origin, filling most of the
// view of a camera at (0, 0, -4); with the uniform environment, a furnace (a sphere that neither
// absorbs nor emits is then invisible: every pixel sees the radiance).
inline SceneDescription sphereScene(const MaterialDescription& material, int pixels,
                                    float verticalFovDegrees = 40.0f,
                                    std::string file = "<sphere>") {
  SceneDescription s;
  s.file = std::move(file);
  s.camera.position = Vec3(0, 0, -4);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = verticalFovDegrees;
  s.camera.width = s.camera.height = pixels;
  s.materials.push_back(material);
  ShapeDescription sphere;
  sphere.kind = ShapeDescription::Kind::Sphere;
  sphere.radius = 1.0f;
  sphere.material = 0;
  s.shapes.push_back(sphere);
  return s;
}

// A uniform environment of `radiance` at every wavelength.
inline void addUniformEnvironment(SceneDescription& s, double radiance = 1.0) {
  LightDescription env;
  env.kind = LightDescription::Kind::Environment;
  env.spectrum = flat(radiance);
  s.lights.push_back(env);
}

inline SceneDescription sphereFurnace(const MaterialDescription& material, int pixels,
                                      float verticalFovDegrees = 40.0f,
                                      std::string file = "<furnace>") {
  SceneDescription s = sphereScene(material, pixels, verticalFovDegrees, std::move(file));
  addUniformEnvironment(s);
  return s;
}

// The render loop's first sample of a pixel (render_loop.h): the sampler keyed by (seed,
// pixel, 0), its wavelength, film (through the pixel filter) and lens dimensions. With spp = 1 this
// is the only camera ray of the pixel.
template <class R>
struct PixelSample {
  Wavelengths<R::kCapacity> wl;
  Ray ray;
};

template <class R>
PixelSample<R> firstSample(const R& repr, const SceneDescription& s, int x, int y) {
  uint64_t pixel = static_cast<uint64_t>(y) * s.camera.width + x;
  Sampler sampler(s.render.sampler, s.render.seed, pixel, 0);
  PixelSample<R> p;
  p.wl = repr.sampleWavelengths(sampler.get1D(sample_dim::kWavelength));
  FilterSample film = FilterSampler(s.camera.filter).sample(sampler.get2D(sample_dim::kFilm));
  p.ray =
      Camera(s.camera).generateRay(x + film.p.x, y + film.p.y, sampler.get2D(sample_dim::kLens));
  return p;
}

// A curve's channel values as the renderer binds them.
template <class R>
typename R::Spectrum channels(const R& repr, const CurvePtr& curve, CurveRole role,
                              const Wavelengths<R::kCapacity>& wl) {
  return SpectrumParam<R>(repr, curve, role)(repr, wl);
}

}  // namespace prisme::testing
