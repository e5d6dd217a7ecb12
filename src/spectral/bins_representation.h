#pragma once
// full:STEP: the full spectrum at fixed wavelengths lo, lo+STEP, ..., hi (each channel stands
// for the bin of width STEP around it). A STEP that does not divide hi - lo is narrowed to
// the widest spacing that does and is not wider (full:20 on 360-830 nm: 25 samples 19.58 nm
// apart), so the range always ends at hi: stopping short of it (full:100 at 760 nm) cut off
// the red end of every colour. XYZ is the trapezoid rule over the channels, so at
// STEP = 5 nm on 360-830 nm it is exactly the sum over the CIE tables. The range reaches
// down to 300 nm when a scene has UV light: the observer is zero there, but UV light can
// excite fluorescence, and this is the one representation that can carry it.
#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "spectral/cie.h"
#include "spectral/representation.h"

namespace prisme {

// Samples from lo to hi inclusive, at most `step` apart.
int binCount(double step, double lo, double hi);

// The curve's knots when some lie closer together than `step` inside [lo, hi]: a line
// spectrum (a black light's mercury lines, a laser) that sampling at the bin centres would
// miss or overweight.
std::optional<std::vector<double>> knotsFinerThan(const SpectralCurve& curve, double step,
                                                  double lo, double hi);
// Mean of a piecewise-linear curve over [a, b].
double binAverage(const SpectralCurve& curve, const std::vector<double>& knots, double a, double b);

template <int N>
class BinsRepresentation {
 public:
  static constexpr int kCapacity = N;
  static constexpr bool kFixedWavelengths = true;
  using Spectrum = SampledSpectrum<N>;

  BinsRepresentation(double step, double lo = kLambdaMin, double hi = kLambdaMax)
      : requestedStep_(step),
        lo_(lo),
        count_(binCount(step, lo, hi)),
        step_(count_ > 1 ? (hi - lo) / (count_ - 1) : step) {
    if (count_ > N) throw std::logic_error("BinsRepresentation capacity too small");
    const Observer& obs = cie1931();
    for (int i = 0; i < count_; ++i) {
      double nm = lo + step_ * i;
      double w = (i == 0 || i == count_ - 1) ? 0.5 * step_ : step_;
      Vec3d cmf = obs.eval(nm) * (w / obs.yIntegral);
      wx_[i] = static_cast<float>(cmf.x);
      wy_[i] = static_cast<float>(cmf.y);
      wz_[i] = static_cast<float>(cmf.z);
    }
  }

  std::string name() const {
    std::ostringstream s;
    s << "full:" << requestedStep_;
    if (lo_ < kLambdaMin) s << "(" << lo_ << "-" << lo_ + step_ * (count_ - 1) << "nm)";
    return s.str();
  }
  int channelCount() const { return count_; }
  // The spacing of the samples: STEP, or the narrower one that divides the range.
  double step() const { return step_; }
  double lowest() const { return lo_; }

  // The lanes past count_ pad the spectrum to a multiple of four for the vector loops. They
  // carry the last bin's wavelength and values, so every lane holds a valid parameter (a
  // zero index of refraction there made the Fresnel term 0/0 at normal incidence); their
  // XYZ weights are zero, so they never reach the image.
  Wavelengths<N> sampleWavelengths(float) const {
    Wavelengths<N> wl;
    wl.count = count_;
    for (int i = 0; i < N; ++i) {
      wl.nm[i] = static_cast<float>(lo_ + step_ * std::min(i, count_ - 1));
      wl.weight[i] = i < count_ ? 1.0f : 0.0f;
    }
    return wl;
  }

  // A bin stands for STEP nm: tables as fine as the bins (the CIE's 5 nm at full:5) are read
  // at the bin centres, which keeps full:5 exact to the CIE sums; finer ones (line spectra)
  // are averaged over each bin, so a 2 nm mercury line keeps its energy at full:10.
  Spectrum project(const SpectralCurve& curve, CurveRole, const Wavelengths<N>& wl) const {
    Spectrum out;
    const double hi = lo_ + step_ * (count_ - 1);
    if (auto knots = knotsFinerThan(curve, step_, lo_, hi)) {
      for (int i = 0; i < count_; ++i) {
        double a = std::max(lo_, wl.nm[i] - 0.5 * step_), b = std::min(hi, wl.nm[i] + 0.5 * step_);
        out[i] = static_cast<float>(binAverage(curve, *knots, a, b));
      }
    } else {
      for (int i = 0; i < count_; ++i) out[i] = static_cast<float>(curve.eval(wl.nm[i]));
    }
    for (int i = count_; i < N; ++i) out[i] = out[count_ - 1];
    return out;
  }

  // Float dot products over the whole capacity (padding weights are 0), which vectorise;
  // 96 terms in float keep a relative error near 1e-6, far below any test tolerance.
  Vec3d toXyz(const Spectrum& s, const Wavelengths<N>&) const {
    static_assert(N % 4 == 0, "four partial sums per channel");
    float x[4] = {}, y[4] = {}, z[4] = {};
    for (int i = 0; i < N; i += 4)
      for (int k = 0; k < 4; ++k) {
        x[k] += wx_[i + k] * s[i + k];
        y[k] += wy_[i + k] * s[i + k];
        z[k] += wz_[i + k] * s[i + k];
      }
    return Vec3d((x[0] + x[1]) + (x[2] + x[3]), (y[0] + y[1]) + (y[2] + y[3]),
                 (z[0] + z[1]) + (z[2] + z[3]));
  }

  // A dispersive path continues in one bin chosen uniformly (scaled by the bin count):
  // unbiased, and every bin refracts with its own index.
  float terminateSecondary(Wavelengths<N>& wl, float u) const {
    return keepOneChannelUniformly(wl, u);
  }

  std::optional<ChannelMatrix<N>> projectReradiation(const BispectralFunction& f,
                                                     std::string&) const {
    ChannelMatrix<N> m;
    for (int i = 0; i < count_; ++i)
      for (int j = 0; j < count_; ++j)
        // Off-diagonal entries are densities per nm of excitation: a bin integrates STEP nm.
        m.rows[i][j] =
            static_cast<float>(f.eval(lo_ + step_ * i, lo_ + step_ * j) * (i == j ? 1.0 : step_));
    return m;
  }

 private:
  double requestedStep_, lo_;
  int count_;
  double step_;
  std::array<float, N> wx_{}, wy_{}, wz_{};  // CMF times trapezoid weight, per channel
};

}  // namespace prisme
