#pragma once
// 8-bit RGB PNG for display-referred previews (the output of DisplayTransform).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace prisme {

class AtomicOutput;

// Writes w*h interleaved RGB bytes with an sRGB chunk (plus the gAMA/cHRM fallback libpng
// pairs with it) and one text chunk per entry; keys must be 1-79 characters (PNG rule).
// Non-ASCII values go to UTF-8 iTXt chunks, the rest to plain tEXt. The file appears
// under path only once complete (see AtomicOutput). Throws prisme::Error on failure.
void writePng8(const std::string& path, const std::uint8_t* rgb, int w, int h,
               const std::map<std::string, std::string>& textChunks = {});
// The same into an open AtomicOutput, without publishing it (the caller commits).
void writePng8(AtomicOutput& out, const std::uint8_t* rgb, int w, int h,
               const std::map<std::string, std::string>& textChunks = {});

// Reads any PNG converted to 8-bit RGB (alpha dropped, 16-bit reduced). When text is
// given, the text chunks are stored into it. Throws prisme::Error on failure.
std::vector<std::uint8_t> readPng8(const std::string& path, int& w, int& h,
                                   std::map<std::string, std::string>* text = nullptr);

}  // namespace prisme
