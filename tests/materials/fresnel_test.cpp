// Fresnel and Snell: the closed forms and limits of brdf.md, and the critical angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include "materials/fresnel.h"

namespace prisme {
namespace {

constexpr float kEtas[] = {1.0001f, 1.333f, 1.5f, 2.42f, 20.0f, 100.0f, 1.0f / 1.5f, 0.1f};

TEST(Fresnel, DielectricNormalIncidenceIsTheClosedForm) {
  for (float eta : kEtas) {
    EXPECT_NEAR(fresnelDielectric(1.0f, eta), fresnelDielectricNormal(eta), 1e-6f) << eta;
    // From inside, at normal incidence, the reflectance is the same.
    EXPECT_NEAR(fresnelDielectric(-1.0f, eta), fresnelDielectricNormal(eta), 1e-6f) << eta;
  }
  EXPECT_NEAR(fresnelDielectric(1.0f, 1.5f), 0.04f, 1e-6f);
}

TEST(Fresnel, DielectricGrazingTendsToOne) {
  for (float eta : {1.333f, 1.5f, 20.0f}) {
    EXPECT_EQ(fresnelDielectric(0.0f, eta), 1.0f);
    EXPECT_GT(fresnelDielectric(1e-7f, eta), 1.0f - 1e-5f);
    if (eta < 2.0f) {
      EXPECT_GT(fresnelDielectric(1e-3f, eta), 0.99f);
    }
    // Monotone towards grazing beyond Brewster's angle (where r∥ has its zero).
    float cosB = float(std::cos(std::atan(double(eta))));
    float prev = fresnelDielectric(cosB, eta);
    for (float t : {0.5f, 0.1f, 1e-2f, 1e-4f, 1e-6f}) {
      float c = t * cosB;
      float f = fresnelDielectric(c, eta);
      EXPECT_GT(f, prev) << eta << " " << c;
      prev = f;
    }
  }
}

TEST(Fresnel, IndexMatchedInterfaceDoesNotReflect) {
  for (float c : {1.0f, 0.5f, 1e-3f, 1e-7f, 0.0f, -1e-7f, -0.5f, -1.0f})
    EXPECT_EQ(fresnelDielectric(c, 1.0f), 0.0f) << c;
}

TEST(Fresnel, DielectricIsInUnitIntervalAndSymmetricInSide) {
  for (float eta : kEtas)
    for (int i = 0; i <= 1000; ++i) {
      float c = i / 1000.0f;
      float f = fresnelDielectric(c, eta);
      ASSERT_TRUE(f >= 0.0f && f <= 1.0f) << eta << " " << c << " " << f;
      EXPECT_EQ(f, fresnelDielectric(-c, 1.0f / eta)) << eta << " " << c;
    }
}

TEST(Fresnel, BrewsterAngleReflectsOnlyThePerpendicularPolarisation) {
  for (float eta : {1.333f, 1.5f, 2.42f}) {
    double thetaB = std::atan(double(eta));
    float expected = 0.5f * sqr((eta * eta - 1.0f) / (eta * eta + 1.0f));
    EXPECT_NEAR(fresnelDielectric(float(std::cos(thetaB)), eta), expected, 1e-6f) << eta;
  }
}

TEST(Fresnel, TotalInternalReflectionGivesOne) {
  float eta = 1.5f;  // seen from inside: 1/1.5, critical angle asin(1/1.5) ≈ 41.8°
  double thetaC = std::asin(1.0 / eta);
  for (double t = thetaC + 1e-4; t < kPi / 2; t += 0.01)
    EXPECT_EQ(fresnelDielectric(-float(std::cos(t)), eta), 1.0f) << t;
  EXPECT_EQ(fresnelDielectric(-1e-7f, eta), 1.0f);
  EXPECT_EQ(fresnelDielectric(0.3f, 1.0f / eta), 1.0f);  // the same, written with 1/η
}

TEST(Fresnel, ContinuousAtTheCriticalAngle) {
  for (float eta : {1.333f, 1.5f, 2.42f}) {
    double thetaC = std::asin(1.0 / eta);
    float below = fresnelDielectric(-float(std::cos(thetaC - 1e-6)), eta);
    float above = fresnelDielectric(-float(std::cos(thetaC + 1e-6)), eta);
    EXPECT_EQ(above, 1.0f) << eta;
    // F approaches 1 like 1 - C√δ: at δ = 1e-6 rad it is within 2 % of the limit.
    EXPECT_GT(below, 0.98f) << eta;
    EXPECT_LT(above - below, 0.02f) << eta;
    // ...and monotonically.
    float prev = 0.0f;
    for (double d : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
      float f = fresnelDielectric(-float(std::cos(thetaC - d)), eta);
      EXPECT_GT(f, prev) << eta << " " << d;
      prev = f;
    }
  }
}

TEST(Fresnel, ConductorNormalIncidenceIsTheClosedForm) {
  const std::pair<float, float> metals[] = {{0.18f, 3.4f}, {0.96f, 6.69f}, {1.44f, 7.5f},
                                            {2.9f, 3.0f},  {0.05f, 4.0f},  {25.0f, 30.0f},
                                            {1.5f, 1e-3f}, {3.0f, 0.0f}};
  for (auto [n, k] : metals)
    EXPECT_NEAR(fresnelConductor(1.0f, n, k), fresnelConductorNormal(n, k), 1e-6f) << n << " " << k;
}

TEST(Fresnel, ConductorLimitsAndRange) {
  for (auto [n, k] : {std::pair{0.18f, 3.4f}, {1.44f, 7.5f}, {25.0f, 30.0f}}) {
    EXPECT_EQ(fresnelConductor(0.0f, n, k), 1.0f);
    EXPECT_GT(fresnelConductor(1e-7f, n, k), 1.0f - 1e-4f);
    for (int i = 0; i <= 1000; ++i) {
      float f = fresnelConductor(i / 1000.0f, n, k);
      ASSERT_TRUE(f >= 0.0f && f <= 1.0f) << n << " " << k << " " << i;
    }
  }
  // k → 0 joins the dielectric form continuously.
  for (float c : {1.0f, 0.5f, 0.1f, 1e-3f}) {
    EXPECT_EQ(fresnelConductor(c, 1.5f, 0.0f), fresnelDielectric(c, 1.5f));
    EXPECT_NEAR(fresnelConductor(c, 1.5f, 1e-5f), fresnelDielectric(c, 1.5f), 1e-5f) << c;
  }
}

// The complex form of Born & Wolf §14.2 in long double, the reference for the real-arithmetic
// evaluation that fresnelConductor uses.
double conductorReference(float cosThetaI, float n, float k) {
  using L = long double;
  using C = std::complex<L>;
  L cosI = std::clamp<L>(cosThetaI, 0, 1);
  C eta(n, k);
  C cosT = std::sqrt(L(1) - (1 - cosI) * (1 + cosI) / (eta * eta));
  C rParallel = (eta * cosI - cosT) / (eta * cosI + cosT);
  C rPerpendicular = (cosI - eta * cosT) / (cosI + eta * cosT);
  return double(0.5L * (std::norm(rParallel) + std::norm(rPerpendicular)));
}

TEST(Fresnel, ConductorMatchesTheComplexFormToAFewUlps) {
  // Metals (k > n), low-loss media (k << n), small and large n, every angle including
  // grazing; the pairs the measured tables span and beyond.
  const float ns[] = {0.03f, 0.2f, 0.5f, 0.95f, 1.0f, 1.05f, 1.5f, 3.0f, 25.0f};
  const float ks[] = {1e-5f, 1e-2f, 0.5f, 2.0f, 3.5f, 7.5f, 10.0f, 30.0f};
  const float cs[] = {1.0f, 0.99f, 0.8f, 0.5f, 0.2f, 0.05f, 1e-3f, 1e-6f, 0.0f};
  for (float n : ns)
    for (float k : ks)
      for (float c : cs) {
        if (c == 0.0f) continue;  // exactly 1, checked above
        // 3e-7: a few float ulps of 1 (R <= 1); the float rounding of R alone is 6e-8.
        EXPECT_NEAR(fresnelConductor(c, n, k), conductorReference(c, n, k), 3e-7)
            << n << " " << k << " " << c;
      }
}

TEST(Fresnel, ConductorSpectrumIsTheScalarFormPerChannel) {
  // 96 channels (full:5's capacity) mixing metals, k = 0 channels (the dielectric form) and
  // the index-matched n = 1, k = 0 (exactly 0); each channel equals the scalar call exactly.
  constexpr int kN = 96;
  SampledSpectrum<kN> n, k;
  for (int i = 0; i < kN; ++i) {
    n[i] = 0.05f + 0.04f * float(i);
    k[i] = i % 5 == 0 ? 0.0f : 0.1f * float(i % 37);
  }
  n[7] = 1.0f;
  k[7] = 0.0f;
  for (float c : {1.0f, 0.7f, 0.3f, 1e-3f, 0.0f, -0.2f, 1.5f}) {
    SampledSpectrum<kN> f = fresnelConductor(c, n, k);
    for (int i = 0; i < kN; ++i) {
      EXPECT_EQ(f[i], fresnelConductor(c, n[i], k[i])) << i << " " << c;
      if (k[i] == 0.0f) {
        EXPECT_EQ(f[i], fresnelDielectric(std::clamp(c, 0.0f, 1.0f), n[i]));
      }
    }
    EXPECT_EQ(f[7], 0.0f);
  }
  // 3 and 4 channels (rgb, meyer, hero:4) go through the same loop.
  SampledSpectrum<3> n3, k3;
  for (int i = 0; i < 3; ++i) {
    n3[i] = n[i + 1];
    k3[i] = k[i + 1];
  }
  SampledSpectrum<3> f3 = fresnelConductor(0.4f, n3, k3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f3[i], fresnelConductor(0.4f, n3[i], k3[i]));
}

TEST(Fresnel, RefractionObeysSnellsLaw) {
  for (float eta : {1.0f, 1.333f, 1.5f, 25.0f, 1.0f / 1.5f})
    for (float c : {1.0f, 0.8f, 0.5f, 0.1f, 1e-3f}) {
      float s = std::sqrt(1.0f - c * c);
      for (float side : {1.0f, -1.0f}) {
        Vec3 w(s * std::cos(0.7f), s * std::sin(0.7f), side * c);
        auto wt = refract(w, eta);
        float etaI = side > 0 ? 1.0f : eta, etaT = side > 0 ? eta : 1.0f;
        bool tir = s * etaI / etaT >= 1.0f;
        ASSERT_EQ(!wt, tir) << eta << " " << c << " " << side;
        EXPECT_EQ(tir, fresnelDielectric(w.z, eta) == 1.0f);
        if (!wt) continue;
        EXPECT_NEAR(glm::length(*wt), 1.0f, 1e-6f);
        EXPECT_LT(wt->z * w.z, 0.0f);  // crosses the interface
        float sT = std::sqrt(wt->x * wt->x + wt->y * wt->y);
        EXPECT_NEAR(etaI * s, etaT * sT, 2e-6f * std::max(1.0f, etaT)) << eta << " " << c;
        if (s > 0.0f) {
          EXPECT_LT(glm::dot(Vec2(w), Vec2(*wt)), 0.0f);  // opposite azimuth
        }
      }
    }
  auto straight = refract(glm::normalize(Vec3(0.3f, -0.2f, 0.9f)), 1.0f);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(glm::distance(*straight, -glm::normalize(Vec3(0.3f, -0.2f, 0.9f))), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace prisme
