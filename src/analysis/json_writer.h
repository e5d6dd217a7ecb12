#pragma once
// A small streaming JSON writer for the machine-readable outputs (compare.json): commas
// and indentation are handled here so report code only states keys and values.
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace prisme::analysis {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view k);
  // Non-finite numbers have no JSON spelling; they are written as null.
  JsonWriter& value(double v);
  JsonWriter& value(int v) { return value(static_cast<int64_t>(v)); }
  JsonWriter& value(int64_t v);
  JsonWriter& value(uint64_t v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();

  template <class T>
  JsonWriter& field(std::string_view k, const T& v) {
    key(k);
    return value(v);
  }

  std::string str() const { return out_.str() + "\n"; }

 private:
  void beforeValue();
  void newline();
  void close(char bracket);
  std::ostringstream out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool afterKey_ = false;
};

std::string jsonEscape(std::string_view s);

}  // namespace prisme::analysis
