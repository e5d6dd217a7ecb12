#pragma once
// The CIE standard observers as tables, and the reference integrals everything else is
// tested against. XYZ here is radiometric: Y = ∫ S ȳ dλ / ∫ ȳ dλ, so a constant
// spectrum of 1 has Y = 1 (the convention pbrt-v4 uses for radiance).
#include <vector>

#include "core/math.h"
#include "spectral/spectral_curve.h"

namespace prisme {

struct Observer {
  std::vector<double> nm;  // 360..830 every 5 nm
  std::vector<double> x, y, z;
  double yIntegral = 0.0;  // trapezoid rule on the table grid, nm

  Vec3d eval(double lambda) const;  // linear interpolation, 0 outside the table
};

const Observer& cie1931();
const Observer& cie1964();

// ∫ S cmf dλ / ∫ ȳ dλ by the trapezoid rule on a `step` nm grid over 360-830 nm.
Vec3d spectrumToXyz(const SpectralCurve& s, const Observer& obs = cie1931(), double step = 1.0);

// Colourimetric XYZ of a reflectance under an illuminant, normalised so that the perfect
// white reflector has Y = 1 (CIE 015 convention).
Vec3d reflectanceToXyz(const SpectralCurve& reflectance, const SpectralCurve& illuminant,
                       const Observer& obs = cie1931(), double step = 1.0);

}  // namespace prisme
