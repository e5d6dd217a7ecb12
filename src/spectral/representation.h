#pragma once
// The contract every colour representation fulfils. A representation decides:
//  - which wavelengths a path carries (sampleWavelengths),
//  - how a spectral curve becomes channel values (project),
//  - how channel values become XYZ (toXyz),
//  - what happens when only one wavelength may continue (terminateSecondary, dispersion):
//    hero keeps its hero wavelength as a single-wavelength estimator; the fixed
//    representations pick one channel uniformly and scale it by the channel count, an
//    unbiased choice that lets rgb and meyer approximate dispersion with their nominal
//    wavelengths and lets full:STEP render it exactly per bin,
//  - whether it can carry a reradiation (fluorescence) matrix (projectReradiation).
// The renderer is a template over this contract, instantiated once per representation and
// chosen by name in representation_dispatch.h only.
#include <array>
#include <concepts>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/spectral_curve.h"

namespace prisme {

// How a curve is meant, which matters only where a representation is not point-sampled:
// rgb white-balances reflectances under D65 and projects emitters by their XYZ.
enum class CurveRole { Reflectance, Emission, Unbounded };

template <int N>
struct Wavelengths {
  std::array<float, N> nm{};  // wavelength each channel carries now (nominal for rgb)
  // hero: the wavelength each channel is observed at (toXyz, the estimator weights). It is
  // nm until a fluorescent vertex changes what the channel carries to an excitation
  // wavelength; the observed one stays.
  std::array<float, N> observed{};
  std::array<float, N> weight{};  // per-channel estimator weight (hero); 0 = channel unused
  int count = N;                  // channels in use; the rest pad (weight 0)
  int keptChannel = -1;           // after terminateSecondary: the one channel that continues
};

// A bispectral reradiation function M(emission, excitation) (fluorescence); the diagonal
// is ordinary reflectance. Filled in by the fluorescence materials.
class BispectralFunction {
 public:
  virtual ~BispectralFunction() = default;
  virtual double eval(double emissionNm, double excitationNm) const = 0;
  // Whether light below `nm` is reradiated at all: the wavelength range must then reach
  // there. The default assumes it is.
  virtual bool excitedBelow(double) const { return true; }
};

// A reradiation matrix projected onto a representation's channels: out = M · in.
template <int N>
struct ChannelMatrix {
  std::vector<std::array<float, N>> rows = std::vector<std::array<float, N>>(N);
  SampledSpectrum<N> apply(const SampledSpectrum<N>& in) const {
    SampledSpectrum<N> out;
    for (int i = 0; i < N; ++i) {
      float s = 0.0f;
      for (int j = 0; j < N; ++j) s += rows[i][j] * in[j];
      out[i] = s;
    }
    return out;
  }
};

// The fixed representations' terminateSecondary: one channel uniformly at random.
template <int N>
float keepOneChannelUniformly(Wavelengths<N>& wl, float u) {
  if (wl.keptChannel >= 0) return 1.0f;  // already terminated
  wl.keptChannel = std::min(wl.count - 1, static_cast<int>(u * static_cast<float>(wl.count)));
  return static_cast<float>(wl.count);
}

template <class R>
concept Representation = requires(const R r, const SpectralCurve& curve,
                                  Wavelengths<R::kCapacity>& wl, const typename R::Spectrum& s,
                                  const BispectralFunction& bispectral) {
  typename R::Spectrum;
  { R::kCapacity } -> std::convertible_to<int>;
  // True when the wavelengths never change between paths, so curves may be projected once.
  { R::kFixedWavelengths } -> std::convertible_to<bool>;
  { r.name() } -> std::convertible_to<std::string>;
  { r.channelCount() } -> std::convertible_to<int>;
  { r.sampleWavelengths(0.5f) } -> std::same_as<Wavelengths<R::kCapacity>>;
  { r.project(curve, CurveRole::Reflectance, wl) } -> std::same_as<typename R::Spectrum>;
  { r.toXyz(s, wl) } -> std::same_as<Vec3d>;
  // Dispersion: keeps one channel (wl.keptChannel) and returns the factor the path's
  // throughput in that channel must be multiplied by; the tracer zeroes the others.
  { r.terminateSecondary(wl, 0.5f) } -> std::convertible_to<float>;
  // nullopt with `why` filled in when the representation cannot carry reradiation.
  {
    r.projectReradiation(bispectral, std::declval<std::string&>())
    } -> std::same_as<std::optional<ChannelMatrix<R::kCapacity>>>;
};

}  // namespace prisme
