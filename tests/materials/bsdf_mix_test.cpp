// The mix BSDF (materials/bsdf.h): a component chosen in proportion to its weight, delta
// samples reweighted by their selection probability, non-delta samples weighted by the
// mixture pdf. Chi-square of the non-delta samples against pdf(), the delta choice and the
// estimator against closed forms, pdf/evalCos as weighted sums, and the flattening of
// nested mixes, in Bsdf::addAll and in Material.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/rng.h"
#include "core/warp.h"
#include "materials/material.h"
#include "materials/testing/chi_square.h"
#include "mix_cases.h"
#include "scene/json.h"
#include "scene/material_value.h"
#include "spectral/rgb_representation.h"

namespace prisme {
namespace {

using testcases::kN;
using testcases::MixCase;
using testcases::MixParam;
using testcases::Spec;
using Spec3 = SampledSpectrum<3>;

std::string testName(const ::testing::TestParamInfo<MixParam>& info) {
  std::string s = std::to_string(info.index) + "_";
  for (char c : info.param.mix.name + " cos " + testcases::str(info.param.cosTheta))
    s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

// Mean and standard error of a Monte Carlo estimate, per channel.
struct Estimate {
  std::array<double, kN> sum{}, sum2{};
  int64_t n = 0;
  void add(const Spec& w) {
    for (int c = 0; c < kN; ++c) sum[c] += w[c], sum2[c] += double(w[c]) * w[c];
    ++n;
  }
  void addZero() { ++n; }
  double mean(int c) const { return sum[c] / double(n); }
  double standardError(int c) const {
    double m = mean(c);
    return std::sqrt(std::max(0.0, sum2[c] / double(n) - m * m) / double(n));
  }
};

// Every comparison of an estimate with its expectation allows 5 standard errors: by the
// central limit theorem a correct estimator falls outside with probability 6e-7 per
// comparison, so the few hundred comparisons here fail by chance with probability < 1e-3.
constexpr double kSigmas = 5.0;
constexpr int kEstimatorSamples = 200000;

class BsdfMixSampling : public ::testing::TestWithParam<MixParam> {};

TEST(BsdfMixCases, ChiSquareFamilyCountsTheMixTests) {
  EXPECT_EQ(int(testcases::mixSamplingParams().size()), testcases::kMixChiSquareTests);
}

TEST_P(BsdfMixSampling, NonDeltaSamplesFollowPdfByChiSquare) {
  // Named copies, not structured bindings: lambdas cannot capture those before C++20 (and
  // clang 14, which builds the sanitizer suite, not even in C++20).
  const auto& mix = GetParam().mix;
  const float cosTheta = GetParam().cosTheta;
  Vec3 wo = testcases::incident(cosTheta);
  stats::ChiSquareOptions o;
  o.testCount = testcases::chiSquareFamilySize();
  // Delta and rejected samples are lost mass: pdf() must integrate to the probability of a
  // non-delta sample, not to 1.
  auto r = stats::chiSquareTest(
      [&](Rng& rng) -> std::optional<Vec3> {
        auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
        if (!s || s->isDelta()) return std::nullopt;
        return s->wi;
      },
      [&](const Vec3& wi) { return double(mix.bsdf.pdf(wo, wi)); }, o);
  EXPECT_TRUE(r.passed) << mix.name << " at cos θo = " << cosTheta << ": " << r.message;
  EXPECT_LE(r.pdfIntegral, 1.0 - mix.deltaProbability(wo) + 2e-3) << mix.name;
}

TEST_P(BsdfMixSampling, NonDeltaSampleCarriesMixturePdfAndEvalOverPdf) {
  const auto& [mix, cosTheta] = GetParam();
  Vec3 wo = testcases::incident(cosTheta);
  Rng rng(21, 22);
  for (int i = 0; i < 20000; ++i) {
    auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
    if (!s || s->isDelta()) continue;
    float p = mix.bsdf.pdf(wo, s->wi);
    Spec f = mix.bsdf.evalCos(wo, s->wi);
    ASSERT_GT(p, 0.0f) << mix.name;
    ASSERT_NEAR(s->pdf, p, 1e-5f * p) << mix.name;
    for (int c = 0; c < kN; ++c)
      ASSERT_NEAR(s->weight[c], f[c] / p, 1e-5f * (f[c] / p) + 1e-7f)
          << mix.name << " channel " << c;
  }
}

TEST_P(BsdfMixSampling, DeltaComponentsAreChosenWithTheirWeightShare) {
  const auto& [mix, cosTheta] = GetParam();
  Vec3 wo = testcases::incident(cosTheta);
  Rng rng(23, 24);
  int64_t delta = 0;
  for (int i = 0; i < kEstimatorSamples; ++i) {
    auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
    delta += s && s->isDelta();
  }
  // Binomial: Σ_c (w_c / Σw) P(c samples a delta lobe).
  double p = mix.deltaProbability(wo), n = kEstimatorSamples;
  EXPECT_NEAR(delta / n, p, kSigmas * std::sqrt(p * (1 - p) / n) + 1.0 / n) << mix.name;
}

TEST_P(BsdfMixSampling, DeltaPartOfTheEstimatorMatchesWeightTimesReflectance) {
  const auto& [mix, cosTheta] = GetParam();
  Vec3 wo = testcases::incident(cosTheta);
  Rng rng(25, 26);
  Estimate e;
  for (int i = 0; i < kEstimatorSamples; ++i) {
    auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
    if (s && s->isDelta())
      e.add(s->weight);
    else
      e.addZero();
  }
  Spec expected = mix.deltaAlbedo(wo);  // Σ w_c · R_c(cos θo)
  for (int c = 0; c < kN; ++c)
    EXPECT_NEAR(e.mean(c), expected[c], kSigmas * e.standardError(c) + 1e-6)
        << mix.name << " channel " << c;
}

// The non-delta part against ∫ evalCos dωi estimated by cosine sampling, which uses neither
// the mix's sampler nor its pdf.
TEST_P(BsdfMixSampling, NonDeltaPartOfTheEstimatorMatchesTheIntegralOfEvalCos) {
  const auto& [mix, cosTheta] = GetParam();
  Vec3 wo = testcases::incident(cosTheta);
  Rng rng(27, 28);
  Estimate sampled, reference;
  for (int i = 0; i < kEstimatorSamples; ++i) {
    auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
    if (s && !s->isDelta())
      sampled.add(s->weight);
    else
      sampled.addZero();
    Vec3 wi = warp::squareToCosineHemisphere({rng.nextFloat(), rng.nextFloat()});
    if (wi.z > 0.0f)
      reference.add(mix.bsdf.evalCos(wo, wi) / warp::cosineHemispherePdf(wi));
    else
      reference.addZero();
  }
  for (int c = 0; c < kN; ++c) {
    double sigma = std::hypot(sampled.standardError(c), reference.standardError(c));
    EXPECT_NEAR(sampled.mean(c), reference.mean(c), kSigmas * sigma + 1e-6)
        << mix.name << " channel " << c;
  }
}

// With Lambert as the only non-delta component the whole albedo has a closed form:
// Σ w_lambert kd + Σ w_delta R_delta(cos θo), e.g. 0.5 kd + 0.5 F_gold(cos θo).
TEST(BsdfMixAlbedo, EstimatorMatchesTheAnalyticAlbedoOfLambertPlusDeltaMixes) {
  int checked = 0;
  for (const MixCase& mix : testcases::mixCases()) {
    auto nonDelta = mix.analyticNonDeltaAlbedo();
    if (!nonDelta) continue;
    ++checked;
    for (float cosTheta : testcases::samplingCosines()) {
      Vec3 wo = testcases::incident(cosTheta);
      Rng rng(29, 30);
      Estimate e;
      for (int i = 0; i < kEstimatorSamples; ++i) {
        auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
        if (s)
          e.add(s->weight);
        else
          e.addZero();
      }
      Spec expected = *nonDelta + mix.deltaAlbedo(wo);
      for (int c = 0; c < kN; ++c)
        EXPECT_NEAR(e.mean(c), expected[c], kSigmas * e.standardError(c) + 1e-6)
            << mix.name << " at cos θo = " << cosTheta << ", channel " << c;
    }
  }
  // Lambert with a mirror, with gold, with glass, and the scaled-down Lambert + mirror.
  EXPECT_EQ(checked, 4);
}

// A transmissive mix keeps the geometry's frame (the integrator must not turn glass), so its
// one-sided components see the viewer below the surface: they are mirrored through the
// tangent plane there. From below, the Lambert of "0.3 glass + 0.7 lambert" is the same
// Lambert: evalCos and pdf are those above at the mirrored directions, its samples stay on
// the viewer's side, and its part of the estimator is 0.7 kd (it was 0: black from behind).
TEST(BsdfMixAlbedo, OneSidedPartsOfATransmissiveMixSeeTheBackSideMirrored) {
  const auto cases = testcases::mixCases();
  const auto it = std::find_if(cases.begin(), cases.end(), [](const MixCase& m) {
    return m.name == "0.3 dielectric eta=1.5 + 0.7 lambert";
  });
  ASSERT_NE(it, cases.end());
  const MixCase& mix = *it;
  const auto flip = [](Vec3 v) { return Vec3(v.x, v.y, -v.z); };
  for (float cosTheta : {0.9f, 0.3f}) {
    const Vec3 wo = testcases::incident(cosTheta), below = flip(wo);
    Rng rng(31, 32);
    Estimate lambert;
    for (int i = 0; i < kEstimatorSamples; ++i) {
      auto s = mix.bsdf.sample(below, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
      if (!s || s->isDelta()) {
        lambert.addZero();
        continue;
      }
      ASSERT_LT(s->wi.z, 0.0f) << "a mirrored Lambert sample left the viewer's side";
      EXPECT_EQ(mix.bsdf.pdf(below, s->wi), mix.bsdf.pdf(wo, flip(s->wi)));
      const Spec f = mix.bsdf.evalCos(below, s->wi), up = mix.bsdf.evalCos(wo, flip(s->wi));
      for (int c = 0; c < kN; ++c) EXPECT_EQ(f[c], up[c]);
      lambert.add(s->weight);
    }
    const Spec kd = *mix.parts[1].analyticNonDeltaAlbedo;
    for (int c = 0; c < kN; ++c)
      EXPECT_NEAR(lambert.mean(c), 0.7 * kd[c], kSigmas * lambert.standardError(c) + 1e-6)
          << "cos θo = " << cosTheta << ", channel " << c;
  }
}

TEST_P(BsdfMixSampling, PdfAndEvalCosAreTheWeightedSumsOfTheComponents) {
  const auto& [mix, cosTheta] = GetParam();
  Vec3 wo = testcases::incident(cosTheta);
  Rng rng(31, 32);
  const float total = mix.totalWeight();
  uint32_t lobes = kLobeNone;
  for (const auto& part : mix.parts) lobes |= part.model.lobes;
  EXPECT_EQ(mix.bsdf.lobes(), lobes) << mix.name;
  for (int i = 0; i < 2000; ++i) {
    // Half over the whole sphere, half where the mix itself samples (inside its lobes).
    Vec3 wi = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
    if (i % 2) {
      auto s = mix.bsdf.sample(wo, rng.nextFloat(), {rng.nextFloat(), rng.nextFloat()});
      if (!s || s->isDelta()) continue;
      wi = s->wi;
    }
    double p = 0.0;
    std::array<double, kN> f{};
    for (const auto& part : mix.parts) {
      // A component without lobes samples nothing, so it has no density.
      if (part.model.lobes != kLobeNone) p += part.weight / total * part.model.pdf(wo, wi);
      Spec fc = part.model.evalCos(wo, wi);
      for (int c = 0; c < kN; ++c) f[c] += part.weight * fc[c];
    }
    ASSERT_NEAR(mix.bsdf.pdf(wo, wi), p, 1e-5 * p + 1e-9) << mix.name;
    Spec fm = mix.bsdf.evalCos(wo, wi);
    for (int c = 0; c < kN; ++c)
      ASSERT_NEAR(fm[c], f[c], 1e-5 * f[c] + 1e-9) << mix.name << " channel " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(Mixes, BsdfMixSampling,
                         ::testing::ValuesIn(testcases::mixSamplingParams()), testName);

// The failure this guards against: a black Lambert (kd = 0 at every channel) still
// reported cos θ/π from pdf(), so the mixture pdf claimed density its sampler never
// produces and every Cook-Torrance sample was weighted down.
TEST(BsdfMix, ComponentWithoutLobesAddsNoDensity) {
  for (const MixCase& mix : testcases::mixCases()) {
    if (mix.name != testcases::kMixBlackLambertName) continue;
    Vec3 wo = testcases::incident(0.5f);
    const auto& ct = mix.parts[1];
    for (float c : {0.9f, 0.5f, 0.1f}) {
      Vec3 wi = testcases::incident(c, 0.7f + kPi);
      EXPECT_NEAR(mix.bsdf.pdf(wo, wi), 0.5f * ct.model.pdf(wo, wi), 1e-6f);
    }
    return;
  }
  FAIL() << "case not found";
}

// Bsdf::addAll: a mix of mixes equals the flat mix with the products of the weights.
TEST(BsdfMix, NestedMixFlattensToProductWeights) {
  using namespace models;
  const Spec kd = testcases::spec(0.2f, 0.5f, 0.8f, 1.0f);
  Lambert<kN> lambert{kd};
  Mirror<kN> mirror{Spec(0.9f)};
  auto ct =
      testcases::cookTorrance(0.3f, 0.3f, MicrofacetG::Smith, FresnelTerm<kN>::dielectric(1.5f));
  Bsdf<kN> inner;
  inner.add(lambert, 0.3f);
  inner.add(mirror, 0.7f);
  Bsdf<kN> nested;
  nested.add(ct, 0.4f);
  nested.addAll(inner, 0.6f);
  Bsdf<kN> flat;
  flat.add(ct, 0.4f);
  flat.add(lambert, 0.6f * 0.3f);
  flat.add(mirror, 0.6f * 0.7f);
  EXPECT_EQ(nested.lobes(), flat.lobes());
  EXPECT_EQ(nested.lobes(), lambert.lobes() | mirror.lobes() | ct.lobes());
  Rng rng(33, 34);
  for (float cosTheta : testcases::samplingCosines()) {
    Vec3 wo = testcases::incident(cosTheta);
    for (int i = 0; i < 1000; ++i) {
      Vec3 wi = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
      EXPECT_FLOAT_EQ(nested.pdf(wo, wi), flat.pdf(wo, wi));
      // And the weights are the products: 0.4 ct + 0.18 lambert.
      float expected = 0.4f * ct.pdf(wo, wi) + 0.18f * lambert.pdf(wo, wi);
      EXPECT_NEAR(nested.pdf(wo, wi), expected, 1e-6f * expected + 1e-9f);
      Spec a = nested.evalCos(wo, wi), b = flat.evalCos(wo, wi);
      for (int c = 0; c < kN; ++c) EXPECT_FLOAT_EQ(a[c], b[c]);
      float uLobe = rng.nextFloat();
      Vec2 u{rng.nextFloat(), rng.nextFloat()};
      auto sn = nested.sample(wo, uLobe, u), sf = flat.sample(wo, uLobe, u);
      ASSERT_EQ(bool(sn), bool(sf));
      if (!sn) continue;
      EXPECT_EQ(sn->lobe, sf->lobe);
      EXPECT_EQ(sn->wi, sf->wi);
      for (int c = 0; c < kN; ++c) EXPECT_FLOAT_EQ(sn->weight[c], sf->weight[c]);
    }
  }
}

// Material flattens scene mixes: mix(mix(a, b, 0.3), c, 0.6) has components a 0.18,
// b 0.42, c 0.4. Each is compared with its own single-material Bsdf scaled by that weight.
TEST(BsdfMix, NestedMaterialMixFlattensToProductWeights) {
  auto doc = json::Document::parse(R"({
    "a": {"type": "lambert", "kd": 0.8},
    "b": {"type": "mirror", "reflectance": 0.9},
    "c": {"type": "cook_torrance", "roughness": 0.3},
    "inner": {"type": "mix", "materials": ["a", "b"], "weight": 0.3},
    "outer": {"type": "mix", "materials": ["inner", "c"], "weight": 0.6}
  })",
                                   "mix.json");
  std::vector<MaterialDescription> all = parseMaterials(doc->root());
  ASSERT_EQ(all.size(), 5u);
  RgbRepresentation repr;
  Wavelengths<3> wl = repr.sampleWavelengths(0.5f);
  auto single = [&](int i) { return Material<RgbRepresentation>(repr, all, i).bsdf(repr, wl, -1); };
  Bsdf<3> outer = Material<RgbRepresentation>(repr, all, 4).bsdf(repr, wl, -1);
  Bsdf<3> a = single(0), b = single(1), c = single(2);
  Bsdf<3> flat;
  flat.addAll(a, 0.6f * 0.3f);
  flat.addAll(b, 0.6f * 0.7f);
  flat.addAll(c, 0.4f);
  EXPECT_EQ(outer.lobes(), a.lobes() | b.lobes() | c.lobes());
  Rng rng(35, 36);
  for (float cosTheta : testcases::samplingCosines()) {
    Vec3 wo = testcases::incident(cosTheta);
    for (int i = 0; i < 500; ++i) {
      Vec3 wi = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
      EXPECT_NEAR(outer.pdf(wo, wi), 0.18f * a.pdf(wo, wi) + 0.4f * c.pdf(wo, wi), 1e-5f);
      EXPECT_NEAR(outer.pdf(wo, wi), flat.pdf(wo, wi), 1e-6f);
      Spec3 fo = outer.evalCos(wo, wi), ff = flat.evalCos(wo, wi);
      Spec3 fe = a.evalCos(wo, wi) * 0.18f + c.evalCos(wo, wi) * 0.4f;
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(fo[ch], ff[ch], 1e-6f * ff[ch] + 1e-9f);
        EXPECT_NEAR(fo[ch], fe[ch], 1e-5f * fe[ch] + 1e-9f);
      }
    }
    // The mirror is chosen with probability 0.42 and weighted by 1 / 0.42: its share of the
    // estimator is 0.42 r, r being the mirror's own (projected) reflectance.
    auto alone = b.sample(wo, 0.5f, {0.5f, 0.5f});
    ASSERT_TRUE(alone && alone->isDelta());
    const double r = alone->weight[0];
    EXPECT_NEAR(r, 0.9, 0.01);
    const int n = 100000;
    int mirrorSamples = 0;
    double mirrorWeight = 0.0;
    for (int i = 0; i < n; ++i) {
      auto s = outer.sample(wo, (i + 0.5f) / n, {rng.nextFloat(), rng.nextFloat()});
      if (s && s->isDelta()) ++mirrorSamples, mirrorWeight += s->weight[0];
    }
    EXPECT_NEAR(mirrorSamples / double(n), 0.42, 2.0 / n);
    EXPECT_NEAR(mirrorWeight / n, 0.42 * r, 2.0 * r / n + 1e-6);
  }
}

TEST(BsdfMix, MaterialRejectsMoreThanFourModels) {
  auto doc = json::Document::parse(R"({
    "a": {"type": "lambert", "kd": 0.5}, "b": {"type": "mirror"}, "c": {"type": "lambert", "kd": 0.2},
    "ab": {"type": "mix", "materials": ["a", "b"]},
    "abc": {"type": "mix", "materials": ["ab", "c"]},
    "five": {"type": "mix", "materials": ["abc", "ab"]}
  })",
                                   "mix.json");
  std::vector<MaterialDescription> all = parseMaterials(doc->root());
  RgbRepresentation repr;
  EXPECT_NO_THROW((void)Material<RgbRepresentation>(repr, all, 4));  // three models
  try {
    (void)Material<RgbRepresentation>(repr, all, 5);
    ADD_FAILURE() << "a mix of five models was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at most 4 models"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace prisme
