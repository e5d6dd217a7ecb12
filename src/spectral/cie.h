#pragma once
// The CIE standard observers as tables, and the reference integrals everything else is
// tested against. XYZ here is radiometric: Y = ∫ S ȳ dλ / ∫ ȳ dλ, so a constant
// spectrum of 1 has Y = 1 (the convention pbrt-v4 uses for radiance).
#include <algorithm>
#include <vector>

#include "core/math.h"
#include "spectral/spectral_curve.h"

namespace prisme {

struct Observer {
  std::vector<double> nm;  // 360..830 every 5 nm
  std::vector<double> x, y, z;
  double yIntegral = 0.0;  // trapezoid rule on the table grid, nm

  // Linear interpolation, 0 outside the table. Inline: hero's toXyz calls it per channel
  // for every sample.
  Vec3d eval(double lambda) const {
    if (lambda < nm.front() || lambda > nm.back()) return Vec3d(0.0);
    double f = (lambda - nm.front()) / (nm[1] - nm[0]);
    size_t i = std::min(static_cast<size_t>(f), nm.size() - 2);
    double t = f - static_cast<double>(i);
    return Vec3d(x[i] + t * (x[i + 1] - x[i]), y[i] + t * (y[i + 1] - y[i]),
                 z[i] + t * (z[i + 1] - z[i]));
  }
};

const Observer& cie1931();
const Observer& cie1964();

// ∫ S cmf dλ / ∫ ȳ dλ by the trapezoid rule on a `step` nm grid over 360-830 nm, refined by
// the knots of a tabulated S (so that narrow emission lines keep their area).
Vec3d spectrumToXyz(const SpectralCurve& s, const Observer& obs = cie1931(), double step = 1.0);

// Colourimetric XYZ of a reflectance under an illuminant, normalised so that the perfect
// white reflector has Y = 1 (CIE 015 convention).
Vec3d reflectanceToXyz(const SpectralCurve& reflectance, const SpectralCurve& illuminant,
                       const Observer& obs = cie1931(), double step = 1.0);

}  // namespace prisme
