#pragma once
// Reading of OBJ and MTL lines shared by the checks that run before tinyobjloader (which
// reads a malformed number as 0 and goes on), so that both files report a broken number the
// same way: at its line and column.
#include <charconv>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace prisme::obj_syntax {

struct Token {
  std::string_view text;
  int column;  // 1-based, in the raw line
};

// The blank-separated words of a line, up to a '#' comment.
inline std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < line.size() && line[i] != '#') {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '#') ++i;
    tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return tokens;
}

// The column just past the last token: where a missing one would go.
inline int endColumn(const std::vector<Token>& tokens) {
  const Token& last = tokens.back();
  return last.column + static_cast<int>(last.text.size()) + 1;
}

// Built by appending: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string&&.
inline std::string quoted(std::string_view s) {
  std::string q(1, '\'');
  q += s;
  q += '\'';
  return q;
}

inline bool parseFloat(std::string_view s, float& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars rejects '+'
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// Why parseFloat refused s, for a message after the quoted value: a number a float cannot
// hold (1e39, 1e-50) is one, only out of range.
inline std::string floatProblem(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  float value;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range && end == s.data() + s.size())
    return "is out of the range of a float (a magnitude from about 1.2e-38 to 3.4e38, or 0)";
  return "is not a number";
}

inline bool parseInt(std::string_view s, long& out) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// Calls f(line, lineNo) for each line of `text`, without its "\n" or "\r\n".
template <class F>
void forEachLine(std::string_view text, F&& f) {
  int lineNo = 1;
  for (size_t start = 0; start <= text.size(); ++lineNo) {
    size_t nl = text.find('\n', start);
    std::string_view line = text.substr(start, (nl == text.npos ? text.size() : nl) - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(line, lineNo);
    if (nl == text.npos) break;
    start = nl + 1;
  }
}

// Where MTL files state their materials' values: each statement's first value (a texture
// statement's file name) and its line, for what is found wrong when a material is built.
// `material` counts newmtl statements over all the files, as tinyobjloader lists materials.
struct MtlSite {
  int material = 0;
  std::string keyword;
  SourceLocation at;
  std::string line;
};
struct MtlSites {
  int materials = 0;  // newmtl statements so far
  std::vector<MtlSite> sites;
};

// Checks the numbers of an MTL file (`file` is what diagnostics show) and returns its text
// as tinyobjloader is to read it: a colour given as one number, a grey by the MTL
// specification, is spelled out in three, and a texture option given fewer numbers than
// three gets the specification's defaults, since tinyobjloader would take the texture's
// file name for the missing ones. `sites`, when given, gets each statement of a material.
std::string checkMtl(std::string_view text, const std::string& file, MtlSites* sites = nullptr);

}  // namespace prisme::obj_syntax
