#pragma once
// An 8-bit RGB raster for the figures (heat maps, contact sheets): rectangles, images
// blitted at integer zoom (nearest neighbour, so pixels stay visible in tiny renders) and
// text in the built-in bitmap font.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace prisme::analysis {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb8 background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return rgb_; }
  Rgb8 at(int x, int y) const;

  // Everything is clipped to the canvas, so callers may draw partly outside it.
  void set(int x, int y, Rgb8 c);
  void fillRect(int x, int y, int w, int h, Rgb8 c);
  void strokeRect(int x, int y, int w, int h, Rgb8 c);
  // Interleaved RGB bytes of a w x h image, each pixel drawn as a zoom x zoom block.
  void blit(const std::uint8_t* rgb, int w, int h, int x, int y, int zoom = 1);
  void drawText(int x, int y, std::string_view text, Rgb8 c, int scale = 1);

  void writePng(const std::string& path, const std::map<std::string, std::string>& text = {}) const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

// The largest zoom (1..maxZoom) that keeps w x h within a box of `target` pixels on its
// longer side, but at least 1.
int zoomFor(int w, int h, int target, int maxZoom = 8);

}  // namespace prisme::analysis
