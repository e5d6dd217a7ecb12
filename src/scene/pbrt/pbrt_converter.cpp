#include "scene/pbrt/pbrt_converter.h"

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "core/file_text.h"

namespace prisme::pbrt {

std::shared_ptr<const SourceFile> readPbrtSource(const std::filesystem::path& path,
                                                 const Loc* from) {
  FileText file = readFileText(path.string());
  if (!file.problem.empty()) {
    std::string message = "cannot read pbrt file '" + path.string() + "': " + file.problem;
    if (from) throw from->error(message);
    throw Error(message);
  }
  return std::make_shared<SourceFile>(SourceFile{path.string(), std::move(file.text)});
}

Converter::Converter(const ConvertOptions& options, const std::filesystem::path& jsonPath)
    : options_(options), jsonPath_(jsonPath), jsonDir_(jsonPath.parent_path()) {}

void Converter::unsupported(const Loc& at, const std::string& key, const std::string& message) {
  if (auto it = reported_.find(key); it != reported_.end()) {
    ++repeats_[it->second];
    return;
  }
  reported_.emplace(key, warnings_.size());
  warnings_.push_back(at.warning(message));
  repeats_.push_back(0);
}

void Converter::note(const Loc& at, const std::string& message) {
  notes_.push_back(at.where() + ": note: " + message);
}

void Converter::reportUnused(const ParamList& params, const std::string& directive) {
  for (const Param* p : params.unused())
    unsupported(p->loc, directive + "/" + p->name,
                "parameter '" + p->type + " " + p->name + "' of " + directive +
                    " is not supported by the importer; skipped");
}

std::filesystem::path Converter::resolveAsset(const std::string& name) const {
  // pbrt-v4 resolves file names against the directory of the scene file it was started on.
  std::filesystem::path p(name);
  return p.is_absolute() ? p : sceneDir_ / p;
}

std::string Converter::assetPath(const std::string& name) const {
  if (std::filesystem::path(name).is_absolute()) return name;
  // Both made absolute, so that a relative scene directory and an absolute document
  // directory (or the reverse) still give the path between them.
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(resolveAsset(name), ec);
  std::filesystem::path base = std::filesystem::absolute(jsonDir_.empty() ? "." : jsonDir_, ec);
  std::filesystem::path rel = p.lexically_normal().lexically_proximate(base.lexically_normal());
  return rel.empty() ? p.string() : rel.generic_string();
}

void Converter::decideMirror() {
  if (mirrorDecided_) return;
  mirrorDecided_ = true;
  // pbrt's camera space has x to the right of the image, y up and z ahead. prisme's image
  // right is view x up; when the camera's basis makes that the image left, the whole world
  // is mirrored in x so that the image is the same, not its mirror image.
  Mat4d c = glm::inverse(cameraFromWorld_.value_or(Mat4d(1.0)));
  glm::dvec3 right(c[0]), up(c[1]), ahead(c[2]);
  mirror_ = glm::dot(glm::cross(ahead, up), right) < 0.0;
}

Mat4d Converter::world(const Mat4d& m) const {
  return mirror_ ? glm::scale(Mat4d(1.0), glm::dvec3(-1.0, 1.0, 1.0)) * m : m;
}

double Converter::number(Tokenizer& tokens, const Token& at) {
  const Token& t = tokens.peek();
  if (t.kind != Token::Kind::Number)
    throw t.loc.error(at.text + " expects a number here, found " +
                      (t.kind == Token::Kind::End ? "end of input" : "'" + t.text + "'"));
  return tokens.next().number;
}

std::vector<double> Converter::numbers(Tokenizer& tokens, const Token& at, size_t count) {
  bool bracket = tokens.peek().kind == Token::Kind::Open;
  if (bracket) tokens.next();
  std::vector<double> v;
  for (size_t i = 0; i < count; ++i) v.push_back(number(tokens, at));
  if (bracket) {
    if (tokens.peek().kind != Token::Kind::Close)
      throw tokens.peek().loc.error(at.text + " takes " + std::to_string(count) +
                                    " numbers; expected ']'");
    tokens.next();
  }
  return v;
}

std::string Converter::string(Tokenizer& tokens, const Token& at, const char* what) {
  const Token& t = tokens.peek();
  if (t.kind != Token::Kind::String)
    throw t.loc.error(at.text + " expects " + what + " (a quoted string), found " +
                      (t.kind == Token::Kind::End ? "end of input" : "'" + t.text + "'"));
  return tokens.next().text;
}

void Converter::parse(std::shared_ptr<const SourceFile> file, int depth) {
  if (depth == 0) {
    sceneDir_ = std::filesystem::path(file->path).parent_path();
    sceneName_ = std::filesystem::path(file->path).filename().string();
  }
  Tokenizer tokens(file);
  for (;;) {
    Token t = tokens.next();
    if (t.kind == Token::Kind::End) break;
    if (t.kind != Token::Kind::Word)
      throw t.loc.error("expected a directive, found " + (t.kind == Token::Kind::String
                                                              ? "the string \"" + t.text + "\""
                                                              : "'" + t.text + "'"));
    directive(t, tokens, depth);
  }
}

Conversion Converter::finish() {
  if (!stack_.empty()) throw stack_.back().second.error("AttributeBegin without AttributeEnd");
  if (currentObject_) throw Error("ObjectBegin without ObjectEnd at the end of the scene");
  decideMirror();
  JsonOut doc;
  doc.set("camera", cameraJson());
  // pbrt-v4's defaults when the scene names no sampler or integrator: 16 samples per pixel,
  // a path tracer to depth 5.
  if (!render_.find("spp")) render_.set("spp", 16);
  if (!render_.find("max_depth")) render_.set("max_depth", 5);
  if (!render_.find("integrator")) render_.set("integrator", "path");
  doc.set("render", render_);
  if (!materials_.members().empty()) doc.set("materials", materials_);
  doc.set("shapes", shapes_);
  if (!lights_.items().empty()) doc.set("lights", lights_);
  Conversion c;
  c.json =
      "// Converted from the pbrt-v4 scene " + sceneName_ + " by prisme convert.\n" + doc.print();
  for (size_t i = 0; i < warnings_.size(); ++i)
    c.warnings.push_back(
        warnings_[i] +
        (repeats_[i] ? "\n  (and " + std::to_string(repeats_[i]) + " more like it)" : ""));
  c.notes = notes_;
  if (options_.strict && !c.warnings.empty()) {
    // Under --strict each unsupported feature is an error at its place.
    std::string all;
    for (std::string w : c.warnings) {
      if (size_t at = w.find(": warning: "); at != std::string::npos)
        w.replace(at, 11, ": error: ");
      all += w + "\n";
    }
    throw Error(all + "prisme: error: --strict: " + std::to_string(c.warnings.size()) +
                " unsupported feature" + (c.warnings.size() == 1 ? "" : "s") +
                " reported above; nothing converted (without --strict each is handled as its "
                "message says)");
  }
  return c;
}

Conversion convertFile(const std::string& pbrtPath, const std::string& jsonPath,
                       const ConvertOptions& options) {
  Converter c(options, jsonPath);
  c.parse(readPbrtSource(pbrtPath, nullptr), 0);
  return c.finish();
}

Conversion convertText(std::string text, const std::string& fileName, const std::string& jsonPath,
                       const ConvertOptions& options) {
  Converter c(options, jsonPath);
  c.parse(std::make_shared<SourceFile>(SourceFile{fileName, std::move(text)}), 0);
  return c.finish();
}

}  // namespace prisme::pbrt
