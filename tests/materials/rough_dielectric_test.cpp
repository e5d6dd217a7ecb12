// The rough dielectric (Walter et al. 2007) with both distributions: reciprocity of its
// reflection, the η² relation of its transmission, energy from both sides, its smooth limit
// and the switch to the smooth model. The sweeps of bsdf_properties_test.cpp and the
// chi-square tests of bsdf_sampling_test.cpp cover it through model_cases.h.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/warp.h"
#include "materials/bsdf.h"
#include "sampling_cases.h"

namespace prisme {
namespace {

using models::RoughDielectric;
using models::TransportMode;
using testcases::kN;
using testcases::Spec;

constexpr MicrofacetDistribution kDistributions[] = {MicrofacetDistribution::Beckmann,
                                                     MicrofacetDistribution::Ggx};

RoughDielectric<kN> glass(float eta, float alpha, MicrofacetDistribution ndf,
                          TransportMode mode = TransportMode::Radiance) {
  return testcases::roughDielectric(eta, alpha, alpha, ndf, mode);
}

float f(const RoughDielectric<kN>& m, const Vec3& wo, const Vec3& wi) {
  return m.evalCos(wo, wi)[0] / std::abs(wi.z);
}

// A pair of directions, wi drawn by the model half of the time so that narrow lobes are
// exercised; wo from either side.
template <class Pred>
void forPairs(const RoughDielectric<kN>& m, uint64_t seed, Pred&& pred) {
  Rng rng(seed, 3);
  for (int i = 0; i < 4000; ++i) {
    Vec3 wo = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
    Vec3 wi = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
    if (i % 2) {
      auto s = m.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
      if (!s) continue;
      wi = s->wi;
    }
    if (std::abs(wo.z) < 1e-2f || std::abs(wi.z) < 1e-2f) continue;
    pred(wo, wi);
  }
}

TEST(RoughDielectric, ReflectionIsReciprocalOnBothSides) {
  for (MicrofacetDistribution ndf : kDistributions)
    for (float eta : {1.5f, 1.0f / 1.5f})
      for (float alpha : {0.05f, 0.3f, 1.0f}) {
        RoughDielectric<kN> m = glass(eta, alpha, ndf);
        int checked = 0;
        forPairs(m, 11, [&](const Vec3& wo, const Vec3& wi) {
          if (wo.z * wi.z < 0.0f) return;
          float a = f(m, wo, wi), b = f(m, wi, wo);
          EXPECT_NEAR(a, b, 1e-5f * std::max({a, b, 1e-3f})) << eta << " " << alpha;
          checked += a > 0.0f;
        });
        EXPECT_GT(checked, 500) << eta << " " << alpha;
      }
}

TEST(RoughDielectric, TransmissionObeysTheEtaSquaredRelation) {
  // Veach 1997 §5.2: f(wo, wi) / η_o² = f(wi, wo) / η_i² for the radiance BSDF, with η_o, η_i
  // the indices on wo's and wi's sides; the importance BSDF is its adjoint, f*(wo, wi) =
  // f(wi, wo).
  for (MicrofacetDistribution ndf : kDistributions)
    for (float eta : {1.5f, 1.0f / 1.5f, 2.4f})
      for (float alpha : {0.1f, 0.4f, 1.0f}) {
        RoughDielectric<kN> rad = glass(eta, alpha, ndf, TransportMode::Radiance);
        RoughDielectric<kN> imp = glass(eta, alpha, ndf, TransportMode::Importance);
        int checked = 0;
        double worst = 0.0;
        forPairs(rad, 12, [&](const Vec3& wo, const Vec3& wi) {
          if (wo.z * wi.z > 0.0f) return;
          float etaO = wo.z > 0.0f ? 1.0f : eta, etaI = wi.z > 0.0f ? 1.0f : eta;
          double a = f(rad, wo, wi) / sqr(etaO), b = f(rad, wi, wo) / sqr(etaI);
          double c = f(imp, wo, wi), d = f(rad, wi, wo);
          double scale = std::max({a, b, 1e-3});
          worst = std::max(worst, std::abs(a - b) / scale);
          worst = std::max(worst, std::abs(c - d) / std::max({c, d, 1e-3}));
          checked += a > 0.0;
        });
        EXPECT_LT(worst, 2e-4) << testcases::ndfName(ndf) << " eta " << eta << " a " << alpha;
        EXPECT_GT(checked, 300) << eta << " " << alpha;
      }
}

struct Split {
  double reflected = 0.0, transmitted = 0.0, stderror = 0.0;
  double total() const { return reflected + transmitted; }
};

// The directional albedo split by lobe: E[weight] over reflection and transmission samples.
Split albedo(const RoughDielectric<kN>& m, const Vec3& wo, int n, uint64_t seed = 5) {
  Rng rng(seed, 17);
  Split s;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    auto b = m.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
    if (!b) continue;
    double w = b->weight[0];
    (b->isTransmission() ? s.transmitted : s.reflected) += w;
    sum2 += w * w;
  }
  s.reflected /= n;
  s.transmitted /= n;
  s.stderror = std::sqrt(std::max(0.0, sum2 / n - sqr(s.total())) / n);
  return s;
}

TEST(RoughDielectric, ImportanceAlbedoIsAtMostOneFromBothSides) {
  for (MicrofacetDistribution ndf : kDistributions)
    for (float eta : {1.5f, 1.0f / 1.5f})
      for (float alpha : {0.01f, 0.2f, 0.6f, 1.0f, 3.0f})
        for (float c : {1.0f, 0.5f, 1e-3f, -1e-3f, -0.5f, -1.0f}) {
          Split s = albedo(glass(eta, alpha, ndf, TransportMode::Importance),
                           testcases::incident(c), 50000);
          EXPECT_LE(s.total(), 1.0 + 4.0 * s.stderror + 1e-5)
              << testcases::ndfName(ndf) << " eta " << eta << " a " << alpha << " cos " << c;
        }
}

TEST(RoughDielectric, SingleScatteringLosesMoreEnergyAsRoughnessGrows) {
  // Light that a facet sends into another facet is dropped (Smith masking, single scattering):
  // the albedo of a lossless interface falls below 1 as the surface roughens, the same
  // samples (common random numbers) showing each step.
  for (MicrofacetDistribution ndf : kDistributions)
    for (float c : {1.0f, 0.5f, -0.5f}) {
      double prev = 1.0 + 1e-6;
      for (float alpha : {0.01f, 0.1f, 0.3f, 0.6f, 1.0f}) {
        Split s = albedo(glass(1.5f, alpha, ndf, TransportMode::Importance), testcases::incident(c),
                         200000, 9);
        EXPECT_LE(s.total(), prev + 2.0 * s.stderror + 1e-6)
            << testcases::ndfName(ndf) << " a " << alpha << " cos " << c;
        if (alpha == 0.01f) {
          EXPECT_GT(s.total(), 0.995) << testcases::ndfName(ndf) << " " << c;
        }
        if (alpha == 1.0f) {
          EXPECT_LT(s.total(), 0.98) << testcases::ndfName(ndf) << " " << c;
        }
        prev = s.total();
      }
    }
}

TEST(RoughDielectric, ConvergesToTheSmoothInterfaceAsRoughnessVanishes) {
  // At α = 1e-3 the split between reflection and transmission is the smooth F and 1 - F, the
  // transmitted radiance is scaled by 1/η'², and the directions cluster around the smooth ones.
  for (MicrofacetDistribution ndf : kDistributions)
    for (float c : {1.0f, 0.7f, 0.2f, -0.9f, -0.6f}) {
      Vec3 wo = testcases::incident(c);
      models::Dielectric<kN> smooth{1.5f, TransportMode::Radiance};
      float F = smooth.reflectance(wo.z);
      float ratio = wo.z > 0.0f ? 1.5f : 1.0f / 1.5f;
      RoughDielectric<kN> m = glass(1.5f, 1e-3f, ndf, TransportMode::Radiance);
      Split s = albedo(m, wo, 100000);
      EXPECT_NEAR(s.reflected, F, 3e-3) << testcases::ndfName(ndf) << " cos " << c;
      EXPECT_NEAR(s.transmitted, (1.0f - F) / sqr(ratio), 3e-3)
          << testcases::ndfName(ndf) << " " << c;
      std::optional<Vec3> wt = refract(wo, 1.5f);
      // GGX's tails tilt about 1 % of the facets by more than 10 α.
      Rng rng(1, 2);
      int near = 0, count = 0;
      for (int i = 0; i < 2000; ++i) {
        auto b = m.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
        if (!b) continue;
        ASSERT_TRUE(!b->isTransmission() || wt) << "transmitted beyond the critical angle";
        Vec3 expected = b->isTransmission() ? *wt : models::reflectZ(wo);
        near += glm::dot(b->wi, expected) > std::cos(0.02f);
        ++count;
      }
      EXPECT_GT(near, 0.97 * count) << testcases::ndfName(ndf) << " cos " << c;
    }
}

TEST(RoughDielectric, IsTheSmoothModelBelowTheThresholdAndWhenIndexMatched) {
  for (MicrofacetDistribution ndf : kDistributions) {
    models::Dielectric<kN> smooth{1.5f, TransportMode::Radiance};
    RoughDielectric<kN> m = glass(1.5f, 0.99e-4f, ndf);
    EXPECT_EQ(m.lobes(), smooth.lobes());
    for (float c : {0.8f, -0.3f})
      for (float ul : {0.01f, 0.99f}) {
        Vec3 wo = testcases::incident(c);
        auto a = m.sample(wo, ul, Vec2(0.3f)), b = smooth.sample(wo, ul, Vec2(0.3f));
        ASSERT_TRUE(a && b && a->isDelta());
        EXPECT_EQ(a->wi, b->wi);
        EXPECT_EQ(a->weight[0], b->weight[0]);
        EXPECT_EQ(a->pdf, b->pdf);
      }
    // eta = 1 bends nothing whatever the facets: a delta straight through.
    RoughDielectric<kN> matched = glass(1.0f, 0.5f, ndf);
    EXPECT_EQ(matched.lobes(), kLobeTransmission | kLobeSpecular);
    Vec3 wo = testcases::incident(0.6f);
    auto s = matched.sample(wo, 0.5f, Vec2(0.2f, 0.7f));
    ASSERT_TRUE(s && s->isDelta());
    EXPECT_NEAR(glm::dot(s->wi, -wo), 1.0f, 1e-6f);
    EXPECT_EQ(matched.evalCos(wo, -wo)[0], 0.0f);
  }
}

// Near an index of 1 the rough lobes' half vector wo + η wi cancels to rounding: within
// 1e-3 of 1 the surface is the smooth interface and loses no light. It used to lose 11-23% at
// 1 ± 1e-7 and 7% at 1 + 1e-5, where no sample came back. Just outside the tolerance the
// rough lobes still lose about 2% to that rounding (at 1 ± 1.1e-3; less further out).
TEST(RoughDielectric, AnIndexWithinRoundingOfOneLosesNoLight) {
  const Vec3 wo = testcases::incident(0.7f);
  for (MicrofacetDistribution ndf : kDistributions) {
    for (float eta : {1.0000001f, 0.9999999f, 1.00001f, 0.9995f}) {
      Split s = albedo(glass(eta, 0.3f, ndf, TransportMode::Importance), wo, 20000);
      EXPECT_NEAR(s.total(), 1.0, 1e-5)
          << "eta " << eta << ": " << s.reflected << " + " << s.transmitted;
    }
    for (float eta : {1.0011f, 0.9989f}) {
      Split s = albedo(glass(eta, 0.3f, ndf, TransportMode::Importance), wo, 40000);
      EXPECT_GT(s.total(), 0.97) << "eta " << eta;
      EXPECT_LT(s.total(), 1.0 + 5.0 * s.stderror + 1e-6) << "eta " << eta;
    }
  }
}

TEST(RoughDielectric, ContinuousAcrossTheSpecularThreshold) {
  for (MicrofacetDistribution ndf : kDistributions)
    for (float c : {0.9f, 0.3f, -0.8f}) {
      Vec3 wo = testcases::incident(c);
      Split rough = albedo(glass(1.5f, 1e-4f, ndf), wo, 100000);
      Split delta = albedo(glass(1.5f, 0.99e-4f, ndf), wo, 100000);
      EXPECT_NEAR(rough.reflected, delta.reflected, 3e-3) << testcases::ndfName(ndf) << " " << c;
      EXPECT_NEAR(rough.transmitted, delta.transmitted, 3e-3)
          << testcases::ndfName(ndf) << " " << c;
    }
}

TEST(RoughDielectric, BeyondTheCriticalAngleFromInsideAllIsReflected) {
  // From inside glass at 60° (critical angle 41.8°) a nearly smooth surface reflects
  // everything; rough facets tilt some light back under the critical angle.
  Vec3 wo = testcases::incident(-0.5f);
  for (MicrofacetDistribution ndf : kDistributions) {
    Split smooth = albedo(glass(1.5f, 1e-3f, ndf, TransportMode::Importance), wo, 50000);
    // Beckmann has no facet tilted by the 18° it would take; GGX's tail has a few.
    EXPECT_LT(smooth.transmitted, 1e-4) << testcases::ndfName(ndf);
    EXPECT_NEAR(smooth.reflected, 1.0, 2e-3) << testcases::ndfName(ndf);
    Split rough = albedo(glass(1.5f, 0.5f, ndf, TransportMode::Importance), wo, 50000);
    EXPECT_GT(rough.transmitted, 0.05) << testcases::ndfName(ndf);
  }
}

TEST(RoughDielectric, BsdfSamplesCarryTheEtaRatioOfTheirCrossing) {
  // The integrator's Russian roulette divides the η'² of each crossing back out.
  Bsdf<kN> b(glass(1.5f, 0.3f, MicrofacetDistribution::Ggx));
  EXPECT_TRUE(b.isTwoSided());
  EXPECT_TRUE(b.hasNonDeltaLobes());
  Rng rng(4, 4);
  int transmitted = 0;
  for (float c : {0.7f, -0.7f})
    for (int i = 0; i < 200; ++i) {
      Vec3 wo = testcases::incident(c);
      auto s = b.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
      if (!s) continue;
      float expected = !s->isTransmission() ? 1.0f : (wo.z > 0.0f ? 1.5f : 1.0f / 1.5f);
      ASSERT_EQ(s->eta, expected);
      transmitted += s->isTransmission();
    }
  EXPECT_GT(transmitted, 100);
}

}  // namespace
}  // namespace prisme
