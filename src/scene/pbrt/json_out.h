#pragma once
// A JSON value built in memory and printed as a prisme scene document: members keep their
// insertion order, numbers print in the shortest form that reads back to the same double,
// and an item may carry a trailing `//` comment (the JSON reader accepts comments) naming
// the pbrt source it came from, so that an error the scene loader reports shows its origin.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace prisme::pbrt {

class JsonOut {
 public:
  using Array = std::vector<JsonOut>;
  using Object = std::vector<std::pair<std::string, JsonOut>>;

  JsonOut() : data_(Object{}) {}
  JsonOut(double x) : data_(x) {}  // NOLINT: numbers convert implicitly for brevity
  JsonOut(int x) : data_(static_cast<double>(x)) {}
  JsonOut(bool b) : data_(b) {}
  JsonOut(const char* s) : data_(std::string(s)) {}
  JsonOut(std::string s) : data_(std::move(s)) {}
  JsonOut(Array a) : data_(std::move(a)) {}
  static JsonOut array() { return JsonOut(Array{}); }
  static JsonOut numbers(const std::vector<double>& xs);

  bool isObject() const { return std::holds_alternative<Object>(data_); }
  bool isString() const { return std::holds_alternative<std::string>(data_); }
  bool isArray() const { return std::holds_alternative<Array>(data_); }
  bool isNumber() const { return std::holds_alternative<double>(data_); }
  double number() const { return std::get<double>(data_); }
  const std::string& string() const { return std::get<std::string>(data_); }
  const Array& items() const { return std::get<Array>(data_); }
  const Object& members() const { return std::get<Object>(data_); }

  // Whether a number anywhere in it is infinite or NaN (JSON has no such numbers).
  bool hasNonFinite() const;

  // Sets (or replaces) a member of an object.
  JsonOut& set(const std::string& key, JsonOut value);
  const JsonOut* find(const std::string& key) const;
  void push(JsonOut value) { std::get<Array>(data_).push_back(std::move(value)); }
  void setComment(std::string c) { comment_ = std::move(c); }

  // Top-level members and the items of top-level arrays and objects each on their own line.
  std::string print() const;
  std::string compact() const;

 private:
  void write(std::string& out, int depth) const;
  std::variant<bool, double, std::string, Array, Object> data_;
  std::string comment_;
};

}  // namespace prisme::pbrt
