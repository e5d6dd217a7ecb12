// Chi-square test of samplers; see chi_square.h.
#include "materials/testing/chi_square.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <vector>

namespace prisme::stats {
namespace {

// One level of adaptive Simpson on [a, b] with the midpoint and ends already evaluated.
// minDepth forces subdivision first, so a lobe narrower than the bin cannot slip between
// the three initial points.
template <class F>
double simpson(const F& f, double a, double b, double fa, double fm, double fb, double whole,
               double eps, int depth, int minDepth) {
  double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  double flm = f(lm), frm = f(rm);
  double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  double delta = left + right - whole;
  if (minDepth <= 0 && (depth <= 0 || std::abs(delta) <= 15.0 * eps))
    return left + right + delta / 15.0;
  return simpson(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1, minDepth - 1) +
         simpson(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1, minDepth - 1);
}

template <class F>
double integrate(const F& f, double a, double b, double eps, int maxDepth, int minDepth) {
  double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
  double whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
  return simpson(f, a, b, fa, fm, fb, whole, eps, maxDepth, minDepth);
}

Vec3 direction(double theta, double phi) {
  double s = std::sin(theta);
  return Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(std::cos(theta)));
}

// ∫∫ pdf(θ, φ) sin θ dφ dθ over one bin, to absolute accuracy ~eps.
double binIntegral(const DirectionPdf& pdf, double t0, double t1, double p0, double p1,
                   double eps) {
  auto inner = [&](double theta) {
    double s = std::sin(theta);
    auto g = [&](double phi) { return pdf(direction(theta, phi)) * s; };
    return integrate(g, p0, p1, eps / (t1 - t0), 8, 2);
  };
  return integrate(inner, t0, t1, eps, 8, 2);
}

struct Bin {
  int index;
  double observed, expected;
};

}  // namespace

double sidakSignificance(double alpha, int testCount) {
  return 1.0 - std::pow(1.0 - alpha, 1.0 / std::max(testCount, 1));
}

double regularizedGammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  double logPrefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    // P(a, x) = e^{-x} x^a / Γ(a) Σ x^n / (a (a+1) … (a+n)); converges fast for x < a + 1.
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return std::max(0.0, 1.0 - sum * std::exp(logPrefix));
  }
  // Q(a, x) = e^{-x} x^a / Γ(a) · 1/(x+1-a- 1·(1-a)/(x+3-a- 2·(2-a)/(x+5-a- …))), modified Lentz.
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return std::exp(logPrefix) * h;
}

double chiSquareSurvival(double x, double dof) {
  return regularizedGammaQ(0.5 * dof, 0.5 * x);
}

ChiSquareResult chiSquareTest(const DirectionSampler& sample, const DirectionPdf& pdf,
                              const ChiSquareOptions& o) {
  const int nt = o.thetaBins, np = o.phiBins, nBins = nt * np;
  const double dTheta = kPi / nt, dPhi = 2.0 * kPi / np, total = double(o.samples);
  ChiSquareResult r;
  r.threshold = sidakSignificance(o.significance, o.testCount);
  std::ostringstream msg;

  std::vector<double> observed(nBins, 0.0), expected(nBins, 0.0);
  Rng rng(o.seed, 0x9e3779b97f4a7c15ULL);
  for (int64_t i = 0; i < o.samples; ++i) {
    std::optional<Vec3> w = sample(rng);
    if (!w) continue;
    float len = glm::length(*w);
    if (!isFinite(*w) || std::abs(len - 1.0f) > 1e-3f) {
      msg << "sample " << i << " is not a unit direction: (" << w->x << ", " << w->y << ", " << w->z
          << ")";
      r.message = msg.str();
      return r;
    }
    double theta = std::acos(std::clamp(double(w->z) / len, -1.0, 1.0));
    double phi = std::atan2(double(w->y), double(w->x));
    if (phi < 0.0) phi += 2.0 * kPi;
    int ti = std::min(int(theta / dTheta), nt - 1), pi = std::min(int(phi / dPhi), np - 1);
    observed[ti * np + pi] += 1.0;
    ++r.validSamples;
  }

  for (int ti = 0; ti < nt; ++ti)
    for (int pi = 0; pi < np; ++pi) {
      double t0 = ti * dTheta, p0 = pi * dPhi;
      // A coarse estimate sets the accuracy the bin needs: integration error well below the
      // Poisson noise √expected of its count.
      double coarse = pdf(direction(t0 + 0.5 * dTheta, p0 + 0.5 * dPhi)) *
                      std::sin(t0 + 0.5 * dTheta) * dTheta * dPhi * total;
      double eps = 0.01 * std::sqrt(std::max(coarse, 1.0)) / total;
      double e = binIntegral(pdf, t0, t0 + dTheta, p0, p0 + dPhi, eps);
      expected[ti * np + pi] = std::max(e, 0.0) * total;
      r.pdfIntegral += std::max(e, 0.0);
    }

  std::vector<Bin> bins(nBins);
  for (int i = 0; i < nBins; ++i) bins[i] = {i, observed[i], expected[i]};
  std::sort(bins.begin(), bins.end(),
            [](const Bin& a, const Bin& b) { return a.expected < b.expected; });
  double pooledObs = 0.0, pooledExp = 0.0, chi2 = 0.0;
  int cells = 0;
  for (const Bin& b : bins) {
    if (b.expected == 0.0) {
      // pbrt-v4 tolerates a 1e-5 fraction here: directions rounded onto a bin edge.
      if (b.observed > total * 1e-5) {
        msg << b.observed << " samples in bin (θ " << b.index / np << ", φ " << b.index % np
            << ") where the pdf integrates to 0";
        r.message = msg.str();
        return r;
      }
      continue;
    }
    if (b.expected < o.minExpected || (pooledExp > 0.0 && pooledExp < o.minExpected)) {
      pooledObs += b.observed;
      pooledExp += b.expected;
      continue;
    }
    chi2 += sqr(b.observed - b.expected) / b.expected;
    ++cells;
  }
  if (pooledExp > 0.0) {
    chi2 += sqr(pooledObs - pooledExp) / pooledExp;
    ++cells;
  }
  r.statistic = chi2;
  r.dof = cells - 1;
  r.pValue = r.dof > 0 ? chiSquareSurvival(chi2, r.dof) : 1.0;
  r.passed = r.pValue >= r.threshold;

  msg << "chi2 = " << chi2 << ", dof = " << r.dof << ", p = " << r.pValue << " (threshold "
      << r.threshold << "), pdf integral " << r.pdfIntegral << ", " << r.validSamples << "/"
      << o.samples << " samples valid";
  if (!r.passed) {
    // The bins that contribute most, so a failure says where sampling and pdf disagree.
    std::vector<int> order(nBins);
    std::iota(order.begin(), order.end(), 0);
    auto contribution = [&](int i) {
      return expected[i] > 0.0 ? sqr(observed[i] - expected[i]) / expected[i] : 0.0;
    };
    std::partial_sort(order.begin(), order.begin() + std::min(nBins, 6), order.end(),
                      [&](int a, int b) { return contribution(a) > contribution(b); });
    msg << "\nworst bins (θ°, φ°: observed vs expected):";
    for (int k = 0; k < std::min(nBins, 6); ++k) {
      int i = order[k];
      msg << "\n  " << (i / np + 0.5) * 180.0 / nt << ", " << (i % np + 0.5) * 360.0 / np << ": "
          << observed[i] << " vs " << expected[i];
    }
  }
  r.message = msg.str();
  return r;
}

}  // namespace prisme::stats
