// Fresnel equations; see fresnel.h for the sources.
#include "materials/fresnel.h"

#include <complex>

namespace prisme {
namespace {

// cos²θt by Snell's law, 1 - (1 - cos²θi)/η² rearranged as (cos²θi + (η - 1)(η + 1)) / η²:
// no 1 - (1 - x) cancellation, so an index-matched interface gives cosθt = cosθi exactly and
// grazing incidence keeps its precision. <= 0 means total internal reflection.
float cos2Transmitted(float cosI, float eta) {
  return (cosI * cosI + (eta - 1.0f) * (eta + 1.0f)) / (eta * eta);
}

}  // namespace

float fresnelDielectric(float cosThetaI, float eta) {
  if (eta == 1.0f) return 0.0f;
  float cosI = std::clamp(cosThetaI, -1.0f, 1.0f);
  if (cosI < 0.0f) {
    eta = 1.0f / eta;
    cosI = -cosI;
  }
  float cos2T = cos2Transmitted(cosI, eta);
  if (cos2T <= 0.0f) return 1.0f;
  float cosT = std::sqrt(cos2T);
  // Both denominators are > 0 here: cosT > 0 outside TIR and eta > 0.
  float rParallel = (eta * cosI - cosT) / (eta * cosI + cosT);
  float rPerpendicular = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

float fresnelConductor(float cosThetaI, float n, float k) {
  if (k == 0.0f) return fresnelDielectric(std::clamp(cosThetaI, 0.0f, 1.0f), n);
  // Double precision: for metals |η|² reaches ~100 and the complex square root then
  // subtracts nearly equal numbers at grazing angles.
  double cosI = std::clamp(static_cast<double>(cosThetaI), 0.0, 1.0);
  if (cosI == 0.0) return 1.0f;  // the limit for any absorbing medium
  using C = std::complex<double>;
  C eta(n, k);
  double sin2I = (1.0 - cosI) * (1.0 + cosI);
  C cosT = std::sqrt(1.0 - sin2I / (eta * eta));
  C rParallel = (eta * cosI - cosT) / (eta * cosI + cosT);
  C rPerpendicular = (cosI - eta * cosT) / (cosI + eta * cosT);
  return static_cast<float>(0.5 * (std::norm(rParallel) + std::norm(rPerpendicular)));
}

std::optional<Vec3> refract(const Vec3& w, float eta) {
  float cosI = w.z;
  Vec3 n(0.0f, 0.0f, 1.0f);
  if (cosI < 0.0f) {
    eta = 1.0f / eta;
    cosI = -cosI;
    n = -n;
  }
  float cos2T = cos2Transmitted(cosI, eta);
  if (cos2T <= 0.0f) return std::nullopt;
  float cosT = std::sqrt(cos2T);
  // pbrt-v4 §9.3.2: wt = -w/η + (cosθi/η - cosθt) n.
  return glm::normalize(-w / eta + (cosI / eta - cosT) * n);
}

}  // namespace prisme
