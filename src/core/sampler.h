#pragma once
// The random numbers of one camera sample: sample `index` of pixel `pixel` under `seed`.
//
// Every number is addressed by a dimension (below), never drawn in sequence, so a value
// depends only on (seed, pixel, index, dimension): images are bit-identical whatever the
// thread count, the pass boundaries or a resumed render, and a use that is skipped (no
// mix at this vertex, a delta lobe) does not shift the numbers of the uses after it.
//
// Two kinds:
// - sobol (the default): Owen-scrambled Sobol points, padded. Each dimension (1D or 2D)
//   takes the first one or two Sobol dimensions at the sample index shuffled by a nested
//   uniform scramble (Burley 2020), with shuffle and scramble seeds hashed from
//   (seed, pixel, dimension). The samples of one pixel are stratified in every dimension
//   (the first 2^k form a (0,k,2)-net in each 2D one); the shuffles decorrelate
//   dimensions and pixels. pbrt-v4 calls this layout PaddedSobolSampler.
// - independent: a hash of (seed, pixel, index, dimension), uniform and independent.
//
// Dimensions, one per use (sample_dim below):
//   0              wavelength (1D): the hero wavelength, the representation's jitter
//   1              film position in the pixel (2D), warped by the pixel filter
//   2              lens position (2D): the point on a thin lens (unused by a pinhole)
//   per bounce d, key sample_dim::bounce(d, use, i):
//     MixLeaf         (1D) which leaf of a mix with a fluorescent layer shades the hit
//     Dispersion      (1D) which wavelength continues through a dispersive refraction
//     LightChoice     (1D) which light next-event estimation samples
//     LightPosition   (2D) the point on that light
//     LightComponent  (1D) the triangle of a mesh light / the light's discrete choice
//     Lobe            (1D) which BSDF lobe is sampled (drawn only where there is a choice)
//     Direction       (2D) the sampled direction within the lobe
//     Roulette        (1D) Russian roulette
//     Excitation      (2D, i = hero channel) the excitation wavelength of a fluorescent hit
//     LocalLight      (2D and 1D, i = light * 4 + corner) the local model's sample of each
//                     light, at the hit (corner 0) or at a Gouraud triangle's corners
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/math.h"
#include "core/rng.h"
#include "core/sobol.h"

namespace prisme {

enum class SamplerKind { Sobol, Independent };

inline std::string_view samplerName(SamplerKind k) {
  return k == SamplerKind::Sobol ? "sobol" : "independent";
}
inline std::optional<SamplerKind> parseSamplerKind(std::string_view name) {
  if (name == "sobol") return SamplerKind::Sobol;
  if (name == "independent") return SamplerKind::Independent;
  return std::nullopt;
}
inline constexpr const char* kSamplerNames = "sobol, independent";

namespace sample_dim {
inline constexpr uint32_t kWavelength = 0, kFilm = 1, kLens = 2;
enum class Use : uint32_t {
  MixLeaf,
  Dispersion,
  LightChoice,
  LightPosition,
  LightComponent,
  Lobe,
  Direction,
  Roulette,
  Excitation,
  LocalLightPosition,
  LocalLightComponent,
};
// Distinct for every (depth, use, index) with index < 4096: the key only seeds hashes.
constexpr uint32_t bounce(int depth, Use use, int index = 0) {
  return 16u + ((static_cast<uint32_t>(depth) * 16u + static_cast<uint32_t>(use)) << 12) +
         static_cast<uint32_t>(index);
}
}  // namespace sample_dim

class Sampler {
 public:
  Sampler(SamplerKind kind, uint64_t seed, uint64_t pixel, uint32_t index)
      : kind_(kind),
        pixelKey_(hashMix(hashMix(seed), pixel)),
        index_(index),
        reversedIndex_(sobol::reverseBits(index)) {}

  float get1D(uint32_t dim) const {
    uint64_t k = hashMix(pixelKey_, dim);
    if (kind_ == SamplerKind::Independent)
      return sobol::toUnitFloat(static_cast<uint32_t>(hashMix(k, index_)));
    // owenScramble(dimension0(i)) = reverseBits(laineKarras(i)), i the shuffled index.
    uint32_t i = shuffledIndex(static_cast<uint32_t>(k));
    return sobol::toUnitFloat(
        sobol::reverseBits(sobol::laineKarrasPermutation(i, static_cast<uint32_t>(k >> 32))));
  }

  Vec2 get2D(uint32_t dim) const {
    uint64_t k = hashMix(pixelKey_, dim);
    if (kind_ == SamplerKind::Independent) {
      uint64_t h = hashMix(k, index_);
      return Vec2(sobol::toUnitFloat(static_cast<uint32_t>(h)),
                  sobol::toUnitFloat(static_cast<uint32_t>(h >> 32)));
    }
    uint32_t i = shuffledIndex(static_cast<uint32_t>(k));
    uint32_t seedY = static_cast<uint32_t>(hashMix(k));
    return Vec2(sobol::toUnitFloat(sobol::reverseBits(
                    sobol::laineKarrasPermutation(i, static_cast<uint32_t>(k >> 32)))),
                // owenScramble(dimension1(i)) without its first bit reversal.
                sobol::toUnitFloat(sobol::reverseBits(
                    sobol::laineKarrasPermutation(sobol::reversedDimension1(i), seedY))));
  }

  SamplerKind kind() const { return kind_; }

 private:
  // The nested uniform scramble of the sample index (Burley 2020, section 4): a permutation
  // that maps every aligned block of 2^k indices onto an aligned block, so the pixel's
  // first 2^k samples stay a net.
  uint32_t shuffledIndex(uint32_t seed) const {
    return sobol::reverseBits(sobol::laineKarrasPermutation(reversedIndex_, seed));
  }

  SamplerKind kind_;
  uint64_t pixelKey_;  // chained hashes (never one hash of several fields): keys never collide
  uint32_t index_, reversedIndex_;
};

}  // namespace prisme
