#include "textures/tiled_texels.h"

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include <tbb/parallel_for.h>

#include "textures/pyramid_filter.h"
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

// Coarser texel (x, y) of a level over a finer one of `size`, from the finer tile whose
// texels `fine` (fw wide) start at (fx0, fy0): the same sums in the same order as the
// resident pyramid (texture_image.cpp, float_texture.cpp), a colour's in float, a scalar's
// in double. Every finer texel it reads lies in that tile (textures/pyramid_filter.h).
static_assert(kExactUpTo == TiledTexels::kTile, "an exactly filtered axis fits in one tile");
template <class T>
T filteredTexel(const std::vector<T>& fine, int fw, int fx0, int fy0, LevelSize size, int x,
                int y) {
  constexpr bool scalar = std::is_same_v<T, float>;
  std::conditional_t<scalar, double, Vec3> sum(0.0f);
  const int total = forEachPyramidTap(
      pyramidTaps(size.width, x), pyramidTaps(size.height, y), [&](int fx, int fy, int w) {
        const T& v = fine[static_cast<size_t>(fy - fy0) * fw + (fx - fx0)];
        if constexpr (scalar)
          sum += w * double(v);
        else
          sum += static_cast<float>(w) * v;
      });
  if constexpr (scalar)
    return static_cast<float>(sum / total);
  else
    return sum / static_cast<float>(total);
}

template <class T>
const std::vector<T>& texelsOf(const TexelTile& t) {
  if constexpr (std::is_same_v<T, float>)
    return t.values;
  else
    return t.rgb;
}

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
  auto t = std::make_shared<TexelTile>();
  extent(level, tx, ty, t->width, t->height);
  // Its texels [a, b) of its level lie over level 0's [a 2^level, min(width, b 2^level)).
  const int64_t x0 = int64_t(tx) * kTile, y0 = int64_t(ty) * kTile;
  const int64_t x1 = std::min<int64_t>(sizes_[0].width, (x0 + t->width) << level);
  const int64_t y1 = std::min<int64_t>(sizes_[0].height, (y0 + t->height) << level);
  t->sourceTexels =
      static_cast<double>(x1 - (x0 << level)) * static_cast<double>(y1 - (y0 << level));
  if (scalar_) {
    Scratch<float> scratch(static_cast<size_t>(level));
    if (level == 0)
      read(tx, ty, t->values);
    else
      halve(level, tx, ty, scratch, t->values);
    return t;
  }
  Scratch<Vec3> scratch(static_cast<size_t>(level));
  if (level == 0)
    read(tx, ty, t->rgb);
  else
    halve(level, tx, ty, scratch, t->rgb);
  t->spectra.resize(t->rgb.size());
  for (size_t i = 0; i < t->rgb.size(); ++i) t->spectra[i] = albedoTexel(t->rgb[i]);
  return t;
}

void TiledTexels::extent(int level, int tx, int ty, int& width, int& height) const {
  const LevelSize s = sizes_[static_cast<size_t>(level)];
  width = std::min(kTile, s.width - tx * kTile);
  height = std::min(kTile, s.height - ty * kTile);
}

template <class T>
void TiledTexels::texels(int level, int tx, int ty, Scratch<T>& scratch,
                         std::vector<T>& out) const {
  if (TilePtr t = TileCache::textures().peek({id_, level, tx, ty})) {
    out = texelsOf<T>(*t);
    return;
  }
  TileCache::textures().countStreamed(1);
  if (level == 0)
    read(tx, ty, out);
  else
    halve(level, tx, ty, scratch, out);
}

template <class T>
void TiledTexels::read(int tx, int ty, std::vector<T>& out) const {
  int w = 0, h = 0;
  extent(0, tx, ty, w, h);
  const int x0 = tx * kTile, y0 = ty * kTile;
  if constexpr (std::is_same_v<T, float>) {
    std::vector<Vec3> texels;
    file_->read(x0, x0 + w, y0, y0 + h, texels);
    out.resize(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) out[i] = scalar_(texels[i]);
  } else {
    file_->read(x0, x0 + w, y0, y0 + h, out);
    // As the resident image: the scene's scale first, then the clamp to an albedo.
    for (Vec3& c : out) {
      c *= scale_;
      c = glm::clamp(c, Vec3(0.0f), Vec3(1.0f));
    }
  }
}

template <class T>
void TiledTexels::halve(int level, int tx, int ty, Scratch<T>& scratch, std::vector<T>& out) const {
  constexpr int kHalf = kTile / 2;
  const LevelSize fine = sizes_[static_cast<size_t>(level) - 1];
  int w = 0, h = 0;
  extent(level, tx, ty, w, h);
  out.resize(static_cast<size_t>(w) * h);
  std::vector<T>& under = scratch[static_cast<size_t>(level) - 1];
  // The finer tiles under this one, 2 x 2 (fewer at the level's right and top edges), each
  // filtered into its quadrant as soon as it is made.
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int fx0 = (2 * tx + i) * kTile, fy0 = (2 * ty + j) * kTile;
      if (fx0 >= fine.width || fy0 >= fine.height) continue;
      texels(level - 1, 2 * tx + i, 2 * ty + j, scratch, under);
      const int fw = std::min(kTile, fine.width - fx0);
      for (int y = j * kHalf; y < std::min(h, (j + 1) * kHalf); ++y)
        for (int x = i * kHalf; x < std::min(w, (i + 1) * kHalf); ++x)
          out[static_cast<size_t>(y) * w + x] =
              filteredTexel(under, fw, fx0, fy0, fine, tx * kTile + x, ty * kTile + y);
    }
}

template <class T>
std::vector<T> TiledTexels::nextLevel() const {
  constexpr int kHalf = kTile / 2;
  const int last = levels() - 1;
  const LevelSize fine = sizes_[static_cast<size_t>(last)];
  const int width = std::max(1, (fine.width + 1) / 2), height = std::max(1, (fine.height + 1) / 2);
  std::vector<T> out(static_cast<size_t>(width) * height);
  const int tilesX = (fine.width + kTile - 1) / kTile, tilesY = (fine.height + kTile - 1) / kTile;
  tbb::parallel_for(0, tilesX * tilesY, [&](int k) {
    const int tx = k % tilesX, ty = k / tilesX;
    const TilePtr t = tile(last, tx, ty);
    for (int y = ty * kHalf; y < std::min(height, (ty + 1) * kHalf); ++y)
      for (int x = tx * kHalf; x < std::min(width, (tx + 1) * kHalf); ++x)
        out[static_cast<size_t>(y) * width + x] =
            filteredTexel(texelsOf<T>(*t), t->width, tx * kTile, ty * kTile, fine, x, y);
  });
  return out;
}

template std::vector<Vec3> TiledTexels::nextLevel<Vec3>() const;
template std::vector<float> TiledTexels::nextLevel<float>() const;

}  // namespace prisme
