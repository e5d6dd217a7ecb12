// Derivation of Meyer's samples -> XYZ weights from the CIE tables (see
// meyer_representation.h for the method and why it was chosen).
#include <glm/gtc/matrix_inverse.hpp>

#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/meyer_representation.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// Solves the 5x5 KKT system of min Σ_s w_s (a·x_s - t_s)² subject to a·f = t_f, where x_s
// are the four samples of signal s, t_s its CIE integral and f the flat spectrum.
std::array<double, 4> constrainedFit(const std::vector<std::array<double, 4>>& x,
                                     const std::vector<double>& target,
                                     const std::vector<double>& weight,
                                     const std::array<double, 4>& flat, double flatTarget) {
  double m[5][6] = {};
  for (size_t s = 0; s < x.size(); ++s)
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] += 2.0 * weight[s] * x[s][i] * x[s][j];
      m[i][5] += 2.0 * weight[s] * x[s][i] * target[s];
    }
  for (int i = 0; i < 4; ++i) m[i][4] = m[4][i] = flat[i];
  m[4][5] = flatTarget;
  for (int col = 0; col < 5; ++col) {  // Gauss-Jordan with partial pivoting
    int pivot = col;
    for (int r = col + 1; r < 5; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    for (int k = 0; k < 6; ++k) std::swap(m[col][k], m[pivot][k]);
    for (int r = 0; r < 5; ++r) {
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

MeyerWeights derive() {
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
  std::vector<double> weights;
  for (const CurvePtr& s : signals) {
    std::array<double, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = s->eval(w.nm[k]);
    Vec3d t = spectrumToXyz(*s);
    samples.push_back(x);
    targets.push_back(t);
    // Plain least squares: weighting by 1/Y or 1/Y² favours dark signals and raised the
    // mean dE2000 over the training set from 4.0 to 4.4 (D65) and 5.1 (A) in our trials.
    weights.push_back(1.0);
  }
  ConstantCurve one(1.0);
  Vec3d flatXyz = spectrumToXyz(one);
  for (int r = 0; r < 3; ++r) {
    std::vector<double> t;
    for (const Vec3d& v : targets) t.push_back(v[r]);
    w.toXyz[r] = constrainedFit(samples, t, weights, {1, 1, 1, 1}, flatXyz[r]);
  }
  double sum = 0.0;
  for (size_t s = 0; s < samples.size(); ++s) {
    Vec3d fit(0.0);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) fit[r] += w.toXyz[r][k] * samples[s][k];
    Vec3d e = (fit - targets[s]) / targets[s].y;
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

}  // namespace

const MeyerWeights& meyerWeights() {
  static const MeyerWeights w = derive();
  return w;
}

}  // namespace prisme
