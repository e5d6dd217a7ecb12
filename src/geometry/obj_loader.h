#pragma once
// Wavefront OBJ meshes through tinyobjloader, behind a validating pre-pass that turns
// broken input into "file.obj:LINE:COL: error: ..." diagnostics: tinyobjloader itself
// accepts garbage numbers and out-of-range indices without saying where.
#include <string>

#include "geometry/triangle_mesh.h"

namespace prisme {

// Loads every shape of the file merged into one mesh. Faces with more than 3 vertices are
// triangulated; per-corner attributes are de-indexed into unique (position, normal, uv)
// vertices. Missing normals are computed angle-weighted, NaN/zero ones replaced and
// counted in the returned mesh's report. Materials (mtllib/usemtl) are ignored.
// Throws prisme::Error naming the path (missing file) or file:line (broken content).
TriangleMesh loadObj(const std::string& path);

// Same for OBJ text already in memory; `fileName` is what diagnostics show.
TriangleMesh parseObj(const std::string& text, const std::string& fileName);

}  // namespace prisme
