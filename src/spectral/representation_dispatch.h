#pragma once
// The one place where a representation is chosen by name and the renderer template is
// instantiated for it. Everything downstream is generic over the Representation concept.
#include <string>
#include <string_view>

#include "core/error.h"
#include "spectral/bins_representation.h"
#include "spectral/hero_representation.h"
#include "spectral/meyer_representation.h"
#include "spectral/rgb_representation.h"

namespace prisme {

struct RepresentationSpec {
  enum class Kind { Rgb, Meyer, Hero, Full };
  Kind kind = Kind::Rgb;
  int heroCount = 4;  // hero:N, 1..16
  double step = 5.0;  // full:STEP in nm, 1..100
  bool uv = false;    // full: start at 300 nm instead of 360 nm (scenes with UV light)

  // "rgb", "meyer", "hero", "hero:N", "full", "full:STEP"; throws prisme::Error otherwise.
  static RepresentationSpec parse(std::string_view text);
  std::string name() const;
};

// Calls f(representation) with the concrete representation object.
template <class F>
decltype(auto) withRepresentation(const RepresentationSpec& spec, F&& f) {
  using K = RepresentationSpec::Kind;
  switch (spec.kind) {
    case K::Rgb:
      return f(RgbRepresentation{});
    case K::Meyer:
      return f(MeyerRepresentation{});
    case K::Hero:
      if (spec.heroCount <= 1) return f(HeroRepresentation<1>(spec.heroCount));
      if (spec.heroCount <= 2) return f(HeroRepresentation<2>(spec.heroCount));
      if (spec.heroCount <= 4) return f(HeroRepresentation<4>(spec.heroCount));
      if (spec.heroCount <= 8) return f(HeroRepresentation<8>(spec.heroCount));
      return f(HeroRepresentation<16>(spec.heroCount));
    case K::Full:
      break;
  }
  double lo = spec.uv ? kLambdaMinUv : kLambdaMin;
  int bins = binCount(spec.step, lo, kLambdaMax);
  // Capacities sized so the common steps waste no channel: full:20 (25 -> 28), full:10 (48),
  // full:5 (95 -> 96), full:5 with UV (107 -> 128), full:2 (236 -> 256), full:1 (531 -> 544).
  if (bins <= 28) return f(BinsRepresentation<28>(spec.step, lo));
  if (bins <= 48) return f(BinsRepresentation<48>(spec.step, lo));
  if (bins <= 96) return f(BinsRepresentation<96>(spec.step, lo));
  if (bins <= 128) return f(BinsRepresentation<128>(spec.step, lo));
  if (bins <= 256) return f(BinsRepresentation<256>(spec.step, lo));
  return f(BinsRepresentation<544>(spec.step, lo));
}

}  // namespace prisme
