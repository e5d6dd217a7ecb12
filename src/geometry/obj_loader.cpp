#include "geometry/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/error.h"
#include "core/file_text.h"
#include "core/suggest.h"
#include "geometry/obj_syntax.h"
#include "geometry/polygon_triangulation.h"

namespace prisme {

namespace {

using obj_syntax::floatProblem;
using obj_syntax::parseFloat;
using obj_syntax::parseInt;
using obj_syntax::quoted;
using obj_syntax::Token;
using obj_syntax::tokenize;

// Checks what tinyobjloader would otherwise accept silently, so that a broken file is
// reported at the line and column where it breaks rather than rendered wrongly.
class ObjValidator {
 public:
  explicit ObjValidator(const std::string& file) : file_(file) {}

  void line(std::string_view raw, int lineNo) {
    raw_ = raw;
    lineNo_ = lineNo;
    std::vector<Token> tok = tokenize(raw);
    if (tok.empty()) return;
    std::string_view kw = tok[0].text;
    if (kw == "v") {
      numbers(tok, 3, "vertex coordinate", true);
      ++counts_[0];
    } else if (kw == "vt") {
      numbers(tok, 1, "texture coordinate", false);
      ++counts_[1];
    } else if (kw == "vn") {
      numbers(tok, 3, "normal component", false);  // NaN is repaired later, not fatal
      ++counts_[2];
    } else if (kw == "f") {
      face(tok);
      if (use_ && !use_->governsFaces) {
        use_->governsFaces = true;
        uses_.push_back(*use_);
      }
    } else if (kw == "mtllib") {
      for (size_t i = 1; i < tok.size(); ++i) mtllibs_.emplace_back(tok[i].text);
    } else if (kw == "usemtl") {
      // tinyobjloader looks the name up in the libraries of the mtllib lines above.
      use_ = MaterialUse{tok.size() > 1 ? std::string(tok[1].text) : std::string(),
                         lineNo,
                         tok.size() > 1 ? tok[1].column : obj_syntax::endColumn(tok),
                         std::string(raw),
                         !mtllibs_.empty(),
                         false};
    }
  }

  // Fails at the first usemtl that faces follow and that names none of `defined`, the
  // materials of the file's mtllib libraries. A file without mtllib lines is left to the
  // caller, which may give the mesh a material of its own.
  void checkMaterialUses(const std::vector<std::string>& defined) const {
    if (mtllibs_.empty()) return;
    for (const MaterialUse& use : uses_) {
      const SourceLocation at{file_, use.line, use.column};
      if (use.name.empty()) throw Error(at, "usemtl needs a material name", use.raw);
      if (!use.afterMtllib)
        throw Error(at,
                    "usemtl " + obj_syntax::quoted(use.name) +
                        " comes before the first mtllib line, which is where the materials "
                        "are read; move the mtllib line above it",
                    use.raw);
      if (std::find(defined.begin(), defined.end(), use.name) != defined.end()) continue;
      std::string message =
          "material " + obj_syntax::quoted(use.name) + " is not defined in the mtllib ";
      message += mtllibs_.size() == 1 ? "file " : "files ";
      for (size_t i = 0; i < mtllibs_.size(); ++i) {
        if (i > 0) message += ", ";
        message += obj_syntax::quoted(mtllibs_[i]);
      }
      if (const std::string* close = closestMatch(use.name, defined))
        message += "; did you mean " + obj_syntax::quoted(*close) + "?";
      throw Error(at, message, use.raw);
    }
  }

  // Corners per face in file order: tinyobjloader stores the count of an untriangulated face
  // in an unsigned char, which wraps for faces of more than 255 corners.
  const std::vector<uint32_t>& faceCorners() const { return faceCorners_; }

 private:
  [[noreturn]] void fail(int column, const std::string& message) const {
    throw Error(SourceLocation{file_, lineNo_, column}, message, raw_);
  }

