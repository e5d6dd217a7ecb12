#pragma once
// Procedural meshes: quads and triangle lists for test scenes and emitters, and a
// UV sphere whose size is chosen by triangle count for the intersection benchmarks.
#include <vector>

#include "geometry/triangle_mesh.h"

namespace prisme {

// Two triangles (p0,p1,p2) and (p0,p2,p3) with uvs (0,0),(1,0),(1,1),(0,1) at the corners;
// counter-clockwise corners give the front face. Flat shaded.
TriangleMesh makeQuad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);

// Flat-shaded mesh from raw data; throws prisme::Error on an out-of-range index.
TriangleMesh makeTriangleList(std::vector<Vec3> positions, std::vector<glm::uvec3> indices);

// Latitude-longitude sphere with about `targetTriangles` triangles (at least 12), outward
// winding, exact smooth normals and uv = (phi / 2pi, theta / pi) with theta measured from
// +y -- the same parameterisation EmbreeScene uses for analytic spheres.
TriangleMesh makeUvSphere(Vec3 center, float radius, int targetTriangles);

}  // namespace prisme
