#pragma once
// Splitting the error of a render against a reference into noise and bias, so that a
// representation that is merely noisy (hero at low spp) is not mistaken for one that is
// wrong (rgb under illuminant A), and vice versa.
//
// Estimator. Every image is the spp-weighted mean of two independent halves A and B
// (disjoint seeds, nA and nB samples per pixel): T = (nA A + nB B) / (nA + nB). With
// t = E[T], e = T - t, reference R = r + f (e, f zero-mean, independent), the split works
// in the local metric of CIEDE2000 at each reference pixel: the quadratic form G_p with
// dE2000(R_p, R_p + d)^2 = d' G_p d + O(|d|^3), d an XYZ difference (computed by finite
// differences of dE2000 itself). In that metric squared errors of independent parts add
// exactly, for noise of any size, because T is linear in the halves:
//   E[(T-R)' G (T-R)] = (t-r)' G (t-r) + E[e' G e] + E[f' G f]    (bias^2 + noise^2 + ref^2)
//   E[(A-B)' G (A-B)] = E[e' G e] (nA + nB)^2 / (nA nB)            (4 E[e' G e] if nA = nB)
// so per pixel d_p = (T-R)'G(T-R) - c (A-B)'G(A-B) - c_R (RA-RB)'G(RA-RB), with
// c = nA nB / (nA + nB)^2, has expectation bias_p^2, and
//   bias_rms^2 = mean_p d_p,   standard error  se = sd_p(d_p) / sqrt(P)
// (pixels are independent renders; sd_p also contains the spread of bias_p^2 over the
// image, so se errs on the large side). The estimate is a number only where it is resolved:
// bias_rms^2 > kResolvedSigmas * se. Below that the noise hides any bias of that size and
// the figure is "not resolved"; biasRmsUpper = sqrt(max(0, bias_rms^2) + kResolvedSigmas se)
// bounds it.
//
// Where it holds. The expectations above are exact in the linearised metric; they are in
// dE2000 units as long as the bias itself is small enough for G_p to hold over it (dE2000
// of a few units; for larger biases the figure is the linearised one and it orders
// representations correctly). The earlier form, rms dE2000(T,R)^2 - rms dE2000(A,B)^2/4,
// used dE2000 itself on the noisy halves; dE2000 is not a norm over large differences
// (its chroma and hue weights depend on the pair), so with large noise the half difference
// under-measured the noise and the remainder appeared as bias: hero:4 at 8 spp on the
// test colour chart showed "bias rms 5.48" though hero is unbiased.
#include <array>
#include <optional>

#include "analysis/delta_e.h"

namespace prisme::analysis {

inline constexpr double kResolvedSigmas = 3.0;

// Two independent renders; sppA, sppB their sample counts (only the ratio matters).
struct HalfPair {
  XyzImage a, b;
  double sppA = 1.0, sppB = 1.0;
  XyzImage mean() const { return blend(a, sppA / (sppA + sppB), b, sppB / (sppA + sppB)); }
  // Var(mean) / E|A - B|^2 for independent halves: 1/4 for equal halves.
  double noiseFactor() const { return sppA * sppB / ((sppA + sppB) * (sppA + sppB)); }
};

// Symmetric 3x3 quadratic form (xx, yy, zz, xy, xz, yz) in XYZ.
using Metric = std::array<double, 6>;
double quadraticForm(const Metric& g, const Vec3d& d);
// The local CIEDE2000 metric at xyz (Lab relative to whiteXyz).
Metric localDeltaE2000Metric(const Vec3d& xyz, const Vec3d& whiteXyz);

// What the split needs of the reference: its mean image, the metric at every pixel and,
// when it was rendered as two halves, its own per-pixel noise^2 in that metric.
struct SplitReference {
  XyzImage image;
  Vec3d white{1.0};
  std::vector<Metric> metric;
  std::vector<double> noiseSquared;  // empty when unknown (a reference EXR): taken as 0
  double noiseRms() const;
};

SplitReference makeSplitReference(const XyzImage& mean, const Vec3d& whiteXyz,
                                  const HalfPair* halves = nullptr);

// Noise RMS (in the linearised dE2000 metric at the pair's mean) of the mean of the pair.
double pairNoiseRms(const HalfPair& pair, const Vec3d& whiteXyz);

struct ErrorSplit {
  ErrorStats total;                // dE2000 of the mean image against the reference
  double linearRms = 0.0;          // rms of the same difference in the linearised metric
  double noiseRms = 0.0;           // of the test image
  double referenceNoiseRms = 0.0;  // 0 when the reference has no halves (an EXR file)
  double biasSquared = 0.0;        // the estimate of bias_rms^2 (may be negative)
  double biasSquaredStdErr = 0.0;  // its standard error
  bool biasResolved = false;       // biasSquared > kResolvedSigmas * stdErr, or no noise
  double biasRms = 0.0;            // sqrt(max(0, biasSquared)); report only if resolved
  double biasRmsUpper = 0.0;       // sqrt(max(0, biasSquared) + kResolvedSigmas * stdErr)
};

// The error of test (given as halves) against the reference. Fills `map` if given.
ErrorSplit splitError(const HalfPair& test, const SplitReference& reference,
                      DeltaEMap* map = nullptr);

}  // namespace prisme::analysis
