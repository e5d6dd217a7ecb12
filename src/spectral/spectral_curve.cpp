#include "spectral/spectral_curve.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace prisme {

std::string ConstantCurve::describe() const {
  std::ostringstream s;
  s << "constant(" << value_ << ")";
  return s.str();
}

PiecewiseLinearCurve::PiecewiseLinearCurve(std::vector<double> nm, std::vector<double> values,
                                           std::string name)
    : nm_(std::move(nm)), values_(std::move(values)), name_(std::move(name)) {
  if (nm_.empty() || nm_.size() != values_.size())
    throw Error("spectrum '" + name_ + "': wavelengths and values differ in count or are empty");
  for (size_t i = 1; i < nm_.size(); ++i)
    if (!(nm_[i] > nm_[i - 1]))
      throw Error("spectrum '" + name_ + "': wavelengths must increase strictly");
  // Two cells per knot: uniform tables take no step of the walks, tables denser in places
  // (measured metals, converted from photon energies) a step or two.
  if (nm_.size() < 2) return;
  const size_t cells = 2 * nm_.size();
  const double width = (nm_.back() - nm_.front()) / static_cast<double>(cells);
  cellScale_ = 1.0 / width;
  cellStart_.resize(cells);
  for (size_t c = 0; c < cells; ++c) {
    const double edge = nm_.front() + width * static_cast<double>(c);
    size_t i = static_cast<size_t>(std::upper_bound(nm_.begin(), nm_.end(), edge) - nm_.begin());
    cellStart_[c] = static_cast<uint32_t>(std::clamp<size_t>(i, 1, nm_.size() - 1));
  }
}

std::string PiecewiseLinearCurve::describe() const {
  std::ostringstream s;
  s << "table(" << name_ << ", " << nm_.size() << " samples, " << nm_.front() << "-" << nm_.back()
    << " nm)";
  return s.str();
}

double PiecewiseLinearCurve::maxValue() const {
  return *std::max_element(values_.begin(), values_.end());
}

double BlackbodyCurve::planck(double nm, double kelvin) {
  // CODATA 2018 exact constants.
  constexpr double h = 6.62607015e-34, c = 299792458.0, kb = 1.380649e-23;
  double l = nm * 1e-9;
  return (2.0 * h * c * c) / (l * l * l * l * l * (std::exp(h * c / (l * kb * kelvin)) - 1.0));
}

BlackbodyCurve::BlackbodyCurve(double kelvin) : kelvin_(kelvin) {
  if (!(kelvin > 0.0) || !std::isfinite(kelvin))
    throw Error("blackbody temperature must be positive and finite");
  double peakNm = 2.897771955e6 / kelvin;  // Wien's displacement law, nm K
  normalisation_ = 1.0 / planck(peakNm, kelvin);
}

double BlackbodyCurve::eval(double nm) const {
  // B(λ)/B(λpeak) in a form that stays finite at any temperature: with x = hc/(λ k T), the
  // ratio is (x / xpeak)^5 expm1(xpeak) / expm1(x), xpeak = hc/(b k) = 4.965 (Wien's
  // constant b). planck() divided by its peak would give 0/0 or Inf*0 below ~1e-3 K or
  // above ~1e60 K, where the two factors under- or overflow separately.
  constexpr double h = 6.62607015e-34, c = 299792458.0, kb = 1.380649e-23;
  constexpr double xPeak = h * c / (2.897771955e-3 * kb);
  double x = h * c / (nm * 1e-9 * kb * kelvin_);
  if (x > 700.0) return 0.0;  // expm1 overflows; the true ratio is below 1e-290
  double r = x / xPeak;
  return r * r * r * r * r * std::expm1(xPeak) / std::expm1(x);
}

std::string BlackbodyCurve::describe() const {
  std::ostringstream s;
  s << "blackbody(" << kelvin_ << " K)";
  return s.str();
}

GaussianCurve::GaussianCurve(double peakNm, double fwhmNm)
    : peak_(peakNm), fwhm_(fwhmNm), k_(4.0 * std::log(2.0) / (fwhmNm * fwhmNm)) {
  if (!(fwhmNm > 0.0) || !std::isfinite(fwhmNm) || !std::isfinite(peakNm))
    throw Error("a Gaussian band needs a finite peak and a positive width");
}

double GaussianCurve::eval(double nm) const {
  // exp(-4 ln2 (d / fwhm)²) rather than exp(-k d²): a width of 1e-200 nm makes k infinite,
  // and Inf * 0 at the peak would be NaN.
  double t = (nm - peak_) / fwhm_;
  return std::exp(-4.0 * std::log(2.0) * t * t);
}

std::optional<std::vector<double>> GaussianCurve::linearKnots() const {
  if (!(fwhm_ < kNarrowFwhmNm)) return std::nullopt;
  constexpr int kPerFwhm = 16, kHalfWidthFwhm = 4;
  std::vector<double> knots;
  for (int i = -kPerFwhm * kHalfWidthFwhm; i <= kPerFwhm * kHalfWidthFwhm; ++i) {
    const double nm = peak_ + fwhm_ * i / kPerFwhm;
    if (knots.empty() || nm > knots.back()) knots.push_back(nm);  // a needle's collapse
  }
  return knots;
}

std::string GaussianCurve::describe() const {
  std::ostringstream s;
  s << "gaussian(" << peak_ << " nm, FWHM " << fwhm_ << " nm)";
  return s.str();
}

std::string ScaledCurve::describe() const {
  std::ostringstream s;
  s << scale_ << " * " << base_->describe();
  return s.str();
}

std::optional<Vec3d> ScaledCurve::sourceRgb() const {
  if (auto rgb = base_->sourceRgb()) return *rgb * scale_;
  return std::nullopt;
}

GridCurve::GridCurve(CurvePtr base, const std::vector<double>& knots) : base_(std::move(base)) {
  int n = static_cast<int>(std::lround((kLambdaMax - kLambdaMinUv) / kStep));
  values_.resize(static_cast<size_t>(n) + 1);
  knotInside_.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i <= n; ++i)
    values_[i] = static_cast<float>(base_->eval(kLambdaMinUv + kStep * i));
  for (double k : knots) {
    double f = (k - kLambdaMinUv) / kStep;
    if (std::abs(f - std::round(f)) <= 1e-9) continue;  // on the grid: a cell edge
    if (f > 0.0 && f < static_cast<double>(n)) knotInside_[static_cast<size_t>(f)] = 1;
  }
}

CurvePtr makeFastCurve(const CurvePtr& curve) {
  auto knots = curve->linearKnots();
  if (!knots || knots->size() < 4) return curve;  // constants and short tables are cheap
  return std::make_shared<GridCurve>(curve, *knots);
}

double integrateProduct(const SpectralCurve& a, const SpectralCurve& b, double lo, double hi,
                        double step) {
  int n = static_cast<int>(std::round((hi - lo) / step));
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    double nm = lo + (hi - lo) * i / n;
    double w = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += w * a.eval(nm) * b.eval(nm);
  }
  return sum * (hi - lo) / n;
}

}  // namespace prisme
