// The directives, one branch each: transforms, attributes, includes, named things, and the
// hand-off of cameras, shapes, materials and lights to their translators.
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/input_files.h"
#include "core/suggest.h"
#include "scene/pbrt/pbrt_converter.h"

namespace prisme::pbrt {
namespace {

constexpr int kMaxIncludeDepth = 32;  // an Include cycle must give an error, not a crash

const std::vector<std::string>& directiveNames() {
  static const std::vector<std::string> names{"Accelerator",
                                              "ActiveTransform",
                                              "AreaLightSource",
                                              "Attribute",
                                              "AttributeBegin",
                                              "AttributeEnd",
                                              "Camera",
                                              "ColorSpace",
                                              "ConcatTransform",
                                              "CoordinateSystem",
                                              "CoordSysTransform",
                                              "Film",
                                              "Identity",
                                              "Import",
                                              "Include",
                                              "Integrator",
                                              "LightSource",
                                              "LookAt",
                                              "MakeNamedMaterial",
                                              "MakeNamedMedium",
                                              "Material",
                                              "MediumInterface",
                                              "NamedMaterial",
                                              "ObjectBegin",
                                              "ObjectEnd",
                                              "ObjectInstance",
                                              "Option",
                                              "PixelFilter",
                                              "ReverseOrientation",
                                              "Rotate",
                                              "Sampler",
                                              "Scale",
                                              "Shape",
                                              "Texture",
                                              "Transform",
                                              "TransformBegin",
                                              "TransformEnd",
                                              "TransformTimes",
                                              "Translate",
                                              "WorldBegin",
                                              "WorldEnd"};
  return names;
}

// pbrt-v4's LookAt (Pharr, Jakob, Humphreys, PBR 4th ed., section 3.9.5): camera-from-world
// with right = normalize(up) x dir, a left-handed basis in pbrt's convention.
Mat4d lookAt(glm::dvec3 eye, glm::dvec3 look, glm::dvec3 up, const Loc& at) {
  glm::dvec3 dir = look - eye;
  if (glm::length(dir) == 0.0) throw at.error("LookAt: the eye and the point looked at coincide");
  dir = glm::normalize(dir);
  if (glm::length(up) == 0.0 || glm::length(glm::cross(glm::normalize(up), dir)) < 1e-9)
    throw at.error("LookAt: the up vector is zero or parallel to the view direction");
  glm::dvec3 right = glm::normalize(glm::cross(glm::normalize(up), dir));
  glm::dvec3 newUp = glm::cross(dir, right);
  Mat4d worldFromCamera(glm::dvec4(right, 0.0), glm::dvec4(newUp, 0.0), glm::dvec4(dir, 0.0),
                        glm::dvec4(eye, 1.0));
  return glm::inverse(worldFromCamera);
}

}  // namespace

void Converter::directive(const Token& word, Tokenizer& tokens, int depth) {
  const std::string& d = word.text;
  const Loc& at = word.loc;
  auto typed = [&](const char* what) {
    std::string type = string(tokens, word, what);
    return std::make_pair(type, parseParams(tokens));
  };
  // Finite numbers can still multiply past a double's range (1e308 on a diagonal, twice):
  // refused at the directive that overflows, not as an "inf" in the converted document.
  auto concat = [&](const Mat4d& m) {
    const Mat4d product = gs_.ctm * m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(product[c][r]))
          throw at.error(d + " takes the current transformation beyond a double's range");
    gs_.ctm = product;
  };
  // Rendering options belong before WorldBegin (pbrt-v4 refuses them after it); read there,
  // a Film would reset what an earlier one set.
  if (worldBegun_ && (d == "Film" || d == "Sampler" || d == "Integrator" || d == "PixelFilter"))
    throw at.error(d + " after WorldBegin; pbrt places it before");
  if (d == "Translate") {
    std::vector<double> v = numbers(tokens, word, 3);
    concat(glm::translate(Mat4d(1.0), glm::dvec3(v[0], v[1], v[2])));
  } else if (d == "Scale") {
    std::vector<double> v = numbers(tokens, word, 3);
    concat(glm::scale(Mat4d(1.0), glm::dvec3(v[0], v[1], v[2])));
  } else if (d == "Rotate") {
    std::vector<double> v = numbers(tokens, word, 4);
    glm::dvec3 axis(v[1], v[2], v[3]);
    if (glm::length(axis) == 0.0) throw at.error("Rotate: the axis is zero");
    concat(glm::rotate(Mat4d(1.0), glm::radians(v[0]), glm::normalize(axis)));
  } else if (d == "LookAt") {
    std::vector<double> v = numbers(tokens, word, 9);
    concat(lookAt({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, at));
  } else if (d == "Transform" || d == "ConcatTransform") {
    // 16 numbers, column by column: the translation is the 13th to 15th.
    std::vector<double> v = numbers(tokens, word, 16);
    Mat4d m = glm::make_mat4(v.data());
    if (d == "Transform") gs_.ctm = Mat4d(1.0);
    concat(m);
  } else if (d == "Identity") {
    gs_.ctm = Mat4d(1.0);
  } else if (d == "CoordinateSystem") {
    coordinateSystems_[string(tokens, word, "a name")] = gs_.ctm;
  } else if (d == "CoordSysTransform") {
    Loc nameLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "a name");
    auto it = coordinateSystems_.find(name);
    if (it == coordinateSystems_.end())
      unsupported(nameLoc, "CoordSysTransform/" + name,
                  "no coordinate system named '" + name + "'; CoordSysTransform skipped");
    else
      gs_.ctm = it->second;
  } else if (d == "AttributeBegin" || d == "TransformBegin") {
    if (d == "AttributeBegin")
      stack_.emplace_back(gs_, at);
    else
      transformStack_.emplace_back(gs_.ctm, at);
  } else if (d == "AttributeEnd") {
    if (stack_.empty()) throw at.error("AttributeEnd without a matching AttributeBegin");
    gs_ = stack_.back().first;
    stack_.pop_back();
  } else if (d == "TransformEnd") {
    if (transformStack_.empty()) throw at.error("TransformEnd without a matching TransformBegin");
    gs_.ctm = transformStack_.back().first;
    transformStack_.pop_back();
  } else if (d == "ReverseOrientation") {
    gs_.reverseOrientation = !gs_.reverseOrientation;
  } else if (d == "Camera") {
    auto [type, params] = typed("a camera type");
    camera(type, params, at);
  } else if (d == "Film") {
    auto [type, params] = typed("a film type");
    film(type, params, at);
  } else if (d == "Sampler") {
    auto [type, params] = typed("a sampler type");
    sampler(type, params, at);
  } else if (d == "Integrator") {
    auto [type, params] = typed("an integrator type");
    integrator(type, params, at);
  } else if (d == "PixelFilter") {
    auto [type, params] = typed("a filter type");
    pixelFilter(type, params, at);
  } else if (d == "Option") {
    // pbrt-v4: a "type name" string and one value (true, a number, a string, or one in
    // brackets). Rendering options of pbrt's own (disablepixeljitter, seed, ...).
    std::string name = string(tokens, word, "an option's \"type name\"");
    Token value = tokens.next();
    if (value.kind == Token::Kind::Open) {
      value = tokens.next();
      if (tokens.next().kind != Token::Kind::Close)
        throw value.loc.error("Option \"" + name + "\" takes one value in its brackets");
    }
    if (value.kind == Token::Kind::End || value.kind == Token::Kind::Close)
      throw value.loc.error("Option \"" + name + "\" has no value");
    unsupported(at, "Option/" + name,
                "Option \"" + name + "\" is not supported by the importer; skipped");
  } else if (d == "Accelerator" || d == "ColorSpace" || d == "MakeNamedMedium" ||
             d == "Attribute") {
    std::string arg = string(tokens, word, "a name");
    ParamList params = parseParams(tokens);
    if (d == "ColorSpace" && arg == "srgb") return;
    // The acceleration structure is prisme's own choice: nothing is lost.
    if (d == "Accelerator") return;
    unsupported(at, d, d + " is not supported by the importer; skipped");
  } else if (d == "MediumInterface") {
    string(tokens, word, "a medium name");
    if (tokens.peek().kind == Token::Kind::String) tokens.next();
    unsupported(at, d, "participating media are not supported by the importer; skipped");
  } else if (d == "ActiveTransform") {
    Token t = tokens.next();
    if (t.kind != Token::Kind::Word ||
        (t.text != "All" && t.text != "StartTime" && t.text != "EndTime"))
      throw t.loc.error("ActiveTransform takes All, StartTime or EndTime");
    if (t.text != "All")
      unsupported(at, d,
                  "motion blur (ActiveTransform " + t.text +
                      ") is not supported; both times use the same transform");
  } else if (d == "TransformTimes") {
    numbers(tokens, word, 2);
    unsupported(at, d, "TransformTimes (motion blur) is not supported; skipped");
  } else if (d == "WorldBegin") {
    if (worldBegun_) throw at.error("a second WorldBegin; a pbrt scene has one");
    decideMirror();
    worldBegun_ = true;
    // pbrt-v4 resets the CTM and names the world and camera coordinate systems.
    gs_.ctm = Mat4d(1.0);
    coordinateSystems_["world"] = gs_.ctm;
  } else if (d == "WorldEnd") {
    // pbrt-v3's end of the scene; pbrt-v4 ends at the end of the file.
  } else if (d == "Include" || d == "Import") {
    Loc fileLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "a file name");
    if (depth >= kMaxIncludeDepth)
      throw fileLoc.error("Include nested more than " + std::to_string(kMaxIncludeDepth) +
                          " deep (does a file include itself?)");
    std::filesystem::path p(name);
    if (!p.is_absolute()) p = std::filesystem::path(at.file->path).parent_path() / p;
    recordInputFile(p);
    std::error_code ec;
    if (!std::filesystem::exists(p, ec))
      throw fileLoc.error(d + " file '" + name + "' not found (resolved to " +
                          p.lexically_normal().string() + ")");
    parse(readPbrtSource(p, &fileLoc), depth + 1);
  } else if (d == "Material") {
    auto [type, params] = typed("a material type");
    std::optional<JsonOut> m = material(type, params, at, "Material \"" + type + "\"");
    gs_.materialSet = true;
    gs_.material =
        m ? addMaterial("pbrt_material_" + std::to_string(++anonymousMaterials_), *m, at) : "";
  } else if (d == "MakeNamedMaterial") {
    Loc nameLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "a material name");
    ParamList params = parseParams(tokens);
    const Param* typeParam = params.find("type");
    if (!typeParam) throw nameLoc.error("MakeNamedMaterial '" + name + "' needs \"string type\"");
    std::string type = params.getString("type", "");
    if (namedMaterials_.count(name))
      throw nameLoc.error("material '" + name + "' is defined twice (first at " +
                          namedMaterials_[name].where() + ")");
    namedMaterials_.emplace(name, nameLoc);
    std::optional<JsonOut> m = material(type, params, at, "MakeNamedMaterial \"" + name + "\"");
    if (m) addMaterial(name, *m, nameLoc);
  } else if (d == "NamedMaterial") {
    Loc nameLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "a material name");
    if (!namedMaterials_.count(name)) {
      std::vector<std::string> known;
      for (const auto& [n, l] : namedMaterials_) known.push_back(n);
      const std::string* close = closestMatch(name, known);
      throw nameLoc.error("unknown named material '" + name + "'" +
                          (close ? "; did you mean '" + *close + "'?" : ""));
    }
    gs_.materialSet = true;
    gs_.material = materials_.find(name) ? name : "";
  } else if (d == "Texture") {
    std::string name = string(tokens, word, "a texture name");
    std::string kind = string(tokens, word, "\"spectrum\" or \"float\"");
    std::string cls = string(tokens, word, "a texture class");
    ParamList params = parseParams(tokens);
    if (kind != "spectrum" && kind != "float")
      throw at.error("Texture '" + name + "' must be \"spectrum\" or \"float\", found \"" + kind +
                     "\"");
    texture(name, kind, cls, params, at);
  } else if (d == "Shape") {
    auto [type, params] = typed("a shape type");
    decideMirror();
    ShapeRecord record{type, std::move(params), gs_, at};
    if (currentObject_)
      currentObject_->push_back(std::move(record));
    else
      shape(std::move(record), Mat4d(1.0));
  } else if (d == "ObjectBegin") {
    Loc nameLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "an object name");
    if (currentObject_) throw at.error("ObjectBegin inside another ObjectBegin");
    if (objects_.count(name)) throw nameLoc.error("object '" + name + "' is defined twice");
    stack_.emplace_back(gs_, at);
    currentObject_ = &objects_[name];
  } else if (d == "ObjectEnd") {
    if (!currentObject_) throw at.error("ObjectEnd without a matching ObjectBegin");
    currentObject_ = nullptr;
    if (stack_.empty()) throw at.error("ObjectEnd without a matching ObjectBegin");
    gs_ = stack_.back().first;
    stack_.pop_back();
  } else if (d == "ObjectInstance") {
    Loc nameLoc = tokens.peek().loc;
    std::string name = string(tokens, word, "an object name");
    auto it = objects_.find(name);
    if (it == objects_.end()) throw nameLoc.error("unknown object '" + name + "'");
    if (currentObject_) throw at.error("ObjectInstance inside ObjectBegin");
    // Flattened: each shape of the object, in world space under this instance's CTM.
    for (const ShapeRecord& r : it->second) shape(r, gs_.ctm);
  } else if (d == "LightSource") {
    auto [type, params] = typed("a light type");
    decideMirror();
    light(type, params, at);
  } else if (d == "AreaLightSource") {
    auto [type, params] = typed("an area light type");
    areaLight(type, params, at);
  } else {
    const std::string* close = closestMatch(d, directiveNames());
    throw at.error("unknown directive '" + d + "'" +
                   (close ? "; did you mean '" + *close + "'?" : ""));
  }
}

}  // namespace prisme::pbrt
