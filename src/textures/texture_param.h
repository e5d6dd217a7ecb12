#pragma once
// A texture bound to one representation: the reflectance at a hit's (u, v) at the path's
// wavelengths.
//
// Every spectral representation evaluates the filtered texels' sigmoids at the wavelengths
// its channels carry: hero at the path's, meyer and full at their fixed sample wavelengths.
// That is what their project() does for any smooth curve (point sampling; full averages over
// a bin only curves with knots finer than its bins, which a sigmoid has not), so a constant
// texture gives the values of the constant colour, and it costs 4 sigmoid evaluations per
// tap and channel instead of a projection stored per texel and channel (full:5 would need
// 96 floats a texel). rgb uses the texel's RGB as it is, as it does for an RGB constant.
// Spectral images: SpectralTexelParam, each representation's project() of the texel's curve.
#include <type_traits>

#include "spectral/rgb_representation.h"
#include "spectral/spectrum_param.h"
#include "textures/spectral_texel_param.h"
#include "textures/texture.h"

namespace prisme {

template <class R>
class TextureParam {
 public:
  using Spectrum = typename R::Spectrum;

  TextureParam() = default;
  // `role`: what the checkerboard's spectra are (an index of refraction is Unbounded).
  TextureParam(const R& repr, TexturePtr texture, CurveRole role = CurveRole::Reflectance)
      : texture_(std::move(texture)) {
    if (texture_ && texture_->kind == SpectrumTexture::Kind::Checkerboard) {
      a_ = SpectrumParam<R>(repr, texture_->a, role);
      b_ = SpectrumParam<R>(repr, texture_->b, role);
    }
    if (texture_ && texture_->kind == SpectrumTexture::Kind::SpectralImage)
      spectral_ = SpectralTexelParam<R>(repr, *texture_->spectral);
  }

  bool valid() const { return texture_ != nullptr; }

  // `at`: the hit's uv and, for trilinear filtering, its change per pixel.
  Spectrum operator()(const R& repr, const UvFootprint& at,
                      const Wavelengths<R::kCapacity>& wl) const {
    const SpectrumTexture& t = *texture_;
    Vec2 st = t.mapping(at.uv);
    if (t.kind == SpectrumTexture::Kind::Checkerboard)
      return checkerSquare(st) == 0 ? Spectrum(a_(repr, wl)) : Spectrum(b_(repr, wl));
    if (t.kind == SpectrumTexture::Kind::SpectralImage)
      return spectral_(*t.spectral,
                       t.spectral->lookup(st, t.wrap, t.filter, t.footprint(at, *t.spectral)), wl);
    const TextureImage& image = *t.image;
    TexelTaps taps = image.lookup(st, t.wrap, t.filter, t.footprint(at, image));
    Spectrum out(0.0f);
    for (int i = 0; i < taps.count; ++i) {
      const float w = taps.weight[i];
      if constexpr (std::is_same_v<R, RgbRepresentation>) {
        const Vec3 c = image.rgb(taps.level[i], taps.texel[i]);
        out[0] += w * c.x;
        out[1] += w * c.y;
        out[2] += w * c.z;
      } else {
        const TexelSpectrum s = image.spectrum(taps.level[i], taps.texel[i]);
        for (int j = 0; j < R::kCapacity; ++j) out[j] += w * s.eval(wl.nm[j]);
      }
    }
    if (t.valueScale != 1.0f) out *= t.valueScale;
    return out;
  }

 private:
  TexturePtr texture_;
  SpectrumParam<R> a_, b_;
  SpectralTexelParam<R> spectral_;
};

}  // namespace prisme