  void numbers(const std::vector<Token>& tok, size_t minCount, const char* what,
               bool mustBeFinite) const {
    if (tok.size() - 1 < minCount)
      fail(0, quoted(tok[0].text) + " needs at least " + std::to_string(minCount) +
                  " numbers, found " + std::to_string(tok.size() - 1));
    for (size_t i = 1; i < tok.size(); ++i) {
      float value;
      if (!parseFloat(tok[i].text, value))
        fail(tok[i].column,
             std::string(what) + " " + quoted(tok[i].text) + " " + floatProblem(tok[i].text));
      if (mustBeFinite && i <= 3 && !std::isfinite(value))
        fail(tok[i].column, std::string(what) + " " + quoted(tok[i].text) + " is not finite");
    }
  }

  void face(const std::vector<Token>& tok) {
    if (tok.size() < 4)
      fail(0, "a face needs at least 3 vertices, found " + std::to_string(tok.size() - 1));
    faceCorners_.push_back(static_cast<uint32_t>(tok.size() - 1));
    for (size_t i = 1; i < tok.size(); ++i) {
      std::string_view ref = tok[i].text;
      int column = tok[i].column;
      // A trailing '/' ("2/", "2//") names an empty index, which tinyobjloader reads as
      // index 0 of a list the file may not have.
      if (ref.back() == '/')
        fail(column + static_cast<int>(ref.size()) - 1,
             std::string("face vertex ") + quoted(tok[i].text) +
                 " is not of the form v, v/vt, v//vn or v/vt/vn");
      // v, v/vt, v//vn or v/vt/vn; vt and vn are optional, v is not.
      for (int slot = 0; slot < 3 && !ref.empty(); ++slot) {
        size_t slash = ref.find('/');
        std::string_view part = ref.substr(0, slash);
        if (!part.empty() || slot == 0) index(part, slot, column, tok[i].text);
        if (slash == std::string_view::npos) break;
        column += static_cast<int>(slash) + 1;
        ref.remove_prefix(slash + 1);
        if (slot == 2)
          fail(tok[i].column, std::string("face vertex ") + quoted(tok[i].text) +
                                  " has more than three '/'-separated parts");
      }
    }
  }

  void index(std::string_view part, int slot, int column, std::string_view whole) const {
    static const char* const kWhat[3] = {"face index", "texture coordinate index", "normal index"};
    static const char* const kNoun[3] = {"vertices", "texture coordinates", "normals"};
    long value;
    if (!parseInt(part, value))
      fail(column, std::string("face vertex ") + quoted(whole) +
                       " is not of the form v, v/vt, v//vn or v/vt/vn");
    const long count = counts_[slot];
    if (value == 0)
      fail(column, std::string(kWhat[slot]) + " 0 is invalid (OBJ indices start at 1)");
    // Negative indices count back from the last element defined so far.
    long resolved = value > 0 ? value - 1 : count + value;
    if (resolved < 0 || resolved >= count)
      fail(column, std::string(kWhat[slot]) + " " + std::string(part) +
                       " out of range (the file has " + std::to_string(count) + " " + kNoun[slot] +
                       " up to this line)");
  }

  struct MaterialUse {
    std::string name;
    int line, column;
    std::string raw;
    bool afterMtllib;   // an mtllib line comes before it
    bool governsFaces;  // a face follows it
  };

