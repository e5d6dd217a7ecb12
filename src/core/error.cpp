#include "core/error.h"

#include <algorithm>
#include <sstream>
#include <string>

namespace prisme {

std::string locationPrefix(const SourceLocation& where) {
  // Built with a stream: GCC 12 warns falsely (-Wrestrict) on chained string '+'.
  std::ostringstream out;
  out << (where.file.empty() ? std::string_view("<input>") : std::string_view(where.file));
  if (where.line > 0) out << ':' << where.line;
  if (where.line > 0 && where.column > 0) out << ':' << where.column;
  out << ": ";
  return out.str();
}

namespace {

// A UTF-8 continuation byte: a cut before one would split a character.
bool continuesCharacter(char c) {
  return (static_cast<unsigned char>(c) & 0xc0u) == 0x80u;
}

}  // namespace

std::string quotedLine(std::string_view sourceLine, int column) {
  if (sourceLine.empty()) return {};
  // A generated scene can hold a whole mesh on one line: a line longer than the window is
  // quoted around the column only, its cut ends marked "...".
  size_t begin = 0, end = sourceLine.size();
  if (sourceLine.size() > kQuotedLineWindow) {
    const size_t at = column > 0 ? static_cast<size_t>(column - 1) : 0;
    begin = std::min(at > kQuotedLineWindow / 2 ? at - kQuotedLineWindow / 2 : 0,
                     sourceLine.size() - kQuotedLineWindow);
    while (begin > 0 && continuesCharacter(sourceLine[begin])) --begin;
    end = begin + kQuotedLineWindow;
    while (end < sourceLine.size() && continuesCharacter(sourceLine[end])) ++end;
  }
  const std::string_view head = begin > 0 ? "..." : "";
  std::string out = "\n  ";
  out.append(head).append(sourceLine.substr(begin, end - begin));
  if (end < sourceLine.size()) out += "...";
  if (column > 0) {
    out.append("\n  ").append(head.size(), ' ');
    // Keep tabs so the caret lines up with the line as the terminal shows it.
    for (size_t i = begin; i + 1 < static_cast<size_t>(column) && i < end; ++i)
      out += sourceLine[i] == '\t' ? '\t' : ' ';
    out += '^';
  }
  return out;
}

std::string formatDiagnostic(const SourceLocation& where, std::string_view message,
                             std::string_view sourceLine) {
  std::string out = locationPrefix(where);
  out.append("error: ").append(message);
  return out + quotedLine(sourceLine, where.column);
}

std::string_view lineOf(std::string_view text, int line) {
  if (line < 1) return {};
  size_t start = 0;
  for (int i = 1; i < line; ++i) {
    size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return {};
    start = nl + 1;
  }
  size_t end = text.find('\n', start);
  std::string_view result =
      text.substr(start, end == std::string_view::npos ? text.npos : end - start);
  if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
  return result;
}

}  // namespace prisme
