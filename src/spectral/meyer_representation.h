#pragma once
// meyer: Meyer's four-sample representation (G. W. Meyer, "Wavelength selection for
// synthetic image generation", CVGIP 41:57-79, 1988). A colour signal is point-sampled
// at four wavelengths chosen by Gaussian quadrature against the opponent (A, C1, C2)
// fundamentals; the samples map linearly to AC1C2 and hence to XYZ.
//
// prisme keeps Meyer's published wavelengths but derives the samples -> XYZ weights
// itself (meyer_weights.cpp): a least-squares fit, over the colour signals of the CIE test
// colour samples under E, D65, D50 and A, of the four point samples to the CIE 1931 values
// (the 5 nm summation), constrained so that the perfect white under D65 maps exactly onto
// the D65 white (meyer_weights.cpp compares the alternatives). README and
// tests/spectral/meyer_test.cpp document the error, on and off the training spectra.
#include "spectral/representation.h"

namespace prisme {

struct MeyerWeights {
  std::array<double, 4> nm;
  std::array<std::array<double, 4>, 3> toXyz;    // rows X, Y, Z (radiometric XYZ)
  std::array<std::array<double, 4>, 3> toAc1c2;  // Meyer's opponent space
  double rmsTrainingError;  // RMS of the XYZ error / Y over the training signals
};

// What the least-squares fit holds exact besides fitting the training signals.
enum class MeyerFit {
  FlatToEqualEnergy,  // a flat spectrum maps onto the equal-energy white
  D65WhiteExact,      // the perfect white under D65 maps onto the D65 white
  Unconstrained,      // least squares only
};
// The fit prisme uses (meyer_weights.cpp says why).
extern const MeyerFit kMeyerFit;

// Derived from the CIE tables with the given constraint (for comparisons and tests).
MeyerWeights deriveMeyerWeights(MeyerFit fit);
// Derived once with kMeyerFit (first use), then cached.
const MeyerWeights& meyerWeights();

class MeyerRepresentation {
 public:
  static constexpr int kCapacity = 4;
  static constexpr bool kFixedWavelengths = true;
  using Spectrum = SampledSpectrum<4>;
  static constexpr std::array<float, 4> kNm = {456.4f, 490.9f, 557.7f, 631.4f};

  std::string name() const { return "meyer"; }
  int channelCount() const { return 4; }
  Wavelengths<4> sampleWavelengths(float) const;
  Spectrum project(const SpectralCurve& curve, CurveRole role, const Wavelengths<4>& wl) const;
  Vec3d toXyz(const Spectrum& s, const Wavelengths<4>& wl) const;
  float terminateSecondary(Wavelengths<4>& wl, float u) const {
    return keepOneChannelUniformly(wl, u);
  }
  std::optional<ChannelMatrix<4>> projectReradiation(const BispectralFunction&,
                                                     std::string& why) const;
};

}  // namespace prisme
