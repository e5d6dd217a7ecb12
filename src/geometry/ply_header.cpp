#include "geometry/ply_header.h"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/format.h"
#include "core/text_fields.h"

namespace prisme {
namespace {

// Bytes of a binary PLY scalar type; 0 for a name that is not one.
int typeSize(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

struct Element {
  std::string name;
  uint64_t count = 0;
  double minBytes = 0.0;  // per element
  int line = 0, column = 0;
  std::string lineText;
};

}  // namespace

void checkPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the caller reports what cannot be opened
  std::error_code ec;
  const double fileBytes = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec) return;
  bool binary = false;
  std::vector<Element> elements;
  std::string raw;
  double headerBytes = 0.0;
  for (int lineNumber = 1; std::getline(in, raw); ++lineNumber) {
    headerBytes += static_cast<double>(raw.size()) + 1.0;
    std::string_view line(raw);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<TextField> f = splitFields(line, " \t");
    const auto fail = [&](int column, const std::string& message) {
      throw Error(SourceLocation{path, lineNumber, column}, message, line);
    };
    if (lineNumber == 1) {
      if (line != "ply") return;  // not PLY text: assimp says what it is
      continue;
    }
    if (f.empty()) continue;
    if (f[0].text == "end_header") break;
    if (f[0].text == "format" && f.size() >= 2) binary = f[1].text != "ascii";
    if (f[0].text == "element") {
      if (f.size() < 3) fail(f[0].column, "an element needs a name and a count");
      uint64_t count = 0;
      const std::string_view c = f[2].text;
      auto [end, err] = std::from_chars(c.data(), c.data() + c.size(), count);
      if (err != std::errc() || end != c.data() + c.size())
        fail(f[2].column, "element count '" + std::string(c) + "' is not a whole number");
      elements.push_back(
          {std::string(f[1].text), count, 0.0, lineNumber, f[2].column, std::string(line)});
    }
    if (f[0].text == "property" && !elements.empty() && f.size() >= 3) {
      // A list's count comes first; its values may be none.
      const std::string_view type = f[1].text == "list" ? f[2].text : f[1].text;
      elements.back().minBytes += binary ? typeSize(type) : 2.0;
    }
    if (lineNumber > 100000) return;  // no header is this long; assimp will refuse it
  }
  double needed = 0.0;
  for (const Element& e : elements) {
    needed += static_cast<double>(e.count) * e.minBytes;
    if (needed > fileBytes - headerBytes)
      throw Error(SourceLocation{path, e.line, e.column},
                  "element '" + e.name + "' declares " + std::to_string(e.count) +
                      " entries, more than the " + formatNumber(fileBytes - headerBytes) +
                      " bytes after the header can hold (a truncated or corrupt file)",
                  e.lineText);
  }
}

}  // namespace prisme
