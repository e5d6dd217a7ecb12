#pragma once
// Materials that a mesh file brings (glTF 2.0 metallic-roughness, OBJ's MTL) mapped onto
// prisme's reflection models, for shapes whose scene entry names no "material". The
// mappings are approximations, documented per function; what they drop is a warning.
#include <string>
#include <vector>

#include "core/error.h"
#include "geometry/mesh_file_loader.h"
#include "geometry/obj_loader.h"
#include "scene/scene_description.h"

namespace prisme {

// glTF 2.0 metallic-roughness (spec appendix B):
//  - metallic < 0.5: lambert, kd = baseColor. The spec's dielectric adds a specular layer
//    with Fresnel F0 = 0.04 (ior 1.5) mixed over the diffuse by F; prisme's cook_torrance
//    adds kd and ks under kd + ks <= 1, which cannot carry that mix, so the 4% highlight is
//    dropped rather than stealing from the diffuse.
//  - metallic >= 0.5: cook_torrance with GGX α = roughness² (the spec's α), kd = 0,
//    ks = baseColor and Fresnel "none": the spec's Schlick F0 = baseColor, without its rise
//    to white at grazing angles.
//  - baseColorTexture: the textured kd or ks (sRGB, times baseColorFactor);
//    metallicRoughnessTexture: the metal's roughness (linear G times roughnessFactor, squared).
// Metallic strictly between 0 and 1 is rounded (a warning in `warnings`). Throws a
// prisme::Error at `where` (the mesh file, whose directory texture paths are relative to)
// when baseColor leaves [0, 1] or a texture is missing or unreadable.
MaterialDescription gltfMaterial(const MeshFileMaterial& m, const std::string& name,
                                 const SourceLocation& where, std::vector<std::string>& warnings);

// MTL (Wavefront 1995 specification, "illum" models):
//  - illum 3, 5, 8: mirror, reflectance = Ks (white when Ks is black).
//  - illum 4, 6, 7, 9: smooth dielectric, eta = Ni (1.5 when the file gives none or Ni < 1).
//  - otherwise with Ks > 0: blinn_phong kd = Kd, ks = Ks, n = Ns (illum 2 is the
//    spec's (N.H)^Ns highlight); kd + ks scaled down to 1 where they exceed it (a warning).
//  - otherwise: lambert, kd = Kd.
// map_Kd multiplies Kd as a textured kd (lambert, blinn_phong), map_Ns multiplies Ns as the
// blinn_phong exponent; on the other models they are warnings.
MaterialDescription mtlMaterial(const ObjMaterial& m, const std::string& name,
                                const SourceLocation& where, std::vector<std::string>& warnings);

}  // namespace prisme
