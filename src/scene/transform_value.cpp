#include "scene/transform_value.h"

#include <cfloat>
#include <cmath>
#include <sstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/format.h"
#include "scene/json_reader.h"

namespace prisme {
namespace {

float finiteFloat(const json::Value& v, std::string_view what) {
  double x = v.asNumber();
  if (!(std::abs(x) <= FLT_MAX))
    throw v.error("expected a number within float range for " + std::string(what) + ", found " +
                  formatNumber(x));
  return static_cast<float>(x);
}

// Relative, so that a scene in millimetres and one in metres are judged alike.
bool nearlySingular(const Mat3& m) {
  float norm = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  float det = glm::determinant(m);
  return !std::isfinite(det) || !(std::abs(det) > 1e-6f * norm * norm * norm);
}

Mat4 parseStep(const json::Value& step, size_t index) {
  std::string what = "transform step " + std::to_string(index);
  json::ObjectReader r(step, what);
  for (const char* key : {"translate", "rotate", "scale", "matrix"}) r.optional(key);
  r.finish();
  // finish() has accepted every member, so each is a step kind; more than one would leave
  // their order unclear.
  if (step.size() == 0)
    throw step.error(what + " needs one of 'translate', 'rotate', 'scale', 'matrix'");
  const json::Member& first = step.members()[0];
  if (step.size() > 1)
    throw step.keyError(step.members()[1].key,
                        what + " has both '" + first.key + "' and '" + step.members()[1].key +
                            "'; write each step as its own object, in the order applied");
  const json::Value& v = first.value;
  std::string_view k = first.key;

  if (k == "translate") return glm::translate(Mat4(1.0f), parseVec3(v, "translate"));
  if (k == "rotate") {
    json::ObjectReader rot(v, "rotate");
    rot.optional("axis");
    rot.optional("angle");
    rot.finish();
    rot.required("axis");
    Vec3 axis = rot.direction("axis", Vec3(0.0f));
    double degrees = rot.requiredNumber("angle");
    if (!std::isfinite(degrees)) throw v.find("angle")->error("rotation angle must be finite");
    // Reduced exactly to one turn first: 1e300 degrees is a rotation like any other, while its
    // radians as a float would be infinite.
    return glm::rotate(Mat4(1.0f), static_cast<float>(glm::radians(std::fmod(degrees, 360.0))),
                       axis);
  }
  if (k == "scale") {
    Vec3 s = v.isNumber() ? Vec3(finiteFloat(v, "scale")) : parseVec3(v, "scale");
    for (int i = 0; i < 3; ++i)
      if (s[i] == 0.0f)
        throw v.error("scale " + formatNumber(s[i]) +
                      " flattens the shape to zero thickness (the transform would be singular)");
    return glm::scale(Mat4(1.0f), s);
  }
  if (!v.isArray() || v.size() != 16)
    throw v.error("expected an array of 16 numbers (a 4x4 matrix, row by row) for 'matrix'");
  Mat4 m(0.0f);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      m[col][row] = finiteFloat(v[4 * row + col], "matrix");  // glm is column-major
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    throw v[12].error("the last row of 'matrix' must be 0 0 0 1: shapes take affine transforms");
  if (nearlySingular(Mat3(m))) throw v.error("'matrix' is singular (its determinant is ~0)");
  return m;
}

}  // namespace

Vec3 parseVec3(const json::Value& value, std::string_view what) {
  if (!value.isArray() || value.size() != 3)
    throw value.error("expected an array of 3 numbers for " + std::string(what) + ", found " +
                      (value.isArray() ? "an array of " + std::to_string(value.size()) + " elements"
                                       : std::string(json::describe(value.type()))));
  return Vec3(finiteFloat(value[0], what), finiteFloat(value[1], what),
              finiteFloat(value[2], what));
}

Mat4 parseTransform(const json::Value& value) {
  if (!value.isArray())
    throw value.error("expected an array of transform steps, found " +
                      std::string(json::describe(value.type())));
  Mat4 m(1.0f);
  for (size_t i = 0; i < value.size(); ++i) m = parseStep(value[i], i) * m;
  // Steps that are each fine can still cancel out numerically (scale 1e-30 then 1e-30).
  if (!std::isfinite(glm::determinant(Mat3(m))))
    throw value.error(
        "the combined transform scales beyond what single precision holds (its determinant "
        "overflows): shapes must stay within ±" +
        formatNumber(json::kMaxCoordinate) + " of the origin");
  if (nearlySingular(Mat3(m))) throw value.error("the combined transform is singular");
  return m;
}

float similarityScale(const Mat4& m) {
  Mat3 a(m);
  float l0 = glm::length(a[0]), l1 = glm::length(a[1]), l2 = glm::length(a[2]);
  float l = (l0 + l1 + l2) / 3.0f;
  const float tol = 1e-4f;
  if (!(l > 0.0f) || std::abs(l0 - l) > tol * l || std::abs(l1 - l) > tol * l ||
      std::abs(l2 - l) > tol * l)
    return 0.0f;
  if (std::abs(glm::dot(a[0], a[1])) > tol * l * l ||
      std::abs(glm::dot(a[0], a[2])) > tol * l * l || std::abs(glm::dot(a[1], a[2])) > tol * l * l)
    return 0.0f;
  return l;
}

}  // namespace prisme
