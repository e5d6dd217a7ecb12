#include "analysis/contact_sheet.h"

#include <algorithm>

#include "analysis/bitmap_font.h"

namespace prisme::analysis {

Canvas drawContactSheet(const std::vector<SheetCell>& cells, int columns, int targetSize) {
  int maxW = 1, maxH = 1;
  size_t lines = 0;
  for (const SheetCell& c : cells) {
    maxW = std::max(maxW, c.width);
    maxH = std::max(maxH, c.height);
    lines = std::max(lines, c.caption.size());
  }
  const int zoom = zoomFor(maxW, maxH, targetSize);
  const int gap = 10, lineH = kGlyphHeight + 4;
  int cellW = maxW * zoom;
  for (const SheetCell& c : cells)
    for (const std::string& l : c.caption) cellW = std::max(cellW, textWidth(l));
  const int cellH = maxH * zoom + 6 + static_cast<int>(lines) * lineH;
  const int cols = std::max(1, std::min(columns, static_cast<int>(cells.size())));
  const int rows = (static_cast<int>(cells.size()) + cols - 1) / cols;
  Canvas sheet(gap + cols * (cellW + gap), gap + rows * (cellH + gap), {236, 236, 236});
  for (size_t k = 0; k < cells.size(); ++k) {
    const SheetCell& c = cells[k];
    int x = gap + static_cast<int>(k % cols) * (cellW + gap);
    int y = gap + static_cast<int>(k / cols) * (cellH + gap);
    sheet.blit(c.rgb.data(), c.width, c.height, x, y, zoom);
    int ty = y + maxH * zoom + 6;
    for (const std::string& l : c.caption) {
      sheet.drawText(x, ty, l, {20, 20, 20});
      ty += lineH;
    }
  }
  return sheet;
}

}  // namespace prisme::analysis
