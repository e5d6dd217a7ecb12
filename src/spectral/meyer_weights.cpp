// Derivation of Meyer's samples -> XYZ weights from the CIE tables (see
// meyer_representation.h for the method and why it was chosen).
#include <glm/gtc/matrix_inverse.hpp>
#include <optional>
#include <utility>

#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/meyer_representation.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// Least squares min Σ_s (a·x_s - t_s)², x_s the four samples of signal s and t_s its CIE
// value, optionally subject to one exact constraint a·c = t_c: the normal equations (4x4)
// or their KKT system (5x5), by Gauss-Jordan elimination with partial pivoting.
std::array<double, 4> fitRow(const std::vector<std::array<double, 4>>& x,
                             const std::vector<double>& target,
                             const std::optional<std::pair<std::array<double, 4>, double>>& exact) {
  const int n = exact ? 5 : 4;
  double m[5][6] = {};
  for (size_t s = 0; s < x.size(); ++s)
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] += 2.0 * x[s][i] * x[s][j];
      m[i][5] += 2.0 * x[s][i] * target[s];
    }
  if (exact) {
    for (int i = 0; i < 4; ++i) m[i][4] = m[4][i] = exact->first[i];
    m[4][5] = exact->second;
  }
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    for (int k = 0; k < 6; ++k) std::swap(m[col][k], m[pivot][k]);
    for (int r = 0; r < n; ++r) {
      if (r == col) continue;
      double f = m[r][col] / m[col][col];
      for (int k = 0; k < 6; ++k) m[r][k] -= f * m[col][k];
    }
  }
  return {m[0][5] / m[0][0], m[1][5] / m[1][1], m[2][5] / m[2][2], m[3][5] / m[3][3]};
}

class ProductCurve final : public SpectralCurve {
 public:
  ProductCurve(CurvePtr a, CurvePtr b) : a_(std::move(a)), b_(std::move(b)) {}
  double eval(double nm) const override { return a_->eval(nm) * b_->eval(nm); }
  std::string describe() const override { return a_->describe() + " * " + b_->describe(); }
  double maxValue() const override { return a_->maxValue() * b_->maxValue(); }

 private:
  CurvePtr a_, b_;
};

}  // namespace

// The exact constraint. Least squares alone fits the training signals but leaves the
// colour of a white surface to chance (1.4 dE2000 off under D65), and a tinted white is
// the error users see first. Of the two constraints tried, "flat spectrum -> equal-energy
// white" makes white exact only under the equal-energy illuminant E, which scenes do not
// use: under D65 the white is then 7.9 dE2000 off, and the constraint drags every other
// colour with it (TCS01-14 mean 4.0 under D65 and 3.7 under A, against 2.5 and 2.3
// unconstrained). "Perfect white under D65 -> D65 white" keeps the white of daylight, of
// sRGB content and of its upsampled illuminants exact and costs nothing elsewhere: TCS
// 2.3 (D65) and 2.2 (A), Macbeth-like sRGB colours 1.6 (D65), smooth Gaussians 2.3 (D65),
// all at or below the unconstrained fit. It gives up the equal-energy case (TCS under E
// 2.9 against 2.5) and does a little worse under F2 (Macbeth-like 9.5 against 7.9), where
// four samples fail anyway. Figures: tests/spectral/meyer_test.cpp, against the CIE 5 nm
// summation in CIELAB relative to each illuminant's white.
const MeyerFit kMeyerFit = MeyerFit::D65WhiteExact;

MeyerWeights deriveMeyerWeights(MeyerFit fit) {
  MeyerWeights w;
  for (int k = 0; k < 4; ++k) w.nm[k] = MeyerRepresentation::kNm[k];
  std::vector<CurvePtr> signals;
  for (const char* ill : {"e", "d65", "d50", "a"}) {
    CurvePtr illuminant = namedSpectrum(ill);
    for (int t = 1; t <= 14; ++t) {
      std::string name = (t < 10 ? "tcs0" : "tcs") + std::to_string(t);
      signals.push_back(std::make_shared<ProductCurve>(namedSpectrum(name), illuminant));
    }
  }
  std::vector<std::array<double, 4>> samples;
  std::vector<Vec3d> targets;
  auto samplesOf = [&](const SpectralCurve& s) {
    std::array<double, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = s.eval(w.nm[k]);
    return x;
  };
  for (const CurvePtr& s : signals) {
    samples.push_back(samplesOf(*s));
    // The CIE 015 summation at the tables' 5 nm interval: the quantity `prisme compare`
    // measures against. Plain least squares: weighting by 1/Y or 1/Y² favours dark
    // signals and raised the mean dE2000 over the training set from 4.0 to 4.4 (D65) and
    // 5.1 (A) in our trials.
    targets.push_back(spectrumToXyz(*s, cie1931(), 5.0));
  }
  // The exact constraint, if any: a flat spectrum onto the equal-energy white, or the
  // perfect white under D65 onto the D65 white.
  std::optional<std::pair<std::array<double, 4>, Vec3d>> exact;
  if (fit == MeyerFit::FlatToEqualEnergy) {
    ConstantCurve one(1.0);
    exact = {samplesOf(one), spectrumToXyz(one, cie1931(), 5.0)};
  } else if (fit == MeyerFit::D65WhiteExact) {
    CurvePtr d65 = namedSpectrum("d65");
    exact = {samplesOf(*d65), spectrumToXyz(*d65, cie1931(), 5.0)};
  }
  for (int r = 0; r < 3; ++r) {
    std::vector<double> t;
    for (const Vec3d& v : targets) t.push_back(v[r]);
    std::optional<std::pair<std::array<double, 4>, double>> row;
    if (exact) row = {exact->first, exact->second[r]};
    w.toXyz[r] = fitRow(samples, t, row);
  }
  double sum = 0.0;
  for (size_t s = 0; s < samples.size(); ++s) {
    Vec3d got(0.0);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) got[r] += w.toXyz[r][k] * samples[s][k];
    Vec3d e = (got - targets[s]) / targets[s].y;
    sum += glm::dot(e, e);
  }
  w.rmsTrainingError = std::sqrt(sum / static_cast<double>(samples.size()));
  // Meyer's opponent space as reported by R. Hall, "Illumination and Color in Computer
  // Generated Imagery" (1989), after Meyer 1988; a secondary source, used only to report
  // AC1C2 weights beside the XYZ ones.
  const double t[3][3] = {
      {-0.0177, 1.0090, 0.0073}, {-1.5370, 1.0821, 0.3209}, {0.1946, -0.2045, 0.5264}};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k)
      w.toAc1c2[r][k] = t[r][0] * w.toXyz[0][k] + t[r][1] * w.toXyz[1][k] + t[r][2] * w.toXyz[2][k];
  return w;
}

const MeyerWeights& meyerWeights() {
  static const MeyerWeights w = deriveMeyerWeights(kMeyerFit);
  return w;
}

}  // namespace prisme
