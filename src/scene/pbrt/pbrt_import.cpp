#include "scene/pbrt/pbrt_import.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme::pbrt {

bool isPbrtPath(const std::string& path) {
  return std::filesystem::path(path).extension() == ".pbrt";
}

namespace {

// "<digits>" at the front of `text`, consumed; nullopt when there are none or they overflow.
std::optional<int> leadingNumber(std::string_view& text) {
  int value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end == text.data()) return std::nullopt;
  text.remove_prefix(static_cast<size_t>(end - text.data()));
  return value;
}

// A loader error in the converted document names a line of JSON the user never wrote. The
// converter ends each material, shape and light line with the pbrt directive it came from
// ("  // scene.pbrt:63:5"): the error is moved there, with the pbrt line and a caret, and
// the JSON the directive became is quoted after it. Parsed by hand, not with std::regex,
// whose matcher recurses per character and overflows the stack on a mesh's line.
std::string locatedInPbrt(const std::string& what, const std::string& json,
                          const std::string& jsonName) {
  // "<jsonName>:<line>:<column>: error: <message>"
  std::string_view head(what);
  head = head.substr(0, head.find('\n'));
  if (head.substr(0, jsonName.size() + 1) != jsonName + ":") return what;
  head.remove_prefix(jsonName.size() + 1);
  std::optional<int> jsonLineNumber = leadingNumber(head);
  if (!jsonLineNumber || head.empty() || head[0] != ':') return what;
  head.remove_prefix(1);
  constexpr std::string_view kError = ": error: ";
  if (!leadingNumber(head) || head.substr(0, kError.size()) != kError) return what;
  const std::string_view message = head.substr(kError.size());
  // "<converted JSON>  // <file>:<line>:<column>", the location's numbers at the end.
  const std::string_view jsonLine = lineOf(json, *jsonLineNumber);
  const size_t comment = jsonLine.rfind("  // ");
  if (comment == std::string_view::npos) return what;
  std::string_view origin = jsonLine.substr(comment + 5);
  const size_t columnColon = origin.rfind(':');
  if (columnColon == std::string_view::npos || columnColon == 0) return what;
  const size_t lineColon = origin.rfind(':', columnColon - 1);
  if (lineColon == std::string_view::npos) return what;
  std::string_view lineText = origin.substr(lineColon + 1, columnColon - lineColon - 1);
  std::string_view columnText = origin.substr(columnColon + 1);
  std::optional<int> line = leadingNumber(lineText), column = leadingNumber(columnText);
  if (!line || !column || !lineText.empty() || !columnText.empty()) return what;
  const SourceLocation where{std::string(origin.substr(0, lineColon)), *line, *column};
  std::ifstream in(where.file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string_view converted = jsonLine.substr(0, comment);
  converted.remove_prefix(std::min(converted.find_first_not_of(' '), converted.size()));
  // A mesh converts to one long line: quoted up to the window, like a source line.
  const bool cut = converted.size() > kQuotedLineWindow;
  return formatDiagnostic(where, message, lineOf(text.str(), where.line)) +
         "\n  (this directive converts to: " +
         std::string(converted.substr(0, cut ? kQuotedLineWindow : converted.size())) +
         (cut ? "...)" : ")");
}

}  // namespace

SceneDescription parseConverted(const Conversion& c, const std::string& jsonName) {
  try {
    return parseScene(c.json, jsonName);
  } catch (const Error& e) {
    throw Error(locatedInPbrt(e.what(), c.json, jsonName));
  }
}

SceneDescription loadScene(const std::string& pbrtPath, std::vector<std::string>& messages,
                           const ConvertOptions& options) {
  // The document is named after the pbrt file, beside it, so that its relative file names
  // resolve where the converter made them relative to.
  const std::string jsonName = pbrtPath + ".json";
  Conversion c = convertFile(pbrtPath, jsonName, options);
  SceneDescription scene = parseConverted(c, jsonName);
  scene.file = pbrtPath;
  messages.insert(messages.end(), c.warnings.begin(), c.warnings.end());
  messages.insert(messages.end(), c.notes.begin(), c.notes.end());
  return scene;
}

}  // namespace prisme::pbrt
