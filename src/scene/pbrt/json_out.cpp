#include "scene/pbrt/json_out.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace prisme::pbrt {
namespace {

void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  out += '"';
}

}  // namespace

JsonOut JsonOut::numbers(const std::vector<double>& xs) {
  Array a;
  for (double x : xs) a.emplace_back(x);
  return JsonOut(std::move(a));
}

JsonOut& JsonOut::set(const std::string& key, JsonOut value) {
  Object& o = std::get<Object>(data_);
  for (auto& [k, v] : o)
    if (k == key) return v = std::move(value);
  o.emplace_back(key, std::move(value));
  return o.back().second;
}

const JsonOut* JsonOut::find(const std::string& key) const {
  if (!isObject()) return nullptr;
  for (const auto& [k, v] : members())
    if (k == key) return &v;
  return nullptr;
}

bool JsonOut::hasNonFinite() const {
  if (const double* x = std::get_if<double>(&data_)) return !std::isfinite(*x);
  if (const Array* a = std::get_if<Array>(&data_))
    return std::any_of(a->begin(), a->end(), [](const JsonOut& v) { return v.hasNonFinite(); });
  if (const Object* o = std::get_if<Object>(&data_))
    return std::any_of(o->begin(), o->end(), [](const auto& m) { return m.second.hasNonFinite(); });
  return false;
}

void JsonOut::write(std::string& out, int depth) const {
  // Depth 0 is the document, 1 its members (camera, shapes, ...), 2 their items.
  const bool broken = depth < 2;
  const std::string indent(2 * (depth + 1), ' ');
  const std::string closing(2 * depth, ' ');
  if (const bool* b = std::get_if<bool>(&data_)) {
    out += *b ? "true" : "false";
  } else if (const double* x = std::get_if<double>(&data_)) {
    char buf[32];
    // -0 prints as 0: a mirrored zero means nothing in a scene file.
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, *x == 0.0 ? 0.0 : *x);
    out.append(buf, ec == std::errc() ? end : buf);
  } else if (const std::string* s = std::get_if<std::string>(&data_)) {
    writeString(out, *s);
  } else if (const Array* a = std::get_if<Array>(&data_)) {
    bool lines = broken && depth > 0 && !a->empty() && !(*a)[0].isNumber();
    out += '[';
    for (size_t i = 0; i < a->size(); ++i) {
      if (lines) out += "\n" + indent;
      (*a)[i].write(out, lines ? depth + 1 : 2);
      if (i + 1 < a->size()) out += lines ? "," : ", ";
      if (lines && !(*a)[i].comment_.empty()) out += "  // " + (*a)[i].comment_;
    }
    if (lines) out += "\n" + closing;
    out += ']';
  } else {
    const Object& o = std::get<Object>(data_);
    out += '{';
    for (size_t i = 0; i < o.size(); ++i) {
      if (broken) out += "\n" + indent;
      writeString(out, o[i].first);
      out += ": ";
      o[i].second.write(out, broken ? depth + 1 : 2);
      if (i + 1 < o.size()) out += broken ? "," : ", ";
      if (broken && !o[i].second.comment_.empty()) out += "  // " + o[i].second.comment_;
    }
    if (broken && !o.empty()) out += "\n" + closing;
    out += '}';
  }
}

std::string JsonOut::print() const {
  std::string out;
  write(out, 0);
  return out + "\n";
}

std::string JsonOut::compact() const {
  std::string out;
  write(out, 2);
  return out;
}

}  // namespace prisme::pbrt
