#include "analysis/metamer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "spectral/cie.h"

namespace prisme::analysis {
namespace {

constexpr double kStep = 5.0;

std::vector<double> grid() {
  std::vector<double> nm;
  for (double l = kLambdaMin; l <= kLambdaMax + 1e-9; l += kStep) nm.push_back(l);
  return nm;
}

// Rows: how each table node contributes to X, Y, Z of (table * illuminant) under the two
// integration rules (6 rows in all).
std::vector<std::vector<double>> constraintRows(const SpectralCurve& illuminant,
                                                const std::vector<double>& nm) {
  const Observer& obs = cie1931();
  const size_t n = nm.size();
  std::vector<std::vector<double>> rows(6, std::vector<double>(n, 0.0));
  for (size_t i = 0; i < n; ++i) {
    double w = (i == 0 || i + 1 == n) ? 0.5 : 1.0;
    Vec3d s = obs.eval(nm[i]) * (w * illuminant.eval(nm[i]));
    for (int k = 0; k < 3; ++k) rows[k][i] = s[k];
  }
  // 1 nm trapezoid: node i's hat function is 1 at nm[i], 0 at its neighbours.
  for (double l = kLambdaMin; l <= kLambdaMax + 1e-9; l += 1.0) {
    double w = (l == kLambdaMin || l >= kLambdaMax - 1e-9) ? 0.5 : 1.0;
    Vec3d s = obs.eval(l) * (w * illuminant.eval(l));
    size_t i = std::min(n - 2, static_cast<size_t>((l - kLambdaMin) / kStep));
    double t = (l - nm[i]) / kStep;
    for (int k = 0; k < 3; ++k) {
      rows[3 + k][i] += (1.0 - t) * s[k];
      rows[3 + k][i + 1] += t * s[k];
    }
  }
  return rows;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Removes from v its components along the rows (orthonormalised by modified Gram-Schmidt;
// the two rules' rows are nearly parallel, so this is done in that stable form).
void projectOut(std::vector<std::vector<double>> rows, std::vector<double>& v) {
  std::vector<std::vector<double>> basis;
  for (auto& r : rows) {
    for (const auto& q : basis) {
      double d = dot(r, q);
      for (size_t i = 0; i < r.size(); ++i) r[i] -= d * q[i];
    }
    double norm = std::sqrt(dot(r, r));
    if (norm < 1e-12) continue;
    for (double& x : r) x /= norm;
    basis.push_back(r);
  }
  // Twice: one pass leaves rounding-level residues along the nearly parallel directions.
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& q : basis) {
      double d = dot(v, q);
      for (size_t i = 0; i < v.size(); ++i) v[i] -= d * q[i];
    }
}

}  // namespace

std::vector<double> MetamericPair::plus() const {
  std::vector<double> r(nm.size());
  for (size_t i = 0; i < r.size(); ++i) r[i] = base[i] + amplitude * black[i];
  return r;
}

std::vector<double> MetamericPair::minus() const {
  std::vector<double> r(nm.size());
  for (size_t i = 0; i < r.size(); ++i) r[i] = base[i] - amplitude * black[i];
  return r;
}

MetamericPair makeMetamericPair(const SpectralCurve& illuminant, const MetamerDesign& d) {
  MetamericPair p;
  p.nm = grid();
  p.base.assign(p.nm.size(), d.baseReflectance);
  p.amplitude = d.amplitude;
  p.black.resize(p.nm.size());
  for (size_t i = 0; i < p.nm.size(); ++i) {
    double l = p.nm[i];
    // Raised-cosine window over 400-700 nm: the black lives where the eye is sensitive.
    double window = l < 400.0 || l > 700.0
                        ? 0.0
                        : std::pow(std::sin(std::numbers::pi * (l - 400.0) / 300.0), 2);
    p.black[i] = window * std::sin(2.0 * std::numbers::pi * (l - 400.0) / d.periodNm + d.phase);
  }
  projectOut(constraintRows(illuminant, p.nm), p.black);
  double peak = 0.0;
  for (double v : p.black) peak = std::max(peak, std::abs(v));
  if (peak > 0.0)
    for (double& v : p.black) v /= peak;
  return p;
}

std::string spectrumFileText(const std::vector<double>& nm, const std::vector<double>& values,
                             const std::vector<std::string>& comments) {
  std::string s;
  for (const std::string& c : comments) s += "# " + c + "\n";
  char buf[64];
  for (size_t i = 0; i < nm.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%g %.6f\n", nm[i], values[i]);
    s += buf;
  }
  return s;
}

}  // namespace prisme::analysis
