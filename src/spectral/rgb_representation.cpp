#include "spectral/rgb_representation.h"

#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_library.h"

namespace prisme {

Wavelengths<3> RgbRepresentation::sampleWavelengths(float) const {
  Wavelengths<3> wl;
  wl.nm = kNominalNm;
  wl.weight = {1.0f, 1.0f, 1.0f};
  return wl;
}

RgbRepresentation::Spectrum RgbRepresentation::project(const SpectralCurve& curve, CurveRole role,
                                                       const Wavelengths<3>& wl) const {
  Spectrum out;
  if (role == CurveRole::Unbounded) {
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(curve.eval(wl.nm[i]));
    return out;
  }
  Vec3d rgb;
  if (auto source = curve.sourceRgb()) {
    rgb = *source;
  } else {
    Vec3d xyz = role == CurveRole::Reflectance ? reflectanceToXyz(curve, *namedSpectrum("d65"))
                                               : spectrumToXyz(curve);
    rgb = color::xyzToLinearSrgb() * xyz;
  }
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(rgb[i]);
  return out;
}

Vec3d RgbRepresentation::toXyz(const Spectrum& s, const Wavelengths<3>&) const {
  return color::linearSrgbToXyz() * Vec3d(s[0], s[1], s[2]);
}

std::optional<ChannelMatrix<3>> RgbRepresentation::projectReradiation(const BispectralFunction&,
                                                                      std::string& why) const {
  why =
      "rgb cannot carry fluorescence: its channels are colours, not wavelengths, so light absorbed "
      "in the UV or at one wavelength cannot be re-emitted at a longer one";
  return std::nullopt;
}

}  // namespace prisme
