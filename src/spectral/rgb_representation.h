#pragma once
// rgb: three linear Rec.709 channels with a D65 white, the way most renderers work.
// Spectral inputs are projected once: reflectances by their colour under D65 (so the
// perfect white reflector is (1,1,1)), emitters by their XYZ. Wavelength-dependent
// quantities (an index of refraction) are read at one nominal wavelength per channel,
// which approximates dispersion by three rays at most.
#include "spectral/representation.h"

namespace prisme {

class RgbRepresentation {
 public:
  static constexpr int kCapacity = 3;
  static constexpr bool kFixedWavelengths = true;
  using Spectrum = SampledSpectrum<3>;
  // Dominant wavelengths of the Rec.709 primaries (CIE 1931 2°, D65 white).
  static constexpr std::array<float, 3> kNominalNm = {611.4f, 549.1f, 464.3f};

  std::string name() const { return "rgb"; }
  int channelCount() const { return 3; }
  Wavelengths<3> sampleWavelengths(float) const;
  Spectrum project(const SpectralCurve& curve, CurveRole role, const Wavelengths<3>& wl) const;
  Vec3d toXyz(const Spectrum& s, const Wavelengths<3>& wl) const;
  float terminateSecondary(Wavelengths<3>& wl, float u) const {
    return keepOneChannelUniformly(wl, u);
  }
  std::optional<ChannelMatrix<3>> projectReradiation(const BispectralFunction&,
                                                     std::string& why) const;
};

}  // namespace prisme
