#include "scene/pbrt/pbrt_import.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme::pbrt {

bool isPbrtPath(const std::string& path) {
  return std::filesystem::path(path).extension() == ".pbrt";
}

namespace {

// A loader error in the converted document names a line of JSON the user never wrote. The
// converter ends each material, shape and light line with the pbrt directive it came from
// ("// scene.pbrt:63:5"): the error is moved there, with the pbrt line and a caret, and the
// JSON the directive became is quoted after it.
std::string locatedInPbrt(const std::string& what, const std::string& json,
                          const std::string& jsonName) {
  static const std::regex head(R"(^(.*):(\d+):(\d+): error: ([^\n]*))");
  static const std::regex origin(R"(^(.*?)\s*//\s*(.+):(\d+):(\d+)\s*$)");
  std::smatch h;
  if (!std::regex_search(what, h, head) || h[1] != jsonName) return what;
  const std::string jsonLine(lineOf(json, std::stoi(h[2])));
  std::smatch o;
  if (!std::regex_match(jsonLine, o, origin)) return what;
  const SourceLocation where{o[2], std::stoi(o[3]), std::stoi(o[4])};
  std::ifstream in(where.file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string converted = o[1];
  converted.erase(0, converted.find_first_not_of(' '));
  return formatDiagnostic(where, h[4].str(), lineOf(text.str(), where.line)) +
         "\n  (this directive converts to: " + converted + ")";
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
