#include "analysis/canvas.h"

#include <algorithm>

#include "analysis/bitmap_font.h"
#include "image/png_io.h"

namespace prisme::analysis {

Canvas::Canvas(int width, int height, Rgb8 background)
    : width_(std::max(1, width)),
      height_(std::max(1, height)),
      rgb_(static_cast<size_t>(width_) * height_ * 3) {
  fillRect(0, 0, width_, height_, background);
}

Rgb8 Canvas::at(int x, int y) const {
  size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Canvas::set(int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  rgb_[i] = c.r;
  rgb_[i + 1] = c.g;
  rgb_[i + 2] = c.b;
}

void Canvas::fillRect(int x, int y, int w, int h, Rgb8 c) {
  for (int j = std::max(0, y); j < std::min(height_, y + h); ++j)
    for (int i = std::max(0, x); i < std::min(width_, x + w); ++i) set(i, j, c);
}

void Canvas::strokeRect(int x, int y, int w, int h, Rgb8 c) {
  fillRect(x, y, w, 1, c);
  fillRect(x, y + h - 1, w, 1, c);
  fillRect(x, y, 1, h, c);
  fillRect(x + w - 1, y, 1, h, c);
}

void Canvas::blit(const std::uint8_t* rgb, int w, int h, int x, int y, int zoom) {
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::uint8_t* p = rgb + (static_cast<size_t>(j) * w + i) * 3;
      fillRect(x + i * zoom, y + j * zoom, zoom, zoom, {p[0], p[1], p[2]});
    }
}

void Canvas::drawText(int x, int y, std::string_view text, Rgb8 c, int scale) {
  for (size_t k = 0; k < text.size(); ++k) {
    const Glyph& g = glyphFor(text[k]);
    int gx = x + static_cast<int>(k) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphHeight; ++r)
      for (int col = 0; col < kGlyphWidth; ++col)
        if (g[r] & (1u << (kGlyphWidth - 1 - col)))
          fillRect(gx + col * scale, y + r * scale, scale, scale, c);
  }
}

void Canvas::writePng(const std::string& path,
                      const std::map<std::string, std::string>& text) const {
  writePng8(path, rgb_.data(), width_, height_, text);
}

int zoomFor(int w, int h, int target, int maxZoom) {
  int longer = std::max(1, std::max(w, h));
  return std::clamp(target / longer, 1, maxZoom);
}

}  // namespace prisme::analysis
