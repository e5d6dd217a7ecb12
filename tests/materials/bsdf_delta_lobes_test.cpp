// Bsdf::deltaLobes, what Whitted ray tracing follows instead of sampling: the directions of
// the mirror and Snell laws, and weights that conserve energy. For a smooth dielectric the
// reflected power F and the transmitted power (1 - F) (the radiance weight times η'²) sum
// to 1 per channel at every angle, from either side; beyond the critical angle from inside
// there is one lobe, the total internal reflection, with weight 1. Mixes multiply each
// lobe by the component's weight.
#include <gtest/gtest.h>

#include "materials/bsdf.h"
#include "materials/fresnel.h"

namespace prisme {
namespace {

constexpr int N = 4;

Vec3 direction(float cosTheta, float sign) {
  return Vec3(std::sqrt(1.0f - cosTheta * cosTheta), 0.0f, sign * cosTheta);
}

TEST(DeltaLobes, DielectricReflectionAndRefractionCarryAllIncidentEnergyAtEveryAngle) {
  models::Dielectric<N> glass;
  glass.eta = 1.5f;
  Bsdf<N> bsdf(glass);
  const float critical = std::sqrt(1.0f - 1.0f / (1.5f * 1.5f));  // cos θc from inside
  for (float sign : {1.0f, -1.0f})
    for (float c : {1.0f, 0.9f, 0.75f, 0.7f, 0.5f, 0.2f, 0.05f}) {
      Vec3 wo = direction(c, sign);
      DeltaLobe<N> lobes[Bsdf<N>::kMaxDeltaLobes];
      int n = bsdf.deltaLobes(wo, lobes);
      bool tir = sign < 0.0f && c < critical;
      ASSERT_EQ(n, tir ? 1 : 2) << "cos " << c << " side " << sign;
      for (int ch = 0; ch < N; ++ch) {
        double energy = 0.0;
        for (int i = 0; i < n; ++i)
          energy += lobes[i].weight[ch] * (lobes[i].isTransmission() ? sqr(lobes[i].eta) : 1.0f);
        EXPECT_NEAR(energy, 1.0, 1e-6) << "cos " << c << " side " << sign;
      }
      // Reflection by the mirror law, with the exact Fresnel factor.
      EXPECT_FALSE(lobes[0].isTransmission());
      EXPECT_NEAR(glm::distance(lobes[0].wi, Vec3(-wo.x, -wo.y, wo.z)), 0.0f, 1e-6f);
      EXPECT_NEAR(lobes[0].weight[0], tir ? 1.0f : fresnelDielectric(wo.z, 1.5f), 1e-6f);
      if (!tir) {
        // Snell: η_i sin θi = η_t sin θt, on the other side.
        const Vec3& wt = lobes[1].wi;
        float etaI = sign > 0 ? 1.0f : 1.5f, etaT = sign > 0 ? 1.5f : 1.0f;
        EXPECT_LT(wt.z * wo.z, 0.0f);
        EXPECT_NEAR(etaI * std::sqrt(1.0f - c * c), etaT * std::hypot(wt.x, wt.y), 1e-5f);
        EXPECT_FLOAT_EQ(lobes[1].eta, etaT / etaI);
      }
    }
}

TEST(DeltaLobes, MirrorAndSmoothConductorListOneReflectionWithTheirReflectance) {
  models::Mirror<N> mirror;
  mirror.r = SampledSpectrum<N>(0.7f);
  mirror.r[2] = 0.3f;
  models::Conductor<N> gold;
  gold.n = SampledSpectrum<N>(0.2f);
  gold.k = SampledSpectrum<N>(3.0f);
  Vec3 wo = direction(0.6f, 1.0f);
  DeltaLobe<N> lobes[Bsdf<N>::kMaxDeltaLobes];
  ASSERT_EQ(Bsdf<N>(mirror).deltaLobes(wo, lobes), 1);
  EXPECT_FLOAT_EQ(lobes[0].weight[0], 0.7f);
  EXPECT_FLOAT_EQ(lobes[0].weight[2], 0.3f);
  ASSERT_EQ(Bsdf<N>(gold).deltaLobes(wo, lobes), 1);
  EXPECT_FLOAT_EQ(lobes[0].weight[1], fresnelConductor(0.6f, 0.2f, 3.0f));
  // Seen from below, a one-sided mirror reflects nothing.
  EXPECT_EQ(Bsdf<N>(mirror).deltaLobes(direction(0.6f, -1.0f), lobes), 0);
}

TEST(DeltaLobes, NonDeltaModelsListNoneAndMixesScaleEachLobeByTheirWeight) {
  models::Lambert<N> matte;
  matte.kd = SampledSpectrum<N>(0.5f);
  models::Dielectric<N> glass;
  Vec3 wo = direction(0.8f, 1.0f);
  DeltaLobe<N> lobes[Bsdf<N>::kMaxDeltaLobes];
  EXPECT_EQ(Bsdf<N>(matte).deltaLobes(wo, lobes), 0);
  Bsdf<N> mix;
  mix.add(matte, 0.4f);
  mix.add(glass, 0.6f);
  ASSERT_EQ(mix.deltaLobes(wo, lobes), 2);
  float F = fresnelDielectric(0.8f, 1.5f);
  EXPECT_NEAR(lobes[0].weight[0], 0.6f * F, 1e-6f);
  EXPECT_NEAR(lobes[1].weight[0] * sqr(lobes[1].eta), 0.6f * (1.0f - F), 1e-6f);
}

}  // namespace
}  // namespace prisme
