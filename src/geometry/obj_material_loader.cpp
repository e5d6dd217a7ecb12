// The material half of OBJ reading: the mtllib files an OBJ names, found and read here so
// that a missing one is reported at its line instead of tinyobjloader's warning.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file_text.h"
#include "core/format.h"
#include "core/input_files.h"
#include "geometry/obj_loader.h"
#include "geometry/obj_syntax.h"

namespace prisme {

namespace obj_syntax {
namespace {

// What an MTL keyword that takes numbers means, for the messages; nullptr for the others.
const char* colourMeaning(std::string_view kw) {
  if (kw == "Ka") return "ambient colour";
  if (kw == "Kd") return "diffuse colour";
  if (kw == "Ks") return "specular colour";
  if (kw == "Ke") return "emission colour";
  if (kw == "Kt" || kw == "Tf") return "transmission filter";
  return nullptr;
}

const char* scalarMeaning(std::string_view kw) {
  if (kw == "Ns") return "specular exponent";
  if (kw == "Ni") return "index of refraction";
  if (kw == "d") return "dissolve";
  if (kw == "Tr") return "transparency";
  if (kw == "Pr") return "roughness";
  if (kw == "Pm") return "metallic";
  if (kw == "Ps") return "sheen";
  if (kw == "Pc") return "clearcoat thickness";
  if (kw == "Pcr") return "clearcoat roughness";
  if (kw == "aniso") return "anisotropy";
  if (kw == "anisor") return "anisotropy rotation";
  return nullptr;
}

// The texture statements tinyobjloader reads, options and all.
bool isTextureKeyword(std::string_view kw) {
  for (const char* k :
       {"map_Ka", "map_Kd", "map_Ks", "map_Ns", "map_bump", "map_Bump", "bump", "map_d", "map_disp",
        "map_Disp", "disp", "refl", "map_Pr", "map_Pm", "map_Ps", "map_Ke", "norm"})
    if (kw == k) return true;
  return false;
}

class MtlChecker {
 public:
  MtlChecker(const std::string& file, MtlSites* sites) : file_(file), sites_(sites) {}

  // The line as tinyobjloader is to read it; a statement of a material is recorded in the
  // sites once it is checked, at its first value (a texture statement's file name).
  std::string line(std::string_view raw, int lineNo) {
    raw_ = raw;
    lineNo_ = lineNo;
    const std::vector<Token> tok = tokenize(raw);
    if (tok.empty()) return std::string(raw);
    const std::string_view kw = tok[0].text;
    if (kw == "newmtl") {
      // tinyobjloader would not see a new material and give the lines below to the last one.
      if (tok.size() < 2) fail(endColumn(tok), "'newmtl' needs a material name");
      if (sites_) material_ = sites_->materials++;
    }
    valueColumn_ = tok.size() > 1 ? tok[1].column : tok[0].column;
    std::string out = checked(tok);
    if (sites_ && material_ >= 0)
      sites_->sites.push_back({material_, std::string(kw),
                               SourceLocation{file_, lineNo_, valueColumn_}, std::string(raw)});
    return out;
  }

 private:
  std::string checked(const std::vector<Token>& tok) {
    const std::string_view kw = tok[0].text;
    if (const char* colourName = colourMeaning(kw)) {
      return colour(tok, colourName);
    } else if (const char* scalarName = scalarMeaning(kw)) {
      // "d -halo factor" (MTL specification) is a dissolve that depends on the angle.
      const size_t first = kw == "d" && tok.size() > 1 && tok[1].text == "-halo" ? 2 : 1;
      numbers(tok, first, false, kw, scalarName);
      if (kw == "Ns") inRange(tok, first, kw, scalarName, 0.0, HUGE_VALF);
      if (kw == "d" || kw == "Tr") inRange(tok, first, kw, scalarName, 0.0, 1.0);
    } else if (kw == "illum") {
      // The MTL specification's illumination models are 0 to 10.
      const long model = integer(tok, 1, "illum (illumination model)");
      if (model < 0 || model > 10)
        fail(tok[1].column, "illum (illumination model) " + std::to_string(model) +
                                " is not one of the MTL specification's models 0 to 10");
    } else if (isTextureKeyword(kw)) {
      return texture(tok);
    }
    return std::string(raw_);
  }

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw Error(SourceLocation{file_, lineNo_, column}, message, raw_);
  }

