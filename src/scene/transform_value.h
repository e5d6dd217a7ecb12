#pragma once
// Geometric values of a scene file: vectors given as bare arrays (list elements, where
// ObjectReader::vec3 does not apply) and "transform" lists turned into one matrix.
#include <string_view>

#include "core/math.h"
#include "scene/json.h"

namespace prisme {

// An array of 3 finite numbers that fit a float; `what` names it in messages.
Vec3 parseVec3(const json::Value& value, std::string_view what);

// A list of {"translate": [x,y,z]}, {"rotate": {"axis": [x,y,z], "angle": degrees}},
// {"scale": s | [sx,sy,sz]} and {"matrix": [16 numbers, row-major]} steps. The first step
// listed is applied to the shape first, so [translate, rotate] moves the shape and then
// rotates it about the origin. Throws a located Error for a malformed step, a zero axis, a
// zero scale, a non-affine or singular matrix.
Mat4 parseTransform(const json::Value& value);

// Rotations, mirrors and uniform scales keep a sphere a sphere. Returns the scale factor
// (> 0) when the linear part of `m` is such a similarity, 0 otherwise.
float similarityScale(const Mat4& m);

}  // namespace prisme
