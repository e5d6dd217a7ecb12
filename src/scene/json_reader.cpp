// Reading JSON: loading files, the accessors of Value and the schema-checked ObjectReader.
// The parser itself is in json.cpp.
#include "scene/json_reader.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/file_text.h"
#include "core/suggest.h"

namespace prisme::json {

SourceLocation Value::location() const {
  return SourceLocation{doc_ ? doc_->fileName() : "", line_, column_};
}

namespace {

std::string formatNumber(double x) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

// What a value is, for "found ...": numbers by value since "found 0" says more than
// "found a number" when a range or integrality check failed.
std::string foundText(const Value& v) {
  return v.isNumber() ? formatNumber(v.asNumber()) : std::string(describe(v.type()));
}

Error mismatch(const Value& v, std::string_view expected, std::string_view key) {
  return v.error("expected " + std::string(expected) + " for '" + std::string(key) + "', found " +
                 foundText(v));
}

std::string range(double min, double max) {
  return " in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
}

}  // namespace

std::unique_ptr<Document> Document::load(const std::string& path) {
  FileText file = readFileText(path);
  if (!file.problem.empty()) throw Error(SourceLocation{path}, "cannot read file: " + file.problem);
  return parse(std::move(file.text), path);
}

std::string_view describe(Type type) {
  switch (type) {
    case Type::Null:
      return "null";
    case Type::Bool:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "a value";
}

Error Value::errorAt(int line, int column, std::string_view message) const {
  if (!doc_) return Error(SourceLocation{"", line, column}, message);
  return Error(SourceLocation{doc_->fileName(), line, column}, message, lineOf(doc_->text(), line));
}

Error Value::error(std::string_view message) const {
  return errorAt(line_, column_, message);
}

Error Value::keyError(std::string_view key, std::string_view message) const {
  const Member* m = findMember(key);
  return m ? errorAt(m->keyLine, m->keyColumn, message) : error(message);
}

void Value::require(Type type) const {
  if (this->type() != type)
    throw error("expected " + std::string(describe(type)) + ", found " + foundText(*this));
}

bool Value::asBool() const {
  return require(Type::Bool), std::get<bool>(data_);
}
double Value::asNumber() const {
  return require(Type::Number), std::get<double>(data_);
}
const std::string& Value::asString() const {
  return require(Type::String), std::get<std::string>(data_);
}
const std::vector<Value>& Value::items() const {
  return require(Type::Array), std::get<std::vector<Value>>(data_);
}
const std::vector<Member>& Value::members() const {
  return require(Type::Object), std::get<std::vector<Member>>(data_);
}

const Member* Value::findMember(std::string_view key) const {
  if (auto* members = std::get_if<std::vector<Member>>(&data_))
    for (const Member& m : *members)
      if (m.key == key) return &m;
  return nullptr;
}

const Value* Value::find(std::string_view key) const {
  const Member* m = findMember(key);
  return m ? &m->value : nullptr;
}

size_t Value::size() const {
  return isArray() ? items().size() : isObject() ? members().size() : 0;
}

const Value& Value::operator[](size_t index) const {
  if (index >= items().size())
    throw error("index " + std::to_string(index) + " is out of range for an array of " +
                std::to_string(items().size()) + " elements");
  return items()[index];
}

ObjectReader::ObjectReader(const Value& object, std::string what)
    : object_(object), what_(std::move(what)) {
  if (!object.isObject())
    throw object.error("expected an object for " + what_ + ", found " + foundText(object));
}

const Value* ObjectReader::optional(std::string_view key) {
  if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end())
    allowed_.emplace_back(key);
  return object_.find(key);
}

const Value& ObjectReader::required(std::string_view key) {
  if (const Value* v = optional(key)) return *v;
  throw object_.error("missing required key '" + std::string(key) + "' in " + what_);
}

double ObjectReader::number(std::string_view key, double fallback) {
  const Value* v = optional(key);
  if (v && !v->isNumber()) throw mismatch(*v, "a number", key);
  return v ? v->asNumber() : fallback;
}

double ObjectReader::number(std::string_view key, double fallback, double min, double max) {
  const Value* v = optional(key);
  if (!v) return fallback;
  double x = number(key, fallback);
  if (!(x >= min && x <= max)) throw mismatch(*v, "a number" + range(min, max), key);
  return x;
}

double ObjectReader::requiredNumber(std::string_view key) {
  required(key);
  return number(key, 0.0);
}

std::string ObjectReader::string(std::string_view key, std::string fallback) {
  const Value* v = optional(key);
  if (v && !v->isString()) throw mismatch(*v, "a string", key);
  return v ? v->asString() : fallback;
}

std::string ObjectReader::requiredString(std::string_view key) {
  required(key);
  return string(key, "");
}

bool ObjectReader::boolean(std::string_view key, bool fallback) {
  const Value* v = optional(key);
  if (v && !v->isBool()) throw mismatch(*v, "a boolean", key);
  return v ? v->asBool() : fallback;
}

int ObjectReader::integer(std::string_view key, int fallback, int min, int max) {
  const Value* v = optional(key);
  if (!v) return fallback;
  if (!v->isNumber() || v->asNumber() != std::floor(v->asNumber()))
    throw mismatch(*v, "an integer", key);
  if (v->asNumber() < min || v->asNumber() > max)
    throw mismatch(*v, "an integer" + range(min, max), key);
  return static_cast<int>(v->asNumber());
}

Vec3 ObjectReader::vec3(std::string_view key, Vec3 fallback) {
  const Value* v = optional(key);
  if (!v) return fallback;
  if (!v->isArray() || v->size() != 3)
    throw v->error(
        "expected an array of 3 numbers for '" + std::string(key) + "', found " +
        (v->isArray() ? "an array of " + std::to_string(v->size()) + " elements" : foundText(*v)));
  Vec3 result;
  for (int i = 0; i < 3; ++i) {
    const Value& e = (*v)[i];
    std::string name = std::string(key) + "[" + std::to_string(i) + "]";
    if (!e.isNumber()) throw mismatch(e, "a number", name);
    if (std::abs(e.asNumber()) > FLT_MAX) throw mismatch(e, "a number within float range", name);
    result[i] = static_cast<float>(e.asNumber());
  }
  return result;
}

namespace {

// The three numbers of `v`, checked for shape and type only.
Vec3d threeNumbers(const Value& v, std::string_view what) {
  if (!v.isArray() || v.size() != 3)
    throw v.error(
        "expected an array of 3 numbers for '" + std::string(what) + "', found " +
        (v.isArray() ? "an array of " + std::to_string(v.size()) + " elements" : foundText(v)));
  Vec3d result;
  for (int i = 0; i < 3; ++i) {
    const Value& e = v[i];
    if (!e.isNumber())
      throw mismatch(e, "a number", std::string(what) + "[" + std::to_string(i) + "]");
    result[i] = e.asNumber();
  }
  return result;
}

}  // namespace

Vec3 pointValue(const Value& v, std::string_view what) {
  Vec3d p = threeNumbers(v, what);
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(p[i]) <= kMaxCoordinate))
      throw v[i].error("coordinate " + formatNumber(p[i]) + " of '" + std::string(what) +
                       "' is beyond +-" + formatNumber(kMaxCoordinate) +
                       ", the largest coordinate whose distances and products stay finite in "
                       "single precision (scale the scene down)");
  return Vec3(p);
}

