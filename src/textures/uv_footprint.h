#pragma once
// Where a texture is read: the hit's (u, v) and how fast it changes from one pixel to the next
// (du/dx, dv/dx along the image's x, du/dy, dv/dy along its y; zero when nobody computed them).
// Trilinear filtering turns these into the width of the lookup in texels; the other filters
// read uv only.
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace prisme {

struct UvFootprint {
  Vec2 uv{0.0f};
  Vec2 duvdx{0.0f}, duvdy{0.0f};

  UvFootprint() = default;
  // A bare (u, v): a lookup with no footprint, level 0.
  UvFootprint(Vec2 at) : uv(at) {}  // NOLINT: a (u, v) converts implicitly, as before
  UvFootprint(float u, float v) : uv(u, v) {}
  UvFootprint(Vec2 at, Vec2 dx, Vec2 dy) : uv(at), duvdx(dx), duvdy(dy) {}

  // The lookup's width in level-0 texels of a width x height image behind a mapping that
  // scales (u, v) by `scale`: pbrt-v3's MIPMap::Lookup width, twice the largest change of a
  // texture coordinate per pixel (Pharr, Jakob, Humphreys, "Physically Based Rendering",
  // 3rd ed., section 10.4.3), measured along each axis in that axis's texels.
  float texels(Vec2 scale, int width, int height) const {
    const float su = std::abs(scale.x) * static_cast<float>(width);
    const float sv = std::abs(scale.y) * static_cast<float>(height);
    const float du = std::max(std::abs(duvdx.x), std::abs(duvdy.x)) * su;
    const float dv = std::max(std::abs(duvdx.y), std::abs(duvdy.y)) * sv;
    return 2.0f * std::max(du, dv);
  }
};

}  // namespace prisme
