#pragma once
// The finer levels of a texture too large to hold whole, as tiles of kTile x kTile texels
// made on demand and kept in TileCache::textures(): level 0's tiles are read from the file
// (TexelFile) and decoded as the resident image decodes its texels; a coarser level's tile is
// the box filter of the (up to) four finer tiles under it, with the same arithmetic as the
// resident pyramid (textures/pyramid_filter.h), so that a tiled texel is bit-identical to
// the resident one.
//
// A coarser texel never reads two finer tiles: along an axis longer than kTile the filter
// takes blocks of two, and kTile is even, so block (2x, 2x + 1) lies in one finer tile; an
// axis of at most kTile texels is one tile.
//
// A coarser tile is made without caching the finer tiles under it: their texels (the RGB or
// the scalar, not the sigmoids) are streamed through one scratch buffer per level, from the
// cache when it holds them, else from level 0 read straight through the ImageCache (which
// has its own bound). Caching them would evict, under a budget smaller than the subtree, the
// coarse tiles just made, and the next lookup would make them again from level 0; streamed,
// making a coarse tile costs the cache one tile, whatever the budget. The cache's cost-aware
// eviction (tile_cache.h) then keeps coarse tiles in proportion to the level-0 texels their
// making reads.
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "textures/texel_file.h"
#include "textures/texel_taps.h"
#include "textures/tile_cache.h"

namespace prisme {

class TiledTexels {
 public:
  static constexpr int kTile = 64;
  // Colour: each texel times `scale`, clamped to [0, 1], with its sigmoid (TextureImage's).
  // Scalar: each texel's `scalar` value (a channel times a scale, ScalarImage's).
  using ScalarOf = std::function<float(const Vec3&)>;
  TiledTexels(std::shared_ptr<const TexelFile> file, std::vector<LevelSize> sizes, Vec3 scale);
  TiledTexels(std::shared_ptr<const TexelFile> file, std::vector<LevelSize> sizes, ScalarOf scalar);
  ~TiledTexels();
  TiledTexels(const TiledTexels&) = delete;
  TiledTexels& operator=(const TiledTexels&) = delete;

  int levels() const { return static_cast<int>(sizes_.size()); }
  LevelSize size(int level) const { return sizes_[static_cast<size_t>(level)]; }
  bool colour() const { return !scalar_; }

  // The tile holding texel `texel` (its index in the level) and the texel's index in it.
  TilePtr tileOf(int level, int texel, int& offset) const {
    const LevelSize s = sizes_[static_cast<size_t>(level)];
    const int x = texel % s.width, y = texel / s.width;
    const int tx = x / kTile, ty = y / kTile;
    TilePtr t = tile(level, tx, ty);
    offset = (y - ty * kTile) * t->width + (x - tx * kTile);
    return t;
  }
  TilePtr tile(int level, int tx, int ty) const;

  // The level after the last tiled one, width * height texels (RGB for a colour image,
  // values for a scalar one), from the last tiled level's tiles with the resident pyramid's
  // arithmetic; tile by tile in parallel, so that each of those tiles is made once, whatever
  // the cache holds. T: Vec3 or float.
  template <class T>
  std::vector<T> nextLevel() const;

 private:
  // Texels per tile: a colour tile's RGB (Vec3) or a scalar tile's values (float); one
  // finer tile's buffer per level below the one being made.
  template <class T>
  using Scratch = std::vector<std::vector<T>>;

  TilePtr make(int level, int tx, int ty) const;
  // Tile (level, tx, ty)'s extent in texels of its level.
  void extent(int level, int tx, int ty, int& width, int& height) const;
  // Its texels into `out`: the cached tile's, else read (level 0) or halved.
  template <class T>
  void texels(int level, int tx, int ty, Scratch<T>& scratch, std::vector<T>& out) const;
  // Level 0's texels of tile (tx, ty), scaled and clamped or turned to scalars.
  template <class T>
  void read(int tx, int ty, std::vector<T>& out) const;
  // The box filter of the finer tiles under tile (level, tx, ty), level >= 1.
  template <class T>
  void halve(int level, int tx, int ty, Scratch<T>& scratch, std::vector<T>& out) const;

  std::shared_ptr<const TexelFile> file_;
  std::vector<LevelSize> sizes_;
  Vec3 scale_{1.0f};
  ScalarOf scalar_;
  uint64_t id_;
};

}  // namespace prisme
