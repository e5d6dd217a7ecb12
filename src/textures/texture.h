#pragma once
// A textured reflectance as the scene describes it, independent of the representation:
// an RGB image (TextureImage), a spectral one (SpectralImage) or a procedural checkerboard of two
// spectra, each behind a (u, v) mapping. TextureParam binds one to a representation.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/math.h"
#include "spectral/spectral_curve.h"
#include "textures/spectral_image.h"
#include "textures/texture_image.h"
#include "textures/uv_footprint.h"

namespace prisme {

// (u, v) -> (u su + ou, v sv + ov): "uv_scale" and "uv_offset".
struct TextureMapping {
  Vec2 scale{1.0f}, offset{0.0f};
  Vec2 operator()(Vec2 uv) const { return uv * scale + offset; }
};

struct SpectrumTexture {
  enum class Kind { Image, Checkerboard, SpectralImage };
  Kind kind = Kind::Image;
  TextureMapping mapping;
  // Image: texels already multiplied by "scale" and clamped to [0, 1].
  std::shared_ptr<const TextureImage> image;
  // SpectralImage: samples already multiplied by "scale", each in [0, 1] (the reader refuses
  // others). `wrap` and `filter` apply to it as to an image.
  std::shared_ptr<const SpectralImage> spectral;
  TextureWrap wrap = TextureWrap::Repeat;
  TextureFilter filter = TextureFilter::Bilinear;
  // Checkerboard (pbrt-v4's): `a` where floor(s) + floor(t) is even, `b` where it is odd.
  CurvePtr a, b;
  // An index of refraction (a conductor's eta or k) is not bounded by 1: its image holds
  // the texels divided by valueScale (twice the largest channel, so each is at most 1/2 and
  // none is clamped) and a lookup is multiplied by it. 1 for reflectances.
  float valueScale = 1.0f;

  // The lookup's width in level-0 texels of `image` (a TextureImage or a SpectralImage):
  // only trilinear filtering reads one, the others cost nothing.
  template <class Image>
  float footprint(const UvFootprint& at, const Image& image) const {
    if (filter != TextureFilter::Trilinear) return 0.0f;
    return at.texels(mapping.scale, image.width(), image.height());
  }
  // True when a lookup reads the footprint (UvFootprint's derivatives).
  bool filtersByFootprint() const {
    return kind != Kind::Checkerboard && filter == TextureFilter::Trilinear;
  }

  // The largest reflectance at any (u, v) and wavelength.
  double maxReflectance() const {
    if (kind == Kind::Image) return image->maxReflectance();
    if (kind == Kind::SpectralImage) return spectral->maxReflectance();
    return std::max(a->maxValue(), b->maxValue());
  }
  // The largest reflectance at any (u, v) per wavelength, what bounds kd + ks: a checkerboard's
  // exactly (the larger square at each 1 nm), an image's at TextureImage::kEnvelopeStepNm, a
  // spectral image's exactly (the largest sample at each of its wavelengths).
  CurvePtr upperEnvelope() const {
    std::vector<double> nm, value;
    if (kind == Kind::SpectralImage) {
      nm = spectral->wavelengths();
      value = spectral->envelope();
    } else if (kind == Kind::Image) {
      nm = image->envelopeNm();
      value = image->envelope();
    } else {
      for (double x = kLambdaMinUv; x <= kLambdaMax; x += 1.0) {
        nm.push_back(x);
        value.push_back(std::max(a->eval(x), b->eval(x)));
      }
    }
    return std::make_shared<PiecewiseLinearCurve>(std::move(nm), std::move(value),
                                                  "texture upper envelope");
  }
};
using TexturePtr = std::shared_ptr<const SpectrumTexture>;

// Which square of the checkerboard (s, t) is on: 0 for `a`, 1 for `b`. Non-finite
// coordinates give `b`.
inline int checkerSquare(Vec2 st) {
  double sum = std::floor(static_cast<double>(st.x)) + std::floor(static_cast<double>(st.y));
  return std::fmod(sum, 2.0) == 0.0 ? 0 : 1;
}

}  // namespace prisme
