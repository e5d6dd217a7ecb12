#pragma once
// Errors that point at the user's input: file:line:column, the offending line and a
// caret under the column, in the style of a compiler diagnostic.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace prisme {

struct SourceLocation {
  std::string file;  // path as the user gave it, or "<string>"
  int line = 0;      // 1-based; 0 means "whole file"
  int column = 0;    // 1-based; 0 means "whole line"
};

// "file:line:col: " (the line and column only when known), as diagnostics and located
// warnings start.
std::string locationPrefix(const SourceLocation& where);

// The longest source line a diagnostic quotes whole; longer ones are quoted around the
// column.
inline constexpr size_t kQuotedLineWindow = 160;

// "\n  " and the line, then, when column > 0, "\n  " and a caret under the column; "" for
// an empty line. What diagnostics and located warnings append.
std::string quotedLine(std::string_view sourceLine, int column);

// Formats "file:line:col: error: message" followed, when sourceLine is not empty, by
// the line itself and a caret under the column.
std::string formatDiagnostic(const SourceLocation& where, std::string_view message,
                             std::string_view sourceLine = {});

// Returns line `line` (1-based) of text without its line ending, or "" when out of range.
std::string_view lineOf(std::string_view text, int line);

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const SourceLocation& where, std::string_view message, std::string_view sourceLine = {})
      : std::runtime_error(formatDiagnostic(where, message, sourceLine)) {}
};

// A command line that cannot work as given (an option's value, a combination of options):
// the program exits with 2, as for the errors its option parser finds, not 1.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace prisme