Vec3 unitDirectionValue(const Value& v, std::string_view what) {
  Vec3d d = threeNumbers(v, what);
  // Scaled by the largest component first, so that the squared length cannot overflow even in
  // double precision (components up to 1.8e308 are valid JSON numbers).
  double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 0.0) || !std::isfinite(largest))
    throw v.error("'" + std::string(what) + "' must be a non-zero direction");
  d /= largest;
  Vec3 unit(d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
  return unit;
}

Vec3 normalValue(const Value& v, std::string_view what) {
  Vec3d d = threeNumbers(v, what);
  double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!std::isfinite(largest))
    throw v.error("'" + std::string(what) + "' must be a direction of finite components");
  if (largest == 0.0) return Vec3(0.0f);
  d /= largest;
  return Vec3(d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
}

Vec3 ObjectReader::point(std::string_view key, Vec3 fallback) {
  const Value* v = optional(key);
  return v ? pointValue(*v, key) : fallback;
}

Vec3 ObjectReader::direction(std::string_view key, Vec3 fallback) {
  const Value* v = optional(key);
  return v ? unitDirectionValue(*v, key) : fallback;
}

void ObjectReader::finish() const {
  for (const Member& m : object_.members()) {
    if (std::find(allowed_.begin(), allowed_.end(), m.key) != allowed_.end()) continue;
    std::string message = "unknown key '" + m.key + "' in " + what_;
    if (allowed_.empty()) throw object_.keyError(m.key, message + "; it takes no keys");
    std::string list;
    for (const std::string& key : allowed_) list += (list.empty() ? "" : ", ") + key;
    message += "; allowed keys: " + list;
    if (const std::string* closest = closestMatch(m.key, allowed_))
      message += "; did you mean '" + *closest + "'?";
    throw object_.keyError(m.key, message);
  }
}

}  // namespace prisme::json
