#include "geometry/mesh_file_loader.h"

#include <assimp/material.h>
#include <assimp/mesh.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "core/error.h"
#include "geometry/ply_header.h"

namespace prisme {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

Mat4 toMat4(const aiMatrix4x4& a) {
  // assimp is row-major (a.b1 is row 2, column 1); glm is column-major.
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = a[r][c];
  return m;
}

MeshFileMaterial readMaterial(const aiMaterial& a) {
  MeshFileMaterial m;
  m.name = a.GetName().C_Str();
  aiColor4D base;
  if (a.Get(AI_MATKEY_BASE_COLOR, base) == aiReturn_SUCCESS)
    m.baseColor = Vec3(base.r, base.g, base.b);
  aiColor3D emissive;
  if (a.Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == aiReturn_SUCCESS)
    m.emissive = Vec3(emissive.r, emissive.g, emissive.b);
  ai_real f;
  if (a.Get(AI_MATKEY_OPACITY, f) == aiReturn_SUCCESS) m.opacity = float(f);
  if (a.Get(AI_MATKEY_METALLIC_FACTOR, f) == aiReturn_SUCCESS) m.metallic = float(f);
  if (a.Get(AI_MATKEY_ROUGHNESS_FACTOR, f) == aiReturn_SUCCESS) m.roughness = float(f);
  auto first = [&](aiTextureType t) {
    aiString s;
    if (a.GetTextureCount(t) == 0 || a.GetTexture(t, 0, &s) != aiReturn_SUCCESS)
      return std::string();
    return std::string(s.C_Str());
  };
  // assimp's glTF 2.0 importer files the base colour texture under BASE_COLOR and DIFFUSE,
  // metallicRoughnessTexture under UNKNOWN (AI_MATKEY_GLTF_PBRMETALLICROUGHNESS_...).
  m.baseColorTexture = first(aiTextureType_BASE_COLOR);
  const aiTextureType baseType =
      m.baseColorTexture.empty() ? aiTextureType_DIFFUSE : aiTextureType_BASE_COLOR;
  if (m.baseColorTexture.empty()) m.baseColorTexture = first(aiTextureType_DIFFUSE);
  m.metallicRoughnessTexture = first(aiTextureType_UNKNOWN);
  const aiTextureType roughType =
      m.metallicRoughnessTexture.empty() ? aiTextureType_DIFFUSE_ROUGHNESS : aiTextureType_UNKNOWN;
  if (m.metallicRoughnessTexture.empty())
    m.metallicRoughnessTexture = first(aiTextureType_DIFFUSE_ROUGHNESS);
  // What a read texture asks for that prisme does not do: it is read with uv set 0,
  // untransformed and repeating, so the file must say where that differs.
  const auto unsupported = [&](aiTextureType t, const std::string& texture, const char* what) {
    if (texture.empty()) return;
    int uvSet = 0;
    if (a.Get(AI_MATKEY_UVWSRC(t, 0), uvSet) == aiReturn_SUCCESS && uvSet != 0)
      m.unsupported.push_back(std::string(what) + " reads texCoord " + std::to_string(uvSet));
    aiUVTransform uv;
    if (a.Get(AI_MATKEY_UVTRANSFORM(t, 0), uv) == aiReturn_SUCCESS &&
        (uv.mScaling.x != 1.0f || uv.mScaling.y != 1.0f || uv.mTranslation.x != 0.0f ||
         uv.mTranslation.y != 0.0f || uv.mRotation != 0.0f))
      m.unsupported.push_back(std::string(what) + " has a KHR_texture_transform");
    int wrapU = aiTextureMapMode_Wrap, wrapV = aiTextureMapMode_Wrap;
    a.Get(AI_MATKEY_MAPPINGMODE_U(t, 0), wrapU);
    a.Get(AI_MATKEY_MAPPINGMODE_V(t, 0), wrapV);
    if (wrapU != aiTextureMapMode_Wrap || wrapV != aiTextureMapMode_Wrap)
      m.unsupported.push_back(std::string(what) + "'s sampler clamps or mirrors");
  };
  unsupported(baseType, m.baseColorTexture, "its baseColorTexture");
  unsupported(roughType, m.metallicRoughnessTexture, "its metallicRoughnessTexture");
  // Embedded images (assimp names them "*0", "*1", ...) are not read: they count as the
  // textures that are not.
  for (std::string* p : {&m.baseColorTexture, &m.metallicRoughnessTexture})
    if (!p->empty() && (*p)[0] == '*') p->clear();
  for (int t = aiTextureType_DIFFUSE; t <= AI_TEXTURE_TYPE_MAX; ++t)
    for (unsigned i = 0; i < a.GetTextureCount(static_cast<aiTextureType>(t)); ++i) {
      aiString s;
      if (a.GetTexture(static_cast<aiTextureType>(t), i, &s) != aiReturn_SUCCESS) continue;
      const std::string path = s.C_Str();
      if (path != m.baseColorTexture && path != m.metallicRoughnessTexture) m.textured = true;
    }
  return m;
}

// Exact-position welding: vertices that JoinIdenticalVertices kept apart only for their
// uvs share one computed normal, so a texture seam does not become a shading crease.
WeightedNormals weldedNormals(const TriangleMesh& mesh) {
  struct Hash {
    size_t operator()(const Vec3& p) const {
      uint32_t b[3];
      std::memcpy(b, &p, sizeof b);
      uint64_t h = b[0];
      h = h * 0x9E3779B97F4A7C15ULL ^ b[1];
      h = h * 0x9E3779B97F4A7C15ULL ^ b[2];
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Vec3, uint32_t, Hash> idOf;
  std::vector<Vec3> welded;
  std::vector<uint32_t> weldOf(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    auto [it, inserted] = idOf.try_emplace(mesh.positions[v], uint32_t(welded.size()));
    if (inserted) welded.push_back(mesh.positions[v]);
    weldOf[v] = it->second;
  }
  std::vector<glm::uvec3> tris(mesh.indices.size());
  for (size_t f = 0; f < tris.size(); ++f)
    for (int k = 0; k < 3; ++k) tris[f][k] = weldOf[mesh.indices[f][k]];
  WeightedNormals w = angleWeightedNormals(welded, tris);
  WeightedNormals out;
  out.degenerateTriangles = w.degenerateTriangles;
  out.normals.resize(mesh.positions.size());
  out.status.resize(mesh.positions.size(), NormalStatus::Ok);
  std::vector<bool> counted(welded.size(), false);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    out.normals[v] = w.normals[weldOf[v]];
    // Each welded position's trouble is counted once, however many uv copies it has.
    if (!counted[weldOf[v]]) out.status[v] = w.status[weldOf[v]];
    counted[weldOf[v]] = true;
  }
  return out;
}

void addReport(MeshReport& to, const MeshReport& from) {
  to.degenerateTriangles += from.degenerateTriangles;
  to.replacedNormals += from.replacedNormals;
  to.cancelledNormals += from.cancelledNormals;
  to.isolatedVertices += from.isolatedVertices;
}

std::string meshName(const aiMesh& m) {
  return m.mName.length == 0 ? std::string() : std::string(" of mesh '") + m.mName.C_Str() + "'";
}

void checkFinite(const aiMesh& m, const std::string& file) {
  for (unsigned v = 0; v < m.mNumVertices; ++v) {
    const aiVector3D& p = m.mVertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(SourceLocation{file},
                  "vertex " + std::to_string(v) + meshName(m) + " has a non-finite position");
  }
}

// Every triangle with corners of its own: the angle-weighted normal of a lone triangle is
// its face normal, and a degenerate one is counted as for any mesh.
void facetNormals(TriangleMesh& part) {
  TriangleMesh flat;
  for (const glm::uvec3& t : part.indices) {
    const uint32_t base = static_cast<uint32_t>(flat.positions.size());
    for (int k = 0; k < 3; ++k) {
      flat.positions.push_back(part.positions[t[k]]);
      if (!part.uvs.empty()) flat.uvs.push_back(part.uvs[t[k]]);
    }
    flat.indices.emplace_back(base, base + 1, base + 2);
  }
  flat.report = computeAngleWeightedNormals(flat);
  part = std::move(flat);
}

// One primitive in its own space, checked, with its normals made usable. `facets`: a
// primitive without normals is faceted (glTF 2.0 spec, 3.7.2.1: clients must then compute
// flat normals) rather than smoothed as PLY and OBJ meshes are.
TriangleMesh primitive(const aiMesh& m, const std::string& file, bool facets) {
  TriangleMesh part;
  part.positions.reserve(m.mNumVertices);
  for (unsigned v = 0; v < m.mNumVertices; ++v)
    part.positions.emplace_back(m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z);
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines: nothing to render
    glm::uvec3 t;
    for (int k = 0; k < 3; ++k) {
      t[k] = face.mIndices[k];
      if (t[k] >= m.mNumVertices)
        throw Error(SourceLocation{file}, "face " + std::to_string(f) + meshName(m) +
                                              " has vertex index " + std::to_string(t[k]) +
                                              " out of range (" + std::to_string(m.mNumVertices) +
                                              " vertices)");
    }
    part.indices.push_back(t);
  }
  if (m.HasTextureCoords(0)) {
    part.uvs.reserve(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v)
      part.uvs.emplace_back(m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y);
  }
  if (m.HasNormals()) {
    for (unsigned v = 0; v < m.mNumVertices; ++v)
      part.normals.emplace_back(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
    part.report = repairNormals(part);
  } else if (facets) {
    facetNormals(part);
  } else {
    WeightedNormals w = weldedNormals(part);
    part.normals = std::move(w.normals);
    part.report.degenerateTriangles = w.degenerateTriangles;
    for (NormalStatus s : w.status) {
      part.report.cancelledNormals += s == NormalStatus::Cancelled;
      part.report.isolatedVertices += s == NormalStatus::Isolated;
    }
  }
  return part;
}

void append(MeshFile& out, const TriangleMesh& part, int material) {
  const uint32_t base = static_cast<uint32_t>(out.mesh.positions.size());
  out.mesh.positions.insert(out.mesh.positions.end(), part.positions.begin(), part.positions.end());
  out.mesh.normals.insert(out.mesh.normals.end(), part.normals.begin(), part.normals.end());
  if (part.uvs.empty())
    out.mesh.uvs.resize(out.mesh.positions.size(), Vec2(0.0f));
  else
    out.mesh.uvs.insert(out.mesh.uvs.end(), part.uvs.begin(), part.uvs.end());
  for (const glm::uvec3& t : part.indices) out.mesh.indices.push_back(t + glm::uvec3(base));
  out.triangleMaterial.insert(out.triangleMaterial.end(), part.indices.size(), material);
  addReport(out.mesh.report, part.report);
}

void visit(const aiScene& scene, const aiNode& node, const Mat4& parent, bool gltf, MeshFile& out,
           bool& anyUv, const std::string& file) {
  const Mat4 world = parent * toMat4(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    TriangleMesh part = primitive(m, file, gltf);
    if (part.indices.empty()) continue;
    anyUv = anyUv || !part.uvs.empty();
    try {
      transformMesh(part, world);
    } catch (const Error& e) {
      throw Error(SourceLocation{file},
                  std::string("node '") + node.mName.C_Str() + "': " + e.what());
    }
    append(out, part, gltf ? int(m.mMaterialIndex) : -1);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    visit(scene, *node.mChildren[c], world, gltf, out, anyUv, file);
}

}  // namespace

bool isMeshFileExtension(std::string_view extension) {
  std::string e = lower(extension);
  return e == ".ply" || e == ".gltf" || e == ".glb";
}

MeshFile loadMeshFile(const std::string& path) {
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (!isMeshFileExtension(extension))
    throw Error(SourceLocation{path}, "not a mesh file assimp is used for (expected " +
                                          std::string(kMeshFileExtensions) + ")");
  if (!std::ifstream(path, std::ios::binary))
    throw Error(SourceLocation{path},
                std::string("cannot open mesh file: ") + std::strerror(errno));
  // assimp seeks and reads to the end: a device (/dev/zero) or a pipe would never end.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(SourceLocation{path}, "cannot read mesh file: it is not a regular file");
  if (extension == ".ply") checkPlyHeader(path);
  // assimp logs only through a DefaultLogger someone created; prisme creates none, so its
  // importers stay silent and everything they report reaches the user through GetErrorString.
  Assimp::Importer importer;
  // Read and validated alone first: JoinIdenticalVertices would merge a NaN vertex away
  // (NaN equals nothing), leaving a face that silently lost a corner.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    throw Error(SourceLocation{path},
                std::string("assimp cannot read the file: ") + importer.GetErrorString());
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) checkFinite(*scene->mMeshes[i], path);
  // JoinIdenticalVertices undoes the per-corner vertices some exporters write; normals are
  // not generated here (GenNormals would weight by nothing and crease at uv seams).
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw Error(SourceLocation{path},
                std::string("assimp cannot process the file: ") + importer.GetErrorString());
  MeshFile out;
  out.mesh.name = std::filesystem::path(path).stem().string();
  // PLY has no materials; assimp gives it a default one, which must not override the
  // scene's requirement that the shape name a material.
  const bool gltf = extension != ".ply";
  if (gltf)
    for (unsigned i = 0; i < scene->mNumMaterials; ++i)
      out.materials.push_back(readMaterial(*scene->mMaterials[i]));
  bool anyUv = false;
  visit(*scene, *scene->mRootNode, Mat4(1.0f), gltf, out, anyUv, path);
  if (out.mesh.indices.empty())
    throw Error(SourceLocation{path}, "the mesh file has no faces (triangles or polygons)");
  if (!anyUv) out.mesh.uvs.clear();
  if (!gltf) out.triangleMaterial.clear();
  for (int m : out.triangleMaterial)
    if (m < 0 || m >= int(out.materials.size()))
      throw Error(SourceLocation{path}, "a primitive names material " + std::to_string(m) + " of " +
                                            std::to_string(out.materials.size()));
  return out;
}

}  // namespace prisme
