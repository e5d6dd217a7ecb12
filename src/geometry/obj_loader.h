#pragma once
// Wavefront OBJ meshes through tinyobjloader, behind a validating pre-pass that turns
// broken input into "file.obj:LINE:COL: error: ..." diagnostics: tinyobjloader itself
// accepts garbage numbers and out-of-range indices without saying where.
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/triangle_mesh.h"

namespace prisme {

// Loads every shape of the file merged into one mesh. Faces with more than 3 vertices are
// triangulated; per-corner attributes are de-indexed into unique (position, normal, uv)
// vertices. Missing normals are computed angle-weighted, NaN/zero ones replaced and
// counted in the returned mesh's report. Materials (mtllib/usemtl) are ignored here;
// loadObjWithMaterials reads them.
// Throws prisme::Error naming the path (missing file) or file:line (broken content).
TriangleMesh loadObj(const std::string& path);

// Same for OBJ text already in memory; `fileName` is what diagnostics show.
TriangleMesh parseObj(const std::string& text, const std::string& fileName);

// An MTL material as the file gives it (Wavefront MTL specification).
struct ObjMaterial {
  std::string name;
  Vec3 kd{0.0f}, ks{0.0f};     // Kd, Ks
  float ns = 0.0f, ni = 1.0f;  // Ns (specular exponent), Ni (index of refraction)
  int illum = 0;
  Vec3 ke{0.0f};          // Ke (emission), which prisme does not render from a file
  float dissolve = 1.0f;  // d (1 - Tr): opacity, which prisme does not render either
  // map_Kd and map_Ns as the file gives them (relative to the MTL; "" for none), with their
  // -s and -o (u, v) and -imfchan options.
  struct Map {
    std::string file;
    Vec2 scale{1.0f}, offset{0.0f};
    char channel = 'l';
  };
  Map mapKd, mapNs;
  bool textured = false;  // some other map_* (map_Ks, map_Pr, bump, ...) names a texture
  // Where its MTL file states each keyword (the last statement of each), so that what is
  // found wrong in building the material is said at its line; empty when not read from a file.
  struct Site {
    SourceLocation at;
    std::string line;
  };
  std::map<std::string, Site> sites;
};

struct ObjFile {
  TriangleMesh mesh;
  std::vector<int> triangleMaterial;  // per triangle, into materials; -1: no usemtl
  std::vector<ObjMaterial> materials;
  bool namesMtllib = false;  // the OBJ has an mtllib line
};

// The contents of one file an mtllib line names; `file` is what diagnostics show.
struct MtlLibrary {
  std::string file;
  std::string text;
};

// The OBJ with the materials of its mtllib files, read from `libraries`. A malformed number
// in a library is an error at its line there; a usemtl that faces follow and that names a
// material none of the libraries defines is an error at the usemtl line.
ObjFile parseObjWithMaterials(const std::string& text, const std::vector<MtlLibrary>& libraries,
                              const std::string& fileName);

// Reads the file and every mtllib it names (relative to the OBJ's directory); a missing
// material library is an error at its mtllib line.
ObjFile loadObjWithMaterials(const std::string& path);

}  // namespace prisme
