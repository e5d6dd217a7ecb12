#pragma once
// Splitting the error of a render against a reference into noise and bias, so that a
// representation that is merely noisy (hero at low spp) is not mistaken for one that is
// wrong (rgb under illuminant A), and vice versa.
//
// Estimator. Every image is the average of two independent halves A and B (disjoint seeds,
// equal sample counts). Near the reference, dE2000 behaves like a Euclidean norm of a local
// linear map J of the XYZ difference, so with test T = t + e and reference R = r + f
// (e, f zero-mean, independent):
//   E[dE(T, R)^2] = |J(t - r)|^2 + E|Je|^2 + E|Jf|^2       (bias^2 + noise^2 + ref noise^2)
// and, as e = (eA + eB)/2 with eA, eB independent and alike, E|Je|^2 = E|J(eA - eB)|^2 / 4:
//   noise^2 = dE(A, B)^2 / 4.
// (dE(A, B)/sqrt 2 is the noise of one half; the mean of both halves has half its variance.)
// Averaged over pixels:
//   bias_rms = sqrt(max(0, mean dE(T,R)^2 - mean dE(A,B)^2/4 - mean dE(RA,RB)^2/4)).
// One pair per pixel makes the per-pixel noise estimate itself noisy, hence only
// image-wide RMS figures are reported. The split assumes small differences (dE of a few
// units); for large ones it still orders representations correctly but is approximate.
#include <optional>

#include "analysis/delta_e.h"

namespace prisme::analysis {

// Two independent renders with the same sample count.
struct HalfPair {
  XyzImage a, b;
  XyzImage mean() const { return blend(a, 0.5, b, 0.5); }
};

// Noise RMS (in dE2000) of the mean of the pair: sqrt(mean dE(A,B)^2) / 2.
double pairNoiseRms(const HalfPair& pair, const Vec3d& whiteXyz);

struct ErrorSplit {
  ErrorStats total;                // dE2000 of the mean image against the reference
  double noiseRms = 0.0;           // of the test image
  double referenceNoiseRms = 0.0;  // 0 when the reference has no halves (an EXR file)
  double biasRms = 0.0;
};

// The error of test (given as halves) against the reference mean image; referenceNoiseRms
// as returned by pairNoiseRms for the reference (0 if unknown). Fills `map` if given.
ErrorSplit splitError(const HalfPair& test, const XyzImage& reference, double referenceNoiseRms,
                      const Vec3d& whiteXyz, DeltaEMap* map = nullptr);

}  // namespace prisme::analysis
