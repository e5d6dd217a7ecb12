#pragma once
// A spectral *function* of wavelength, independent of any colour representation
// (pbrt-v4's split): materials and lights keep curves, and each representation turns
// them into its own channel values once per scene (fixed wavelengths) or per path (hero).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace prisme {

// Wavelength domain every representation works inside. The CIE observer covers
// 360-830 nm; 300 nm is reached only for UV excitation (fluorescence).
inline constexpr double kLambdaMin = 360.0;
inline constexpr double kLambdaMax = 830.0;
inline constexpr double kLambdaMinUv = 300.0;

class SpectralCurve {
 public:
  virtual ~SpectralCurve() = default;
  virtual double eval(double nm) const = 0;
  // Human-readable configuration, so a failing test shows what ran (Nori's toString).
  virtual std::string describe() const = 0;
  // When the curve was made from an RGB triplet, that triplet (linear Rec.709): the rgb
  // representation uses it unchanged instead of projecting the upsampled spectrum.
  virtual std::optional<Vec3d> sourceRgb() const { return std::nullopt; }
  // Upper bound of eval over all wavelengths (for checks such as "reflectance <= 1").
  virtual double maxValue() const = 0;
  // When the curve is linear between known wavelengths (a table, a constant: no knots),
  // those wavelengths; nullopt for smooth analytic curves. Lets a dense resampling know
  // whether it is exact (TabulatedCurveCache).
  virtual std::optional<std::vector<double>> linearKnots() const { return std::nullopt; }
};

using CurvePtr = std::shared_ptr<const SpectralCurve>;

class ConstantCurve final : public SpectralCurve {
 public:
  explicit ConstantCurve(double value) : value_(value) {}
  double eval(double) const override { return value_; }
  std::string describe() const override;
  double maxValue() const override { return value_; }
  std::optional<std::vector<double>> linearKnots() const override { return std::vector<double>{}; }

 private:
  double value_;
};

// Linear between samples, held constant at the end values outside them; NaN for NaN.
class PiecewiseLinearCurve final : public SpectralCurve {
 public:
  PiecewiseLinearCurve(std::vector<double> nm, std::vector<double> values, std::string name);
  double eval(double nm) const override { return lookup(nm); }
  // Non-virtual, inlined by callers that know they hold a table (hero's SpectrumParam looks
  // up measured metal indices, whose knots are off any regular grid, at every hit).
  double lookup(double nm) const {
    if (!(nm > nm_.front())) return nm <= nm_.front() ? values_.front() : nm;
    if (nm >= nm_.back()) return values_.back();
    const size_t i = segment(nm);
    double t = (nm - nm_[i - 1]) / (nm_[i] - nm_[i - 1]);
    return values_[i - 1] + t * (values_[i] - values_[i - 1]);
  }
  std::string describe() const override;
  double maxValue() const override;
  std::optional<std::vector<double>> linearKnots() const override { return nm_; }
  const std::vector<double>& wavelengths() const { return nm_; }
  const std::vector<double>& values() const { return values_; }

 private:
  // The i with nm_[i - 1] <= nm < nm_[i] (std::upper_bound's) for nm strictly inside the
  // table, found from a uniform grid of cells over the table's range instead of a binary
  // search: cellStart_ holds upper_bound at each cell's lower edge, and the walks correct
  // it over the knots inside the cell (two cells per knot: few where knots crowd) and over
  // a cell index rounded either way. The same index, hence the same value, as the search.
  size_t segment(double nm) const {
    size_t c = static_cast<size_t>((nm - nm_.front()) * cellScale_);
    size_t i = cellStart_[std::min(c, cellStart_.size() - 1)];
    while (nm_[i] <= nm) ++i;     // stops at the last knot at the latest: nm < nm_.back()
    while (nm_[i - 1] > nm) --i;  // stops at 1 at the latest: nm > nm_.front()
    return i;
  }

  std::vector<double> nm_, values_;
  std::vector<uint32_t> cellStart_;
  double cellScale_ = 0.0;  // cells per nm
  std::string name_;
};