  static std::string what(std::string_view kw, const char* meaning) {
    std::string s(kw);
    s += " (";
    s += meaning;
    s += ')';
    return s;
  }

  // Checks that tok[first..] holds finite numbers and nothing else, one of them or, for a
  // colour, three; returns how many.
  size_t numbers(const std::vector<Token>& tok, size_t first, bool colour, std::string_view kw,
                 const char* meaning) const {
    for (size_t i = first; i < tok.size(); ++i) {
      float value;
      if (!parseFloat(tok[i].text, value))
        fail(tok[i].column,
             what(kw, meaning) + " value " + quoted(tok[i].text) + " " + floatProblem(tok[i].text));
      if (!std::isfinite(value))
        fail(tok[i].column, what(kw, meaning) + " value " + quoted(tok[i].text) + " is not finite");
    }
    const size_t count = tok.size() - first;
    const size_t most = colour ? 3 : 1;
    if (count != 1 && count != most)
      fail(count > most ? tok[first + most].column : endColumn(tok),
           quoted(kw) + " needs " +
               (colour ? std::string("3 numbers (r g b), or 1 for a grey")
                       : std::string("1 number")) +
               ", found " + std::to_string(count));
    return count;
  }

  // Reflectances are fractions of the light (Ka, Kd, Ks), a dissolve a fraction of the
  // surface; checked here, at their line, rather than after conversion under the OBJ's name.
  void inRange(const std::vector<Token>& tok, size_t first, std::string_view kw,
               const char* meaning, double lo, double hi) const {
    for (size_t i = first; i < tok.size(); ++i) {
      float value = 0.0f;
      parseFloat(tok[i].text, value);
      if (value < lo || value > hi)
        fail(tok[i].column, what(kw, meaning) + " value " + quoted(tok[i].text) +
                                (hi == HUGE_VALF ? " must be at least " + formatNumber(lo)
                                                 : " must lie in [" + formatNumber(lo) + ", " +
                                                       formatNumber(hi) + "]"));
    }
  }

  long integer(const std::vector<Token>& tok, size_t i, const std::string& what) const {
    long value;
    if (i >= tok.size()) fail(endColumn(tok), quoted(tok[0].text) + " needs 1 integer, found 0");
    if (!parseInt(tok[i].text, value))
      fail(tok[i].column, what + " value " + quoted(tok[i].text) + " is not an integer");
    if (i + 1 < tok.size())
      fail(tok[i + 1].column,
           quoted(tok[0].text) + " needs 1 integer, found " + std::to_string(tok.size() - 1));
    return value;
  }

  std::string colour(const std::vector<Token>& tok, const char* meaning) const {
    const std::string_view kw = tok[0].text;
    if (tok.size() > 1 && (tok[1].text == "spectral" || tok[1].text == "xyz"))
      fail(tok[1].column, std::string(kw) + " " + std::string(tok[1].text) +
                              " is not supported; give " + std::string(kw) + " as r g b");
    const size_t count = numbers(tok, 1, true, kw, meaning);
    if (kw == "Ka" || kw == "Kd" || kw == "Ks") inRange(tok, 1, kw, meaning, 0.0, 1.0);
    if (count == 3) return std::string(raw_);
    const Token& grey = tok[1];
    std::string spelled(raw_.substr(0, grey.column - 1 + grey.text.size()));
    for (int k = 0; k < 2; ++k) (spelled += ' ') += grey.text;
    return spelled;
  }

  static bool isOption(std::string_view o) {
    for (const char* k : {"-s", "-o", "-t", "-bm", "-boost", "-mm", "-texres", "-imfchan",
                          "-blendu", "-blendv", "-clamp", "-type", "-colorspace"})
      if (o == k) return true;
    return false;
  }

  // Fails at the value after tok[at] (or where it would be) that option tok[at] lacks.
  [[noreturn]] void needs(const std::vector<Token>& tok, size_t at, const std::string& what) const {
    fail(at + 1 < tok.size() ? tok[at + 1].column : endColumn(tok),
         std::string(tok[0].text) + " option " + std::string(tok[at].text) + " needs " + what);
  }

