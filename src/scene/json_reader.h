#pragma once
// Schema-checked reading of a JSON object, in the spirit of pbrt-v4 and Mitsuba: the reader
// records every key the code asks for, and finish() rejects any other key, so that a typo
// such as "colour" is an error instead of a silently ignored parameter.
//
//   json::ObjectReader r(value, "camera");
//   double fov = r.number("fov", 45.0, 1.0, 179.0);
//   Vec3 eye = r.vec3("eye", Vec3(0.0f));
//   r.finish();
//
// Every error is located at the offending value (or key) and says what was expected and
// what was found.
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "scene/json.h"

namespace prisme::json {

// The largest coordinate a scene may place anything at. Validating each number as a float is
// not enough: Embree's ray-triangle test multiplies three coordinate differences (a triple
// product), the camera and the lights subtract and square them, and any of these overflowing
// to Inf aborts the renderer or silently loses a light. (2 * 1e12)^3 = 8e36 still fits a float
// (FLT_MAX = 3.4e38), with room for the sums around it.
inline constexpr double kMaxCoordinate = 1e12;

// `v` as a point: 3 numbers, each within +-kMaxCoordinate. `what` names it in messages.
Vec3 pointValue(const Value& v, std::string_view what);
// `v` as a direction, normalised in double precision before it becomes a float (components
// of 1e38 are a valid direction whose float squared length would be Inf); refuses a zero or
// non-finite vector. The result has unit length in float.
Vec3 unitDirectionValue(const Value& v, std::string_view what);
// A vertex normal: unit as unitDirectionValue, of any finite length, except that a zero normal
// stays zero (for the mesh's normal repair to count and replace).
Vec3 normalValue(const Value& v, std::string_view what);

class ObjectReader {
 public:
  // `what` names the object in messages: "camera", "material 'glass'". Throws unless
  // `object` is an object. `object` must outlive the reader.
  ObjectReader(const Value& object, std::string what);

  const Value& object() const { return object_; }
  const std::string& what() const { return what_; }

  // Both mark `key` as allowed, even when it is absent.
  const Value* optional(std::string_view key);
  const Value& required(std::string_view key);  // throws at the object when missing

  double number(std::string_view key, double fallback);
  // Also checks min <= value <= max (the fallback is not checked).
  double number(std::string_view key, double fallback, double min, double max);
  double requiredNumber(std::string_view key);
  std::string string(std::string_view key, std::string fallback);
  std::string requiredString(std::string_view key);
  bool boolean(std::string_view key, bool fallback);
  // The value must be a whole number in [min, max].
  int integer(std::string_view key, int fallback, int min, int max);
  // The value must be an array of 3 numbers that fit a float.
  Vec3 vec3(std::string_view key, Vec3 fallback);
  // pointValue and unitDirectionValue of the member `key`, or the fallback when absent.
  Vec3 point(std::string_view key, Vec3 fallback);
  Vec3 direction(std::string_view key, Vec3 fallback);

  // Throws at the first member (in file order) whose key was never asked for.
  void finish() const;

 private:
  const Value& object_;
  std::string what_;
  std::vector<std::string> allowed_;  // in the order asked, for the message of finish()
};

}  // namespace prisme::json
