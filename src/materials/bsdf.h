#pragma once
// The one BSDF interface every integrator uses, in the local shading frame (z = shading
// normal). evalCos includes the cosine factor |cos θi|; sample returns the weight
// f·|cos θi|/pdf directly so integrators never divide by a delta pdf. Delta lobes are
// flagged and give 0 from evalCos and pdf (only sample() reaches them).
//
// A Bsdf is built per hit by its material, with the parameters already turned into the
// representation's channel values, so the reflection maths never sees wavelengths. It is a
// weighted sum of up to four models (a mix, possibly nested, is flattened): the lecture's
// "sum of terms" is one material.
#include <array>
#include <new>
#include <optional>
#include <type_traits>
#include <variant>

#include "materials/bsdf_sample.h"
#include "materials/models/blinn_phong.h"
#include "materials/models/conductor.h"
#include "materials/models/cook_torrance.h"
#include "materials/models/dielectric.h"
#include "materials/models/lambert.h"
#include "materials/models/mirror.h"
#include "materials/models/phong_classic.h"
#include "materials/models/phong_normalised.h"
#include "materials/models/rough_dielectric.h"
#include "materials/models/ward.h"

namespace prisme {

template <int N>
using BsdfModel = std::variant<std::monostate, models::Lambert<N>, models::PhongNormalised<N>,
                               models::PhongClassic<N>, models::BlinnPhong<N>, models::Mirror<N>,
                               models::Dielectric<N>, models::Conductor<N>, models::CookTorrance<N>,
                               models::Ward<N>, models::RoughDielectric<N>>;

template <int N>
class Bsdf {
 public:
  using Spectrum = SampledSpectrum<N>;
  static constexpr int kMaxComponents = 4;
  // A smooth dielectric has two delta lobes (reflection and refraction), every other
  // model at most one.
  static constexpr int kMaxDeltaLobes = 2 * kMaxComponents;

  Bsdf() = default;
  template <class Model>
  explicit Bsdf(const Model& m) {
    add(m, 1.0f);
  }

  template <class Model>
  void add(const Model& m, float weight) {
    if (Model* slot = emplace<Model>(weight)) *slot = m;
    updateLobes();
  }
  // Constructs a component in place (no copy of its spectra), or returns nullptr when full
  // or the weight is zero; call updateLobes() once the components are filled in.
  template <class Model>
  Model* emplace(float weight) {
    if (count_ == kMaxComponents || !(weight > 0.0f)) return nullptr;
    weights_[count_] = weight;
    BsdfModel<N>* slot = new (&components_[count_++].model) BsdfModel<N>(std::in_place_type<Model>);
    return std::get_if<Model>(slot);
  }
  void updateLobes() {
    lobes_ = kLobeNone;
    for (int i = 0; i < count_; ++i) {
      componentLobes_[i] = kLobeNone;
      std::visit(
          [&](const auto& m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
              componentLobes_[i] = m.lobes();
          },
          components_[i].model);
      lobes_ |= componentLobes_[i];
    }
    // The integrator leaves a transmissive BSDF's frame as the geometry has it (glass must
    // know inside from outside), so a one-sided component mixed with one (a Lambert or
    // mirror layer over glass) would see the back side as black: it is mirrored through
    // the tangent plane there instead, as the integrator does for a one-sided BSDF alone.
    for (int i = 0; i < count_; ++i)
      mirrorsBackSide_[i] = isTwoSided() && !(componentLobes_[i] & kLobeTransmission);
  }
  // Appends another BSDF's components scaled by `weight` (mixes).
  void addAll(const Bsdf& other, float weight) {
    for (int i = 0; i < other.count_; ++i)
      std::visit(
          [&](const auto& m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
              add(m, weight * other.weights_[i]);
          },
          other.components_[i].model);
  }

  uint32_t lobes() const { return lobes_; }
  bool hasNonDeltaLobes() const { return (lobes_ & (kLobeDiffuse | kLobeGlossy)) != 0; }
  // Transmissive BSDFs see both sides of the surface; the others are one-sided and the
  // integrator turns the shading frame towards the viewer.
  bool isTwoSided() const { return (lobes_ & kLobeTransmission) != 0; }
  // Whether sample() reads its uLobe: a mix picks a component with it and some models a lobe;
  // a lone Lambert, mirror or conductor does not, and the integrator then draws no number.
  bool readsLobeNumber() const {
    if (count_ != 1) return count_ > 1;
    return std::visit(
        [](const auto& m) {
          using M = std::decay_t<decltype(m)>;
          if constexpr (requires { M::kReadsLobeNumber; })
            return M::kReadsLobeNumber;
          else
            return true;
        },
        components_[0].model);
  }

  Spectrum evalCos(const Vec3& wo, const Vec3& wi) const {
    if (count_ == 1 && weights_[0] == 1.0f) {
      // The common single-model material: no accumulation pass over the channels.
      return std::visit(
          [&](const auto& m) -> Spectrum {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
              return Spectrum(0.0f);
            else
              return m.evalCos(wo, wi);
          },
          components_[0].model);
    }
    Spectrum f(0.0f);
    for (int i = 0; i < count_; ++i)
      std::visit(
          [&](const auto& m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
              f += (mirrored(i, wo) ? m.evalCos(flipZ(wo), flipZ(wi)) : m.evalCos(wo, wi)) *
                   weights_[i];
          },
          components_[i].model);
    return f;
  }

