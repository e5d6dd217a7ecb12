#include "textures/tiled_texels.h"

#include <algorithm>

#include "textures/texture_image.h"

namespace prisme {
namespace {

// The last few tiles this thread used: consecutive lookups mostly read the same tile, and
// this spares them the shard's mutex. A tile held here outlives its eviction by at most a
// few lookups; its texels are the same either way.
struct Recent {
  uint64_t image = 0;
  int level = 0, x = 0, y = 0;
  TilePtr tile;
};
constexpr int kRecent = 4;
thread_local std::array<Recent, kRecent> recent;
thread_local int recentNext = 0;

}  // namespace

TiledTexels::TiledTexels(std::shared_ptr<const TexelFile> file, std::vector<LevelSize> sizes,
                         Vec3 scale)
    : file_(std::move(file)),
      sizes_(std::move(sizes)),
      scale_(scale),
      id_(TileCache::newImageId()) {}

TiledTexels::TiledTexels(std::shared_ptr<const TexelFile> file, std::vector<LevelSize> sizes,
                         ScalarOf scalar)
    : file_(std::move(file)),
      sizes_(std::move(sizes)),
      scalar_(std::move(scalar)),
      id_(TileCache::newImageId()) {}

TiledTexels::~TiledTexels() {
  TileCache::textures().drop(id_);
}

TilePtr TiledTexels::tile(int level, int tx, int ty) const {
  for (const Recent& r : recent)
    if (r.image == id_ && r.level == level && r.x == tx && r.y == ty) return r.tile;
  TilePtr t = TileCache::textures().get({id_, level, tx, ty}, [&] { return make(level, tx, ty); });
  recent[static_cast<size_t>(recentNext)] = {id_, level, tx, ty, t};
  recentNext = (recentNext + 1) % kRecent;
  return t;
}

TilePtr TiledTexels::make(int level, int tx, int ty) const {
  return level == 0 ? read(tx, ty) : halve(level, tx, ty);
}

TilePtr TiledTexels::read(int tx, int ty) const {
  const LevelSize s = sizes_[0];
  const int x0 = tx * kTile, y0 = ty * kTile;
  const int x1 = std::min(s.width, x0 + kTile), y1 = std::min(s.height, y0 + kTile);
  std::vector<Vec3> texels;
  file_->read(x0, x1, y0, y1, texels);
  auto t = std::make_shared<TexelTile>();
  t->width = x1 - x0;
  t->height = y1 - y0;
  if (scalar_) {
    t->values.resize(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) t->values[i] = scalar_(texels[i]);
    return t;
  }
  // As the resident image: the scene's scale first, then the clamp to an albedo.
  t->rgb.resize(texels.size());
  t->spectra.resize(texels.size());
  for (size_t i = 0; i < texels.size(); ++i) {
    Vec3 c = texels[i];
    c *= scale_;
    t->rgb[i] = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
    t->spectra[i] = albedoTexel(t->rgb[i]);
  }
  return t;
}

TilePtr TiledTexels::halve(int level, int tx, int ty) const {
  const LevelSize fine = sizes_[static_cast<size_t>(level) - 1];
  const LevelSize coarse = sizes_[static_cast<size_t>(level)];
  const int x0 = tx * kTile, y0 = ty * kTile;
  const int x1 = std::min(coarse.width, x0 + kTile), y1 = std::min(coarse.height, y0 + kTile);
  // The finer tiles under this one: 2 x 2, fewer at the level's right and top edges.
  TilePtr under[2][2];
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      if ((2 * tx + i) * kTile < fine.width && (2 * ty + j) * kTile < fine.height)
        under[j][i] = tile(level - 1, 2 * tx + i, 2 * ty + j);
  auto t = std::make_shared<TexelTile>();
  t->width = x1 - x0;
  t->height = y1 - y0;
  const size_t n = static_cast<size_t>(t->width) * t->height;
  if (scalar_)
    t->values.resize(n);
  else
    t->rgb.resize(n);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Block (2x.., 2y..) in level-local finer coordinates; its tile and its place there.
      const int lx = 2 * (x - x0), ly = 2 * (y - y0);
      const TexelTile& f = *under[ly / kTile][lx / kTile];
      const int bx = lx % kTile, by = ly % kTile;
      // The same sums in the same order as the resident pyramid (texture_image.cpp,
      // float_texture.cpp).
      Vec3 sum(0.0f);
      double dsum = 0.0;
      int count = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int fx = 2 * x + dx, fy = 2 * y + dy;
          if (fx >= fine.width || fy >= fine.height) continue;
          const size_t k = static_cast<size_t>(by + dy) * f.width + (bx + dx);
          if (scalar_)
            dsum += f.values[k];
          else
            sum += f.rgb[k];
          ++count;
        }
      const size_t i = static_cast<size_t>(y - y0) * t->width + (x - x0);
      if (scalar_)
        t->values[i] = static_cast<float>(dsum / count);
      else
        t->rgb[i] = sum / static_cast<float>(count);
    }
  if (!scalar_) {
    t->spectra.resize(n);
    for (size_t i = 0; i < n; ++i) t->spectra[i] = albedoTexel(t->rgb[i]);
  }
  return t;
}

}  // namespace prisme