// Planck's law normalised to 1 at its peak (Wien's law), so "scale" alone sets radiance.
class BlackbodyCurve final : public SpectralCurve {
 public:
  explicit BlackbodyCurve(double kelvin);
  double eval(double nm) const override;
  std::string describe() const override;
  double maxValue() const override { return 1.0; }
  static double planck(double nm, double kelvin);  // W m^-2 sr^-1 m^-1

 private:
  double kelvin_, normalisation_;
};

// A Gaussian band of height 1 at `peakNm` with full width `fwhmNm` at half maximum: the
// usual description of absorption and emission bands of dyes and phosphors.
class GaussianCurve final : public SpectralCurve {
 public:
  GaussianCurve(double peakNm, double fwhmNm);
  double eval(double nm) const override;
  std::string describe() const override;
  double maxValue() const override { return 1.0; }
  // A band narrower than kNarrowFwhmNm is a line to the integrals and bins: it gives the
  // points of a fine table over its ±4 FWHM (1/16 FWHM apart), so that they integrate its
  // shape (trapezoids, within 0.1% of its area) instead of reading it at grid points that
  // fall on its peak or miss it (a 1 nm band read 5x too bright or as nothing in full:5).
  static constexpr double kNarrowFwhmNm = 20.0;
  std::optional<std::vector<double>> linearKnots() const override;

 private:
  double peak_, fwhm_, k_;
};

class ScaledCurve final : public SpectralCurve {
 public:
  ScaledCurve(CurvePtr base, double scale) : base_(std::move(base)), scale_(scale) {}
  double eval(double nm) const override { return scale_ * base_->eval(nm); }
  std::string describe() const override;
  std::optional<Vec3d> sourceRgb() const override;
  double maxValue() const override { return scale_ * base_->maxValue(); }
  std::optional<std::vector<double>> linearKnots() const override { return base_->linearKnots(); }

 private:
  CurvePtr base_;
  double scale_;
};

// A curve resampled every 0.5 nm over 300-830 nm, for hero, which evaluates curves at
// random wavelengths on every hit: one multiply and one lerp in float instead of a search
// and a division in double. Built for curves linear between knots (tables; see
// makeFastCurve), where it is exact up to float rounding: a 0.5 nm cell holding no knot
// inside it is one linear piece, which the lerp of its ends reproduces. The few cells that
// hold a knot off the grid (measured metals, whose knots are photon energies converted to
// nm) ask the curve itself.
class GridCurve final : public SpectralCurve {
 public:
  static constexpr double kStep = 0.5;
  // knots: the curve's linearKnots(); cells with one strictly inside are evaluated exactly.
  GridCurve(CurvePtr base, const std::vector<double>& knots);
  double eval(double nm) const override { return lookup(static_cast<float>(nm)); }
  // Non-virtual, inlined by callers that know they hold a GridCurve (SpectrumParam).
  float lookup(float nm) const {
    float f = (nm - static_cast<float>(kLambdaMinUv)) * static_cast<float>(1.0 / kStep);
    if (!(f >= 0.0f) || f >= static_cast<float>(values_.size() - 1))
      return static_cast<float>(base_->eval(nm));
    size_t i = static_cast<size_t>(f);
    if (knotInside_[i]) return static_cast<float>(base_->eval(nm));
    float t = f - static_cast<float>(i);
    return values_[i] + t * (values_[i + 1] - values_[i]);
  }
  std::string describe() const override { return base_->describe(); }
  std::optional<Vec3d> sourceRgb() const override { return base_->sourceRgb(); }
  double maxValue() const override { return base_->maxValue(); }

 private:
  CurvePtr base_;
  std::vector<float> values_;
  std::vector<uint8_t> knotInside_;  // per cell [i, i + 1]: a knot strictly inside it
};

// The curve itself, or an exact GridCurve of it when that is faster to evaluate.
CurvePtr makeFastCurve(const CurvePtr& curve);

// Integral of a(λ)·b(λ) over [lo, hi] by the trapezoid rule on a `step` nm grid.
double integrateProduct(const SpectralCurve& a, const SpectralCurve& b, double lo, double hi,
                        double step = 1.0);

}  // namespace prisme
