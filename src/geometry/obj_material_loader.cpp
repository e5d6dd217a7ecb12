// The material half of OBJ reading: the mtllib files an OBJ names, found and read here so
// that a missing one is reported at its line instead of tinyobjloader's warning.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/input_files.h"
#include "geometry/obj_loader.h"

namespace prisme {
namespace {

std::string readText(const std::string& path, const SourceLocation& at, const std::string& what,
                     const std::string& line) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(at, "cannot open " + what + " '" + path + "': " + std::strerror(errno), line);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(at, "cannot read " + what + " '" + path + "'", line);
  return text.str();
}

}  // namespace

ObjFile loadObjWithMaterials(const std::string& path) {
  std::string text = readText(path, SourceLocation{path}, "OBJ file", "");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::string mtlText;
  bool namesMtllib = false;
  std::istringstream lines(text);
  std::string line;
  for (int lineNo = 1; std::getline(lines, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword != "mtllib") continue;
    namesMtllib = true;
    // One or more library names, separated by blanks (MTL specification).
    for (std::string name; words >> name;) {
      if (name.front() == '#') break;
      const int column = static_cast<int>(line.find(name)) + 1;
      recordInputFile(dir / name);
      mtlText += readText((dir / name).string(), SourceLocation{path, lineNo, column},
                          "material library", line);
      mtlText += '\n';
    }
  }
  ObjFile out = parseObjWithMaterials(text, mtlText, path);
  out.namesMtllib = namesMtllib;
  return out;
}

}  // namespace prisme
