#pragma once
// A 5x7 pixel font, drawn for prisme, so figures can carry labels and tick values
// without a font library. Upper case, digits and common punctuation; lower case letters
// are drawn as upper case, anything else as '?'.
#include <array>
#include <string_view>

namespace prisme::analysis {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;  // one column of spacing

// Rows top to bottom; bit 4 is the leftmost column.
using Glyph = std::array<unsigned char, kGlyphHeight>;
const Glyph& glyphFor(char c);

// Width in pixels of text drawn at an integer scale (no trailing spacing).
int textWidth(std::string_view text, int scale = 1);

}  // namespace prisme::analysis
