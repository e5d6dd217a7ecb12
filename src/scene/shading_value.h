#pragma once
// The shading keys of a shape: "shading" (flat, gouraud, phong), "vertex_normals" (how
// normals are built at the vertices) and a sphere's "tessellation" (which turns the
// analytic sphere into a UV-sphere mesh that can be shaded in any of the three modes).
#include "geometry/triangle_mesh.h"
#include "scene/json.h"
#include "scene/json_reader.h"

namespace prisme {

struct SphereTessellation {
  int rings = 0;     // latitude bands between the poles
  int segments = 0;  // slices around the axis
};

// N (segments N, rings max(2, N/2): near-square quads at the equator) or
// {"rings": R, "segments": S}. Throws a located Error outside the bounds of shapes.h.
SphereTessellation parseTessellation(const json::Value& value);

// Where a mesh's normals come from before "vertex_normals" is applied.
enum class NormalSource {
  Faces,     // none, or an OBJ file's: "vertex_normals" builds them from the faces
  Given,     // the scene's "normals" key: "vertex_normals" would contradict it
  Analytic,  // exact, from the shape (tessellated sphere): "vertex_normals" may replace them
};

// Reads "shading" and "vertex_normals" (both optional) and applies them to the mesh:
// Gouraud and Phong need vertex normals, which are built from the faces when the mesh has
// none. Throws a located Error on unknown names and contradictory combinations.
void applyShading(json::ObjectReader& r, TriangleMesh& mesh, NormalSource source);

}  // namespace prisme
