// What fluorescence costs per path vertex in full:STEP: the measured CIBA12 matrix
// projected on the bins and stored by its non-zero band, applied to a spectrum (what the
// tracer does once per fluorescent vertex), beside the dense product it replaces.
//
//   ./build/reradiation_micro
//
// Counters: "band" = floats stored for the band, "dense" = floats a dense matrix needs,
// "bytes" = memory of the band.
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "materials/banded_reradiation.h"
#include "spectral/bins_representation.h"
#include "spectral/reradiation_matrix.h"

namespace prisme {
namespace {

template <int N>
void bandedApply(benchmark::State& state, double step) {
  BinsRepresentation<N> repr(step, kLambdaMinUv);
  std::string why;
  auto m = repr.projectReradiation(measuredReradiation("ciba12"), why);
  BandedReradiation<N> band(*m);
  Rng rng(3, 5);
  SampledSpectrum<N> in;
  for (int i = 0; i < N; ++i) in[i] = rng.nextFloat();
  for (auto _ : state) {
    auto out = band.apply(in);
    benchmark::DoNotOptimize(out);
    in[0] = out[N / 2] * 1e-3f;
  }
  state.counters["bins"] = repr.channelCount();
  state.counters["band"] = static_cast<double>(band.storedEntries());
  state.counters["dense"] = static_cast<double>(N) * N;
  state.counters["bytes"] = static_cast<double>(band.storedEntries() * sizeof(float));
}

template <int N>
void denseApply(benchmark::State& state, double step) {
  BinsRepresentation<N> repr(step, kLambdaMinUv);
  std::string why;
  auto m = repr.projectReradiation(measuredReradiation("ciba12"), why);
  Rng rng(3, 5);
  SampledSpectrum<N> in;
  for (int i = 0; i < N; ++i) in[i] = rng.nextFloat();
  for (auto _ : state) {
    auto out = m->apply(in);
    benchmark::DoNotOptimize(out);
    in[0] = out[N / 2] * 1e-3f;
  }
  state.counters["bytes"] = static_cast<double>(N) * N * sizeof(float);
}

void Banded_full5(benchmark::State& s) {
  bandedApply<128>(s, 5.0);
}
void Dense_full5(benchmark::State& s) {
  denseApply<128>(s, 5.0);
}
void Banded_full1(benchmark::State& s) {
  bandedApply<544>(s, 1.0);
}
void Dense_full1(benchmark::State& s) {
  denseApply<544>(s, 1.0);
}
BENCHMARK(Banded_full5);
BENCHMARK(Dense_full5);
BENCHMARK(Banded_full1);
BENCHMARK(Dense_full1);

}  // namespace
}  // namespace prisme

BENCHMARK_MAIN();
