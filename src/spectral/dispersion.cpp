#include "spectral/dispersion.h"

#include <sstream>

namespace prisme {

std::string CauchyCurve::describe() const {
  std::ostringstream s;
  s << "cauchy(" << a_ << ", " << b_ << ", " << c_ << ")";
  return s.str();
}

std::string SellmeierCurve::describe() const {
  std::ostringstream s;
  s << "sellmeier(" << (name_.empty() ? "" : name_ + ": ") << b_[0] << ", " << b_[1] << ", "
    << b_[2] << "; " << c_[0] << ", " << c_[1] << ", " << c_[2] << ")";
  return s.str();
}

CurvePtr glassBk7() {
  static const CurvePtr c = std::make_shared<SellmeierCurve>(
      std::array<double, 3>{1.03961212, 0.231792344, 1.01046945},
      std::array<double, 3>{0.00600069867, 0.0200179144, 103.560653}, "N-BK7");
  return c;
}

CurvePtr glassFusedSilica() {
  static const CurvePtr c = std::make_shared<SellmeierCurve>(
      std::array<double, 3>{0.6961663, 0.4079426, 0.8974794},
      std::array<double, 3>{sqr(0.0684043), sqr(0.1162414), sqr(9.896161)}, "fused silica");
  return c;
}

bool isDispersive(const SpectralCurve& ior, double lo, double hi, double tolerance) {
  double first = ior.eval(lo);
  for (double nm = lo; nm <= hi; nm += 1.0)
    if (std::abs(ior.eval(nm) - first) > tolerance) return true;
  return false;
}

}  // namespace prisme