  float optionNumber(const std::vector<Token>& tok, size_t option, size_t at,
                     const std::string& what) const {
    float value;
    if (at >= tok.size() || !parseFloat(tok[at].text, value)) needs(tok, option, what);
    if (!std::isfinite(value))
      fail(tok[at].column, std::string(tok[0].text) + " option " + std::string(tok[option].text) +
                               " value " + quoted(tok[at].text) + " is not finite");
    return value;
  }

  // map_* [options] file: the options' values are checked and, where tinyobjloader needs
  // them, completed; the file name is the rest of the line, as tinyobjloader reads it.
  std::string texture(const std::vector<Token>& tok) {
    const std::string_view kw = tok[0].text;
    std::string options;
    bool completed = false;
    size_t i = 1;
    const auto take = [&] {
      options += ' ';
      options += tok[i++].text;
    };
    while (i < tok.size() && isOption(tok[i].text)) {
      const std::string_view o = tok[i].text;
      const size_t at = i;
      take();
      if (o == "-s" || o == "-o" || o == "-t") {
        // u [v [w]], the missing ones 1 for a scale and 0 otherwise (MTL specification).
        size_t n = 0;
        float value;
        for (; n < 3 && i < tok.size() && parseFloat(tok[i].text, value); ++n) {
          optionNumber(tok, at, i, "");
          take();
        }
        if (n == 0) needs(tok, at, "1 to 3 numbers (u [v [w]])");
        completed = completed || n < 3;
        for (; n < 3; ++n) options += o == "-s" ? " 1" : " 0";
      } else if (o == "-bm" || o == "-boost") {
        optionNumber(tok, at, i, "a number");
        take();
      } else if (o == "-mm") {
        for (int k = 0; k < 2; ++k) {
          optionNumber(tok, at, i, "2 numbers (base gain)");
          take();
        }
      } else if (o == "-texres") {
        long value;
        if (i >= tok.size() || !parseInt(tok[i].text, value)) needs(tok, at, "an integer");
        take();
      } else if (o == "-imfchan") {
        const std::string_view channels = "rgbmlz";
        if (i >= tok.size() || tok[i].text.size() != 1 ||
            channels.find(tok[i].text[0]) == channels.npos)
          needs(tok, at, "one of r, g, b, m, l, z");
        take();
      } else if (o == "-blendu" || o == "-blendv" || o == "-clamp") {
        if (i >= tok.size() || (tok[i].text != "on" && tok[i].text != "off"))
          needs(tok, at, "on or off");
        take();
      } else {  // -type, -colorspace
        if (i >= tok.size()) needs(tok, at, "a value");
        take();
      }
    }
    if (i >= tok.size()) fail(endColumn(tok), quoted(kw) + " names no texture file");
    valueColumn_ = tok[i].column;
    if (!completed) return std::string(raw_);
    std::string spelled(kw);
    spelled += options;
    spelled += ' ';
    spelled += raw_.substr(tok[i].column - 1);
    return spelled;
  }

  std::string file_;
  MtlSites* sites_;
  int material_ = -1;    // the last newmtl's, -1 before the first
  int valueColumn_ = 0;  // where the statement being checked has its first value
  std::string_view raw_;
  int lineNo_ = 0;
};

}  // namespace

std::string checkMtl(std::string_view text, const std::string& file, MtlSites* sites) {
  MtlChecker checker(file, sites);
  std::string out;
  forEachLine(text, [&](std::string_view line, int lineNo) {
    out += checker.line(line, lineNo);
    out += '\n';
  });
  return out;
}

}  // namespace obj_syntax

namespace {

std::string readText(const std::string& path, const SourceLocation& at, const std::string& what,
                     const std::string& line) {
  FileText file = readFileText(path);
  if (!file.problem.empty())
    throw Error(at, "cannot read " + what + " '" + path + "': " + file.problem, line);
  return std::move(file.text);
}

}  // namespace

ObjFile loadObjWithMaterials(const std::string& path) {
  std::string text = readText(path, SourceLocation{path}, "OBJ file", "");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<MtlLibrary> libraries;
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
      const std::string file = (dir / name).string();
      libraries.push_back(
          {file, readText(file, SourceLocation{path, lineNo, column}, "material library", line)});
    }
  }
  ObjFile out = parseObjWithMaterials(text, libraries, path);
  out.namesMtllib = namesMtllib;
  return out;
}

}  // namespace prisme
