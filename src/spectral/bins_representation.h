#pragma once
// full:STEP: the full spectrum at fixed wavelengths lo, lo+STEP, ... (each channel stands
// for the bin of width STEP around it). XYZ is the trapezoid rule over the channels, so at
// STEP = 5 nm on 360-830 nm it is exactly the sum over the CIE tables. The range reaches
// down to 300 nm when a scene has UV light: the observer is zero there, but UV light can
// excite fluorescence, and this is the one representation that can carry it.
#include <sstream>
#include <stdexcept>

#include "spectral/cie.h"
#include "spectral/representation.h"

namespace prisme {

int binCount(double step, double lo, double hi);

template <int N>
class BinsRepresentation {
 public:
  static constexpr int kCapacity = N;
  static constexpr bool kFixedWavelengths = true;
  using Spectrum = SampledSpectrum<N>;

  BinsRepresentation(double step, double lo = kLambdaMin, double hi = kLambdaMax)
      : step_(step), lo_(lo), count_(binCount(step, lo, hi)) {
    if (count_ > N) throw std::logic_error("BinsRepresentation capacity too small");
    const Observer& obs = cie1931();
    for (int i = 0; i < count_; ++i) {
      double nm = lo + step * i;
      double w = (i == 0 || i == count_ - 1) ? 0.5 * step : step;
      cmfWeight_[i] = obs.eval(nm) * (w / obs.yIntegral);
    }
  }

  std::string name() const {
    std::ostringstream s;
    s << "full:" << step_;
    if (lo_ < kLambdaMin) s << "(" << lo_ << "-" << lo_ + step_ * (count_ - 1) << "nm)";
    return s.str();
  }
  int channelCount() const { return count_; }
  double step() const { return step_; }
  double lowest() const { return lo_; }

  Wavelengths<N> sampleWavelengths(float) const {
    Wavelengths<N> wl;
    wl.count = count_;
    for (int i = 0; i < count_; ++i) {
      wl.nm[i] = static_cast<float>(lo_ + step_ * i);
      wl.weight[i] = 1.0f;
    }
    return wl;
  }

  Spectrum project(const SpectralCurve& curve, CurveRole, const Wavelengths<N>& wl) const {
    Spectrum out;
    for (int i = 0; i < count_; ++i) out[i] = static_cast<float>(curve.eval(wl.nm[i]));
    return out;
  }

  Vec3d toXyz(const Spectrum& s, const Wavelengths<N>&) const {
    Vec3d xyz(0.0);
    for (int i = 0; i < count_; ++i) xyz += cmfWeight_[i] * static_cast<double>(s[i]);
    return xyz;
  }

  // Deterministic bins keep every wavelength: a dispersive path is followed along one
  // direction for all bins, which is the documented approximation of full:STEP.
  void terminateSecondary(Wavelengths<N>& wl) const { wl.secondaryTerminated = true; }

  std::optional<ChannelMatrix<N>> projectReradiation(const BispectralFunction& f,
                                                     std::string&) const {
    ChannelMatrix<N> m;
    for (int i = 0; i < count_; ++i)
      for (int j = 0; j < count_; ++j)
        // Off-diagonal entries are densities per nm of excitation: a bin integrates STEP nm.
        m.rows[i][j] = static_cast<float>(
            f.eval(lo_ + step_ * i, lo_ + step_ * j) * (i == j ? 1.0 : step_));
    return m;
  }

 private:
  double step_, lo_;
  int count_;
  std::array<Vec3d, N> cmfWeight_{};
};

}  // namespace prisme
