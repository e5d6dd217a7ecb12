#pragma once
// A reflectance image for material parameters: linear Rec.709 texels in [0, 1], each also
// turned once into the Jakob-Hanika sigmoid of its albedo (the curve RgbAlbedoCurve gives the
// same RGB), with a MIP pyramid of box-filtered levels.
//
// Layout and filtering: textures/texel_taps.h.
//
// Memory: 28 bytes per texel (the RGB, 12 bytes, which the rgb representation uses as it is;
// the sigmoid, 16 bytes, which every spectral representation evaluates), times 4/3 for the
// pyramid when one is built. An image that would take more than the tile cache's budget is
// tiled instead (tiled(), textures/tiled_texels.h): level 0 and the pyramid's levels above
// kResidentShare of the budget are made a tile at a time on demand, the coarser ones are held
// whole; the texels read are the same bit for bit. rgb() and spectrum() read either.
//
// Spectral filtering: a lookup returns up to four texels with weights; the material evaluates
// each texel's sigmoid at the path's wavelengths and sums the weighted reflectances. That is
// linear in reflectance, so the filtered value is exactly the weighted mean of the texels'
// spectra (interpolating the sigmoid coefficients instead would give a curve that is no mean
// of anything). The coarser MIP levels cannot be exact this way: a level's texel is the
// sigmoid fitted to the mean RGB of its block, which has the block's mean colour under D65
// (the RGB of a spectrum is linear in it) but not its mean spectrum.
#include <cstddef>
#include <memory>
#include <vector>

#include "core/math.h"
#include "lights/environment_map.h"
#include "textures/texel_taps.h"
#include "textures/tiled_texels.h"

namespace prisme {

// The sigmoid of an albedo in [0, 1]^3 in TexelSpectrum's centred variable (scale 1); greys
// are exactly constant, as for RgbAlbedoCurve.
TexelSpectrum albedoTexel(const Vec3& rgb);

class TextureImage {
 public:
  struct Level {
    int width = 0, height = 0;
    std::vector<Vec3> rgb;  // empty in a tiled level
    std::vector<TexelSpectrum> spectra;
  };
  // A tiled image holds whole the levels that take at most this share of the budget.
  static constexpr size_t kResidentShare = 16;
  // Texels per strip of the tiled image's pass over its file.
  static constexpr int kStripTexels = 1 << 18;

  // `rgb`: width * height texels, bottom row first, finite (the reader refuses others; here
  // they are a logic error). Values outside [0, 1] are clamped, as an albedo must be; the
  // number clamped is kept. `pyramid`: also build the coarser levels down to 1 x 1.
  TextureImage(int width, int height, std::vector<Vec3> rgb, bool pyramid);
  // The image of `file` times `scale`, tiled, its statistics taken in one pass over the file
  // in bounded memory; null with `nonFinite` set when texels are not finite (the caller
  // refuses the file). Throws prisme::Error when the pixels cannot be read.
  static std::shared_ptr<const TextureImage> tiled(std::shared_ptr<const TexelFile> file,
                                                   Vec3 scale, bool pyramid, size_t& nonFinite);
  // What the resident image of width x height texels takes (bytes() once built).
  static size_t residentBytes(int width, int height, bool pyramid);

  int levels() const { return static_cast<int>(levels_.size()); }
  const Level& level(int i) const { return levels_[static_cast<size_t>(i)]; }
  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  size_t clampedTexels() const { return clamped_; }
  // The largest reflectance any texel reaches at any wavelength, and the same per wavelength
  // (every kEnvelopeStepNm from kLambdaMinUv to kLambdaMax): what bounds kd + ks.
  static constexpr double kEnvelopeStepNm = 5.0;
  double maxReflectance() const { return maxReflectance_; }
  const std::vector<double>& envelopeNm() const { return envelopeNm_; }
  const std::vector<double>& envelope() const { return envelope_; }
  Vec3 meanRgb() const { return mean_; }
  // Resident bytes (a tiled image's coarse levels only; its tiles count in TileCache).
  size_t bytes() const;
  bool tiled() const { return tiledLevels_ > 0; }
  int tiledLevels() const { return tiledLevels_; }

  // Texel `texel` (its index in the level) of `level`, from the resident arrays or the tiles.
  Vec3 rgb(int level, int texel) const {
    if (level < tiledLevels_) {
      int at = 0;
      TilePtr t = tiles_->tileOf(level, texel, at);
      return t->rgb[static_cast<size_t>(at)];
    }
    return levels_[static_cast<size_t>(level)].rgb[static_cast<size_t>(texel)];
  }
  TexelSpectrum spectrum(int level, int texel) const {
    if (level < tiledLevels_) {
      int at = 0;
      TilePtr t = tiles_->tileOf(level, texel, at);
      return t->spectra[static_cast<size_t>(at)];
    }
    return levels_[static_cast<size_t>(level)].spectra[static_cast<size_t>(texel)];
  }

  // (u, v) in texture space. `footprint`: the lookup's width in level-0 texels (trilinear
  // chooses its two levels from it; 0 reads level 0).
  TexelTaps lookup(Vec2 uv, TextureWrap wrap, TextureFilter filter, float footprint = 0.0f) const;
  // One level only, appended to `taps` with their weights times `scale` (trilinear blends two).
  void bilinear(int level, Vec2 uv, TextureWrap wrap, float scale, TexelTaps& taps) const;
  void nearest(int level, Vec2 uv, TextureWrap wrap, TexelTaps& taps) const;

 private:
  TextureImage() = default;
  void computeBounds(const std::vector<Vec3>& rgb, const std::vector<TexelSpectrum>& spectra);

  std::vector<Level> levels_;
  std::shared_ptr<const TiledTexels> tiles_;
  int tiledLevels_ = 0;
  size_t clamped_ = 0;
  double maxReflectance_ = 0.0;
  std::vector<double> envelopeNm_, envelope_;
  Vec3 mean_{0.0f};
};

}  // namespace prisme
