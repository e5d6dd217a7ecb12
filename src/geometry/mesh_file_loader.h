#pragma once
// PLY (ASCII and binary) and glTF 2.0 (.gltf, .glb) meshes through assimp, checked the way
// the OBJ reader checks its input: a broken file is an error naming it, never a silent
// partial mesh. OBJ stays with obj_loader.h (tinyobjloader and its located pre-pass).
#include <string>
#include <string_view>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace prisme {

// A glTF 2.0 metallic-roughness material as the file gives it (glTF 2.0 spec, section
// 3.9.2): the factors, and the paths of the base colour and metallic-roughness textures as the
// file gives them (relative to it; "" for none), which the scene loader reads.
struct MeshFileMaterial {
  std::string name;
  Vec3 baseColor{1.0f};  // linear RGB, the spec's default
  float metallic = 1.0f, roughness = 1.0f;
  std::string baseColorTexture, metallicRoughnessTexture;
  bool textured = false;  // some other texture (normal, occlusion, emissive, ...), not read
  Vec3 emissive{0.0f};    // emissiveFactor, which prisme does not render from a file
  float opacity = 1.0f;   // the base colour's alpha, which prisme does not render either
  // What the file asks of the textures that are read and prisme does not do (a texCoord
  // other than 0, KHR_texture_transform, a clamped or mirrored sampler), one phrase each.
  std::vector<std::string> unsupported;
};

struct MeshFile {
  TriangleMesh mesh;  // every primitive of every node, node transforms applied
  // Per triangle, an index into materials; empty when the format carries no materials
  // (PLY), in which case the scene must give the shape a material.
  std::vector<int> triangleMaterial;
  std::vector<MeshFileMaterial> materials;
};

// True for the extensions loadMeshFile reads (".ply", ".gltf", ".glb", any case).
bool isMeshFileExtension(std::string_view extension);
inline constexpr const char* kMeshFileExtensions = ".ply, .gltf, .glb";

// Polygons are triangulated, points and lines dropped. Missing normals: a PLY's are
// computed angle-weighted over vertices welded by position (so a uv seam is no crease), as
// for OBJ; a glTF primitive without normals is faceted (its spec asks for flat normals).
// NaN/zero given normals are replaced and counted in mesh.report, as for OBJ. Throws prisme::Error
// naming the path: unreadable file (with assimp's own message), no faces, non-finite
// positions, an index out of range.
MeshFile loadMeshFile(const std::string& path);

}  // namespace prisme