  std::string file_;
  std::string_view raw_;
  int lineNo_ = 0;
  long counts_[3] = {0, 0, 0};  // v, vt, vn
  std::vector<uint32_t> faceCorners_;
  std::vector<std::string> mtllibs_;  // as the mtllib lines name them
  std::optional<MaterialUse> use_;    // the last usemtl
  std::vector<MaterialUse> uses_;     // those that faces follow
};

ObjValidator validateObj(const std::string& text, const std::string& file) {
  ObjValidator validator(file);
  obj_syntax::forEachLine(text,
                          [&](std::string_view line, int lineNo) { validator.line(line, lineNo); });
  return validator;
}

struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = static_cast<uint32_t>(k.v);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<uint32_t>(k.n);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<uint32_t>(k.t);
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

// `triangleMaterial`, when given, receives each triangle's usemtl index (-1: none).
TriangleMesh buildMesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
                       const std::vector<uint32_t>& faceCorners, const std::string& file,
                       std::vector<int>* triangleMaterial = nullptr) {
  TriangleMesh mesh;
  mesh.name = std::filesystem::path(file).stem().string();
  std::unordered_map<CornerKey, uint32_t, CornerHash> vertexOf;
  std::vector<int> objPosition, objNormal;  // per output vertex; -1 = none
  bool anyUv = false;
  // The pre-pass checked every index against the counts in the file; this holds it to what
  // tinyobjloader actually read, so no disagreement between the two reads out of bounds.
  const auto within = [](int index, size_t values, size_t perItem) {
    return index < 0 || size_t(index) < values / perItem;
  };
  auto vertex = [&](const tinyobj::index_t& c) {
    if (c.vertex_index < 0 || !within(c.vertex_index, attrib.vertices.size(), 3) ||
        !within(c.normal_index, attrib.normals.size(), 3) ||
        !within(c.texcoord_index, attrib.texcoords.size(), 2))
      throw Error(SourceLocation{file}, "faces as read by tinyobjloader do not match the file");
    CornerKey key{c.vertex_index, c.normal_index, c.texcoord_index};
    auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(mesh.positions.size()));
    if (inserted) {
      const float* p = &attrib.vertices[3 * size_t(c.vertex_index)];
      mesh.positions.emplace_back(p[0], p[1], p[2]);
      Vec2 uv(0.0f);
      if (c.texcoord_index >= 0) {
        uv = Vec2(attrib.texcoords[2 * size_t(c.texcoord_index)],
                  attrib.texcoords[2 * size_t(c.texcoord_index) + 1]);
        anyUv = true;
      }
      mesh.uvs.push_back(uv);
      objPosition.push_back(c.vertex_index);
      objNormal.push_back(c.normal_index);
    }
    return it->second;
  };
  // Faces as the file gives them (tinyobjloader's own triangulation is a fan, wrong for
  // non-convex polygons, and slow for long ones): ear clipping in the face's plane.
  std::vector<Vec3> polygon;
  size_t face = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
    size_t offset = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face) {
      size_t count = face < faceCorners.size() ? faceCorners[face] : 0;
      if (count % 256 != shape.mesh.num_face_vertices[f] || offset + count > idx.size())
        throw Error(SourceLocation{file}, "faces as read by tinyobjloader do not match the file");
      const size_t before = mesh.indices.size();
      if (count == 3) {
        mesh.indices.emplace_back(vertex(idx[offset]), vertex(idx[offset + 1]),
                                  vertex(idx[offset + 2]));
      } else {
        polygon.clear();
        for (size_t k = 0; k < count; ++k) {
          const int v = idx[offset + k].vertex_index;
          if (v < 0 || !within(v, attrib.vertices.size(), 3))
            throw Error(SourceLocation{file},
                        "faces as read by tinyobjloader do not match the file");
          const float* p = &attrib.vertices[3 * size_t(v)];
          polygon.emplace_back(p[0], p[1], p[2]);
        }
        for (const auto& t : triangulatePolygon(polygon))
          mesh.indices.emplace_back(vertex(idx[offset + t[0]]), vertex(idx[offset + t[1]]),
                                    vertex(idx[offset + t[2]]));
      }
      if (triangleMaterial)
        triangleMaterial->insert(
            triangleMaterial->end(), mesh.indices.size() - before,
            f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1);
      offset += count;
    }
  }
  if (mesh.indices.empty()) throw Error(SourceLocation{file}, "the OBJ file has no faces");
  if (!anyUv) mesh.uvs.clear();

  // Computed normals are built on the OBJ's position indices, not the de-indexed
  // vertices, so that a uv seam does not turn into a shading crease.
  std::vector<Vec3> objPositions(attrib.vertices.size() / 3);
  for (size_t i = 0; i < objPositions.size(); ++i)
    objPositions[i] =
        Vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  std::vector<glm::uvec3> objTriangles(mesh.indices.size());
  for (size_t f = 0; f < mesh.indices.size(); ++f)
    for (int k = 0; k < 3; ++k) objTriangles[f][k] = uint32_t(objPosition[mesh.indices[f][k]]);
  WeightedNormals computed = angleWeightedNormals(objPositions, objTriangles);

  mesh.report.degenerateTriangles = computed.degenerateTriangles;
  mesh.normals.resize(mesh.positions.size());
  std::vector<bool> statusCounted(objPositions.size(), false);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    if (int n = objNormal[v]; n >= 0) {
      Vec3 given(attrib.normals[3 * size_t(n)], attrib.normals[3 * size_t(n) + 1],
                 attrib.normals[3 * size_t(n) + 2]);
      if (usableNormal(given)) {
        mesh.normals[v] = normalisedInDouble(given);
        continue;
      }
      ++mesh.report.replacedNormals;
    }
    int p = objPosition[v];
    mesh.normals[v] = computed.normals[p];
    if (!statusCounted[p]) {
      statusCounted[p] = true;
      mesh.report.cancelledNormals += computed.status[p] == NormalStatus::Cancelled;
      mesh.report.isolatedVertices += computed.status[p] == NormalStatus::Isolated;
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh parseObj(const std::string& text, const std::string& fileName) {
  std::vector<uint32_t> faceCorners = validateObj(text, fileName).faceCorners();
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // buildMesh triangulates, correctly for non-convex faces
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config))
    throw Error(SourceLocation{fileName}, "tinyobjloader: " + reader.Error());
  return buildMesh(reader.GetAttrib(), reader.GetShapes(), faceCorners, fileName);
}

