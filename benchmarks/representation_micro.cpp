// Per-representation costs of the three operations the renderer repeats: projecting a
// curve onto the channels, evaluating a BRDF on them and converting them to XYZ.
//
//   ./build/representation_micro [--benchmark_filter=hero]
//
// Fixed-wavelength representations (rgb, meyer, full) project a curve once per scene, so
// their "Project" is a preparation cost and "Param" (SpectrumParam lookup, what a path
// pays) is a copy; hero projects at every path vertex, so its "Param" is its "Project".
// The figures are per call; read them next to samples/s from `prisme compare`.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "materials/bsdf.h"
#include "spectral/representation_dispatch.h"
#include "spectral/spectrum_library.h"
#include "spectral/spectrum_param.h"

namespace prisme {
namespace {

constexpr int kInputs = 256;  // rotated through, so no call sees a constant input

template <class R>
std::vector<Wavelengths<R::kCapacity>> wavelengthSets(const R& repr) {
  Rng rng(7, 1);
  std::vector<Wavelengths<R::kCapacity>> wl;
  for (int i = 0; i < kInputs; ++i) wl.push_back(repr.sampleWavelengths(rng.nextFloat()));
  return wl;
}

template <class R>
void project(benchmark::State& state, R repr) {
  CurvePtr curve = namedSpectrum("tcs05");
  auto wl = wavelengthSets(repr);
  size_t i = 0;
  for (auto _ : state) {
    auto s = repr.project(*curve, CurveRole::Reflectance, wl[i++ % kInputs]);
    benchmark::DoNotOptimize(s);
  }
}

// One SpectrumParam lookup at a path's wavelengths.
template <class R>
void lookUp(benchmark::State& state, const SpectrumParam<R>& p, const R& repr) {
  auto wl = wavelengthSets(repr);
  size_t i = 0;
  for (auto _ : state) {
    auto s = p(repr, wl[i++ % kInputs]);
    benchmark::DoNotOptimize(s);
  }
}

template <class R>
void param(benchmark::State& state, R repr) {
  lookUp(state, SpectrumParam<R>(repr, namedSpectrum("tcs05"), CurveRole::Reflectance), repr);
}

// A measured metal's n: Johnson & Christy's knots are photon energies converted to nm,
// off any regular grid, so hero looks the table up at each path's wavelengths (a conductor
// hit pays this twice, for n and k).
template <class R>
void paramMetal(benchmark::State& state, R repr) {
  const SpectrumTable& gold = embeddedTable("metal_au");
  lookUp(state,
         SpectrumParam<R>(repr, curveFromTable(gold, "n", "metal_au n"), CurveRole::Unbounded),
         repr);
}

// What a camera sample pays to choose its wavelengths (hero: the warp and the estimator
// weight; the fixed representations return their nominal set).
template <class R>
void sampleWavelengths(benchmark::State& state, R repr) {
  std::vector<float> u;
  Rng rng(5, 3);
  for (int k = 0; k < kInputs; ++k) u.push_back(rng.nextFloat());
  size_t i = 0;
  for (auto _ : state) {
    auto wl = repr.sampleWavelengths(u[i++ % kInputs]);
    benchmark::DoNotOptimize(wl);
  }
}

template <class R>
void evalCos(benchmark::State& state, R repr) {
  using B = Bsdf<R::kCapacity>;
  auto wl = repr.sampleWavelengths(0.5f);
  auto kd = repr.project(*namedSpectrum("tcs05"), CurveRole::Reflectance, wl);
  auto ks = repr.project(ConstantCurve(0.2), CurveRole::Reflectance, wl);
  B bsdf(models::PhongNormalised<R::kCapacity>{kd, ks, 20.0f});
  Rng rng(3, 2);
  std::vector<std::pair<Vec3, Vec3>> dirs;
  auto upper = [&] {
    Vec3 v(rng.nextFloat() - 0.5f, rng.nextFloat() - 0.5f, rng.nextFloat() + 0.05f);
    return glm::normalize(v);
  };
  for (int k = 0; k < kInputs; ++k) dirs.emplace_back(upper(), upper());
  size_t i = 0;
  for (auto _ : state) {
    const auto& [wo, wi] = dirs[i++ % kInputs];
    auto f = bsdf.evalCos(wo, wi);
    benchmark::DoNotOptimize(f);
  }
}

template <class R>
void toXyz(benchmark::State& state, R repr) {
  auto wl = wavelengthSets(repr);
  std::vector<typename R::Spectrum> values;
  for (int k = 0; k < kInputs; ++k)
    values.push_back(repr.project(*namedSpectrum("tcs05"), CurveRole::Reflectance, wl[k]));
  size_t i = 0;
  for (auto _ : state) {
    size_t k = i++ % kInputs;
    Vec3d xyz = repr.toXyz(values[k], wl[k]);
    benchmark::DoNotOptimize(xyz);
  }
}

void registerAll(const std::string& name) {
  withRepresentation(RepresentationSpec::parse(name), [&](const auto& repr) {
    using R = std::decay_t<decltype(repr)>;
    benchmark::RegisterBenchmark(("Project/" + name).c_str(), project<R>, repr);
    benchmark::RegisterBenchmark(("Param/" + name).c_str(), param<R>, repr);
    benchmark::RegisterBenchmark(("ParamMetal/" + name).c_str(), paramMetal<R>, repr);
    benchmark::RegisterBenchmark(("Wavelengths/" + name).c_str(), sampleWavelengths<R>, repr);
    benchmark::RegisterBenchmark(("EvalCos/" + name).c_str(), evalCos<R>, repr);
    benchmark::RegisterBenchmark(("ToXyz/" + name).c_str(), toXyz<R>, repr);
    return 0;
  });
}

}  // namespace
}  // namespace prisme

int main(int argc, char** argv) {
  for (const char* name : {"rgb", "meyer", "hero:4", "hero:16", "full:10", "full:5", "full:1"})
    prisme::registerAll(name);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
