#include "core/error.h"

#include <sstream>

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

std::string formatDiagnostic(const SourceLocation& where, std::string_view message,
                             std::string_view sourceLine) {
  std::ostringstream out;
  out << locationPrefix(where) << "error: " << message;
  if (!sourceLine.empty()) {
    out << "\n  " << sourceLine;
    if (where.column > 0) {
      out << "\n  ";
      // Keep tabs so the caret lines up with the line as the terminal shows it.
      for (int i = 0; i + 1 < where.column && i < static_cast<int>(sourceLine.size()); ++i)
        out << (sourceLine[i] == '\t' ? '\t' : ' ');
      out << '^';
    }
  }
  return out.str();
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
