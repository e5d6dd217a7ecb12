#include "spectral/meyer_representation.h"

namespace prisme {

Wavelengths<4> MeyerRepresentation::sampleWavelengths(float) const {
  Wavelengths<4> wl;
  wl.nm = kNm;
  wl.weight = {1.0f, 1.0f, 1.0f, 1.0f};
  return wl;
}

MeyerRepresentation::Spectrum MeyerRepresentation::project(const SpectralCurve& curve, CurveRole,
                                                           const Wavelengths<4>& wl) const {
  Spectrum out;
  for (int i = 0; i < 4; ++i) out[i] = static_cast<float>(curve.eval(wl.nm[i]));
  return out;
}

Vec3d MeyerRepresentation::toXyz(const Spectrum& s, const Wavelengths<4>&) const {
  const auto& w = meyerWeights().toXyz;
  Vec3d xyz(0.0);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) xyz[r] += w[r][k] * s[k];
  return xyz;
}

std::optional<ChannelMatrix<4>> MeyerRepresentation::projectReradiation(const BispectralFunction&,
                                                                        std::string& why) const {
  why =
      "meyer cannot carry fluorescence: its four samples lie between 456 and 632 nm, so UV "
      "excitation is never sampled and emission between the samples is lost";
  return std::nullopt;
}

}  // namespace prisme