ObjFile parseObjWithMaterials(const std::string& text, const std::vector<MtlLibrary>& libraries,
                              const std::string& fileName) {
  std::string mtlText;
  obj_syntax::MtlSites sites;
  for (const MtlLibrary& library : libraries)
    mtlText += obj_syntax::checkMtl(library.text, library.file, &sites);
  const ObjValidator validator = validateObj(text, fileName);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, mtlText, config))
    throw Error(SourceLocation{fileName}, "tinyobjloader: " + reader.Error());
  std::vector<std::string> defined;
  for (const tinyobj::material_t& m : reader.GetMaterials()) defined.push_back(m.name);
  validator.checkMaterialUses(defined);
  ObjFile out;
  out.mesh = buildMesh(reader.GetAttrib(), reader.GetShapes(), validator.faceCorners(), fileName,
                       &out.triangleMaterial);
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    ObjMaterial o;
    o.name = m.name;
    o.kd = Vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
    o.ks = Vec3(m.specular[0], m.specular[1], m.specular[2]);
    o.ns = m.shininess;
    o.ni = m.ior;
    o.illum = m.illum;
    o.ke = Vec3(m.emission[0], m.emission[1], m.emission[2]);
    o.dissolve = m.dissolve;
    auto map = [](const std::string& file, const tinyobj::texture_option_t& opt) {
      ObjMaterial::Map result;
      result.file = file;
      result.scale = Vec2(static_cast<float>(opt.scale[0]), static_cast<float>(opt.scale[1]));
      result.offset =
          Vec2(static_cast<float>(opt.origin_offset[0]), static_cast<float>(opt.origin_offset[1]));
      result.channel = opt.imfchan;
      return result;
    };
    o.mapKd = map(m.diffuse_texname, m.diffuse_texopt);
    o.mapNs = map(m.specular_highlight_texname, m.specular_highlight_texopt);
    o.textured = !m.specular_texname.empty() || !m.bump_texname.empty() ||
                 !m.alpha_texname.empty() || !m.roughness_texname.empty() ||
                 !m.metallic_texname.empty() || !m.ambient_texname.empty() ||
                 !m.normal_texname.empty() || !m.emissive_texname.empty() ||
                 !m.displacement_texname.empty() || !m.reflection_texname.empty();
    out.materials.push_back(o);
  }
  // Material k is the k-th newmtl (tinyobjloader lists one per newmtl, in file order).
  if (out.materials.size() == size_t(sites.materials))
    for (const obj_syntax::MtlSite& site : sites.sites)
      out.materials[static_cast<size_t>(site.material)].sites[site.keyword] = {site.at, site.line};
  return out;
}

TriangleMesh loadObj(const std::string& path) {
  FileText file = readFileText(path);
  if (!file.problem.empty())
    throw Error(SourceLocation{path}, "cannot read OBJ file: " + file.problem);
  return parseObj(file.text, path);
}

}  // namespace prisme
