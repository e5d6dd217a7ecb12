#include "spectral/cie.h"

#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

Observer loadObserver(const char* name) {
  const SpectrumTable& t = embeddedTable(name);
  Observer o;
  o.nm = t.wavelengths;
  o.x = t.column("xbar");
  o.y = t.column("ybar");
  o.z = t.column("zbar");
  for (size_t i = 1; i < o.nm.size(); ++i)
    o.yIntegral += 0.5 * (o.y[i] + o.y[i - 1]) * (o.nm[i] - o.nm[i - 1]);
  return o;
}

}  // namespace

const Observer& cie1931() {
  static const Observer o = loadObserver("cie1931_2deg");
  return o;
}

const Observer& cie1964() {
  static const Observer o = loadObserver("cie1964_10deg");
  return o;
}

Vec3d spectrumToXyz(const SpectralCurve& s, const Observer& obs, double step) {
  int n = static_cast<int>(std::round((kLambdaMax - kLambdaMin) / step));
  Vec3d sum(0.0);
  for (int i = 0; i <= n; ++i) {
    double nm = kLambdaMin + (kLambdaMax - kLambdaMin) * i / n;
    double w = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += w * s.eval(nm) * obs.eval(nm);
  }
  return sum * ((kLambdaMax - kLambdaMin) / n) / obs.yIntegral;
}

Vec3d reflectanceToXyz(const SpectralCurve& reflectance, const SpectralCurve& illuminant,
                       const Observer& obs, double step) {
  int n = static_cast<int>(std::round((kLambdaMax - kLambdaMin) / step));
  Vec3d sum(0.0);
  double white = 0.0;
  for (int i = 0; i <= n; ++i) {
    double nm = kLambdaMin + (kLambdaMax - kLambdaMin) * i / n;
    double w = (i == 0 || i == n) ? 0.5 : 1.0;
    Vec3d cmf = obs.eval(nm);
    double e = illuminant.eval(nm);
    sum += w * reflectance.eval(nm) * e * cmf;
    white += w * e * cmf.y;
  }
  return sum / white;
}

}  // namespace prisme
