#pragma once
// A contact sheet: display images side by side in a grid, each with a caption, so the
// representations can be compared by eye next to the reference.
#include <string>
#include <vector>

#include "analysis/canvas.h"

namespace prisme::analysis {

struct SheetCell {
  std::vector<std::uint8_t> rgb;  // interleaved 8-bit display values
  int width = 0, height = 0;
  std::vector<std::string> caption;  // one line each, under the image
};

// Every image is zoomed by the same integer factor (nearest neighbour), chosen so the
// largest image is about targetSize pixels, then laid out `columns` to a row.
Canvas drawContactSheet(const std::vector<SheetCell>& cells, int columns = 4, int targetSize = 200);

}  // namespace prisme::analysis