  // The density of sample()'s non-delta directions: Σ (w_i / Σw) pdf_i. A component without
  // diffuse or glossy lobes contributes none, whatever its model's pdf() says (Lambert with
  // kd = 0 samples nothing but would report cos θ/π).
  float pdf(const Vec3& wo, const Vec3& wi) const {
    float p = 0.0f, total = 0.0f;
    for (int i = 0; i < count_; ++i) total += weights_[i];
    for (int i = 0; i < count_; ++i)
      if (componentLobes_[i] & (kLobeDiffuse | kLobeGlossy))
        std::visit(
            [&](const auto& m) {
              if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
                p += (mirrored(i, wo) ? m.pdf(flipZ(wo), flipZ(wi)) : m.pdf(wo, wi)) *
                     (weights_[i] / total);
            },
            components_[i].model);
    return p;
  }

  // Every delta lobe at `wo`, each weighted by its component's weight (mix weights
  // multiply), written to `out`; returns how many. The integrator then follows all of
  // them instead of sampling one (Whitted ray tracing). Models without delta lobes list none.
  int deltaLobes(const Vec3& wo, DeltaLobe<N> (&out)[kMaxDeltaLobes]) const {
    int n = 0;
    for (int i = 0; i < count_; ++i) {
      if (!(componentLobes_[i] & kLobeSpecular)) continue;
      std::visit(
          [&](const auto& m) {
            if constexpr (requires { m.deltaLobes(wo, out); }) {
              const bool flip = mirrored(i, wo);
              int added = m.deltaLobes(flip ? flipZ(wo) : wo, out + n);
              for (int j = n; j < n + added; ++j) {
                out[j].weight *= weights_[i];
                if (flip) out[j].wi = flipZ(out[j].wi);
              }
              n += added;
            }
          },
          components_[i].model);
    }
    return n;
  }

  // A component is chosen with probability proportional to its weight; `uLobe` is reused
  // (rescaled) for the component's own lobe choice.
  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 u) const {
    if (count_ == 0) return std::nullopt;
    if (count_ == 1) return sampleOne(0, wo, uLobe, u);
    float total = 0.0f;
    for (int i = 0; i < count_; ++i) total += weights_[i];
    float x = uLobe * total;
    int c = 0;
    while (c + 1 < count_ && x >= weights_[c]) x -= weights_[c++];
    float select = weights_[c] / total;
    auto s = sampleOne(c, wo, std::min(x / weights_[c], 0x1.fffffep-1f), u);
    if (!s) return std::nullopt;
    if (s->isDelta()) {
      // The other components have no density at a delta direction: weight / selection.
      s->weight = s->weight / select;  // already carries weights_[c]
      s->pdf *= select;
      return s;
    }
    // A non-delta direction may also be produced by the other components: full MIS sum.
    s->pdf = pdf(wo, s->wi);
    if (!(s->pdf > 0.0f)) return std::nullopt;
    s->weight = evalCos(wo, s->wi) / s->pdf;
    return s;
  }

 private:
  bool mirrored(int i, const Vec3& wo) const { return mirrorsBackSide_[i] && wo.z < 0.0f; }
  static Vec3 flipZ(Vec3 v) {
    v.z = -v.z;
    return v;
  }

  std::optional<BsdfSample<N>> sampleOne(int i, const Vec3& wo, float uLobe, Vec2 u) const {
    return std::visit(
        [&](const auto& m) -> std::optional<BsdfSample<N>> {
          if constexpr (std::is_same_v<std::decay_t<decltype(m)>, std::monostate>) {
            return std::nullopt;
          } else {
            if (mirrored(i, wo)) {
              // One-sided models have no eta ratio: only the direction is mirrored back.
              auto s = m.sample(flipZ(wo), uLobe, u);
              if (s) {
                s->wi = flipZ(s->wi);
                if (weights_[i] != 1.0f) s->weight *= weights_[i];
              }
              return s;
            }
            auto s = m.sample(wo, uLobe, u);
            if (s) {
              if (weights_[i] != 1.0f) s->weight *= weights_[i];
              if constexpr (requires { m.etaRatio(wo, s->wi); }) s->eta = m.etaRatio(wo, s->wi);
            }
            return s;
          }
        },
        components_[i].model);
  }

  // Uninitialised storage: a Bsdf<96> is ~6 KB and zero-filling it on every hit was a
  // measurable share of full:5's time. Only the first count_ slots are ever read.
  struct Slot {
    Slot() {}
    union {
      BsdfModel<N> model;
    };
    const BsdfModel<N>& get() const { return model; }
    operator const BsdfModel<N>&() const { return model; }
  };
  static_assert(std::is_trivially_copyable_v<BsdfModel<N>> &&
                std::is_trivially_destructible_v<BsdfModel<N>>);
  std::array<Slot, kMaxComponents> components_;
  std::array<float, kMaxComponents> weights_{};
  std::array<uint32_t, kMaxComponents> componentLobes_{};  // set by updateLobes()
  std::array<bool, kMaxComponents> mirrorsBackSide_{};     // likewise
  int count_ = 0;
  uint32_t lobes_ = kLobeNone;
};

}  // namespace prisme
