#pragma once
// How a triangle mesh turns its vertex data into shading (lecture "Illumination and
// shading"): flat uses the face normal, Gouraud evaluates the light at the three vertices
// and interpolates the result, Phong interpolates the vertex normals and evaluates the
// light at every hit.
#include <string_view>

namespace prisme {

enum class ShadingMode : unsigned char { Flat, Gouraud, Phong };

// "flat", "gouraud" or "phong", the names scene files use.
constexpr std::string_view shadingModeName(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Flat:
      return "flat";
    case ShadingMode::Gouraud:
      return "gouraud";
    case ShadingMode::Phong:
      return "phong";
  }
  return "phong";
}

// How vertex normals are built from the faces around a vertex when the shape has no
// normals of its own.
enum class VertexNormalWeighting : unsigned char {
  AngleWeighted,  // Thürmer & Wüthrich 1998: independent of how the surface is split
  Mean,           // plain mean of the adjacent face normals (Gouraud 1971, the lecture's)
};

}  // namespace prisme
