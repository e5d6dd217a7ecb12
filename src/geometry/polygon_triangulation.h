#pragma once
// Triangulation of one polygon face (an OBJ "f" line with more than three corners). A fan from
// the first corner is right only for convex polygons: for an L-shape or a star it covers area
// outside the polygon and leaves parts of it open. Ear clipping (Meisters 1975; as in Eberly,
// "Triangulation by Ear Clipping", ears are tested against the reflex corners only, here
// looked up in a 2D tree) in the polygon's own plane is right for every simple polygon; a face
// of 200,000 corners takes a fraction of a second.
#include <array>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace prisme {

// Triangles as corner indices into `corners` (in order around the polygon), n - 2 of them for
// n >= 3 corners, each wound like the polygon. A self-intersecting polygon, which has no
// correct triangulation, still gets n - 2 triangles (the clipping never stalls).
//
// `work`, when given, receives how much the clipping did, the measure of its cost that does
// not depend on the machine (tests bound it to stay linear in the corner count).
struct TriangulationWork {
  uint64_t earTests = 0;     // corners tested for being an ear
  uint64_t cornerTests = 0;  // reflex corners tested against an ear's triangle
};
std::vector<std::array<uint32_t, 3>> triangulatePolygon(const std::vector<Vec3>& corners,
                                                        TriangulationWork* work = nullptr);

}  // namespace prisme
