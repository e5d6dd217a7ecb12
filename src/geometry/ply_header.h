#pragma once
// The header of a PLY file (Turk 1994; paulbourke.net/dataformats/ply), read before assimp
// reads the file: assimp reserves memory for the element counts a header declares, so a
// 200-byte file claiming 10^11 vertices would fill memory. Each element's count is checked
// against the smallest size its properties can take in the file (one byte per value and a
// separator in ASCII, the types' sizes in binary); a count the file cannot hold is a
// located error at its `element` line.
#include <string>

namespace prisme {

// Throws a located Error when the header is malformed or declares more elements than the
// file's size allows; otherwise returns without reading past the header.
void checkPlyHeader(const std::string& path);

}  // namespace prisme
