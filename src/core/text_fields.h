#pragma once
// Splitting a line of a text data file (spectrum tables, BFC matrices) into fields, keeping
// each field's column so that a bad value can be reported at file:line:column.
#include <string_view>
#include <vector>

namespace prisme {

struct TextField {
  std::string_view text;
  int column;  // 1-based
};

// Fields separated by any run of the characters in `separators`.
inline std::vector<TextField> splitFields(std::string_view line, std::string_view separators) {
  std::vector<TextField> fields;
  size_t i = 0;
  auto isSeparator = [&](char c) { return separators.find(c) != std::string_view::npos; };
  while (i < line.size()) {
    while (i < line.size() && isSeparator(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !isSeparator(line[i])) ++i;
    if (i > start) fields.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return fields;
}

}  // namespace prisme
