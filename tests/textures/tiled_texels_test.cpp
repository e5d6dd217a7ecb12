// Tiled images against resident ones from the same files, with a tile-cache budget far below
// their size: every texel of every level bit-identical, lookups at random (u, v) with every
// filter and wrap identical, the load-time statistics equal, the cache within its budget
// under concurrent lookups, and a truncated file refused as the resident reader refuses it.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <thread>

#include "core/error.h"
#include "spectral/hero_representation.h"
#include "spectral/rgb_representation.h"
#include "texture_files.h"
#include "textures/float_texture.h"
#include "textures/image_file.h"
#include "textures/texel_file.h"
#include "textures/texture_image.h"
#include "textures/texture_param.h"

namespace prisme {
namespace {

// The textures' cache at `bytes` for the scope of a test.
struct BudgetScope {
  size_t old;
  explicit BudgetScope(size_t bytes) : old(TileCache::textures().budget()) {
    TileCache::textures().setBudget(bytes);
    // The peak is the process's: another suite's textures must not count against this one.
    TileCache::textures().resetStats();
  }
  ~BudgetScope() { TileCache::textures().setBudget(old); }
};

// Odd sizes (the pyramid's averaged last rows and columns), pseudo-random texels.
std::vector<float> noise(int w, int h, int nc, float lo, float hi, uint32_t seed) {
  std::vector<float> v(static_cast<size_t>(w) * h * nc);
  for (float& x : v) {
    seed = seed * 1664525u + 1013904223u;
    x = lo + (hi - lo) * static_cast<float>(seed >> 8) / 16777216.0f;
  }
  return v;
}

constexpr int kW = 203, kH = 141;
// 200 kB: under two 64 x 64 colour tiles; the levels down to 26 x 18 are tiled.
constexpr size_t kBudget = 200 << 10;

struct Pair {
  std::shared_ptr<const TextureImage> resident, tiled;
};

Pair colourPair(const std::filesystem::path& file, Vec3 scale, bool pyramid) {
  DecodedImage d = readTextureFile(file.string(), TextureEncoding::Auto);
  for (Vec3& c : d.rgb) c *= scale;
  Pair p;
  p.resident = std::make_shared<TextureImage>(d.width, d.height, std::move(d.rgb), pyramid);
  size_t nonFinite = 1;
  p.tiled = TextureImage::tiled(std::make_shared<TexelFile>(file.string(), TextureEncoding::Auto),
                                scale, pyramid, nonFinite);
  EXPECT_EQ(nonFinite, 0u);
  return p;
}

void expectSameTexels(const TextureImage& a, const TextureImage& b) {
  ASSERT_EQ(a.levels(), b.levels());
  for (int l = 0; l < a.levels(); ++l) {
    ASSERT_EQ(a.level(l).width, b.level(l).width);
    ASSERT_EQ(a.level(l).height, b.level(l).height);
    const int n = a.level(l).width * a.level(l).height;
    int differ = 0;
    for (int i = 0; i < n; ++i) {
      Vec3 ca = a.rgb(l, i), cb = b.rgb(l, i);
      TexelSpectrum sa = a.spectrum(l, i), sb = b.spectrum(l, i);
      differ += std::memcmp(&ca, &cb, sizeof ca) != 0 || std::memcmp(&sa, &sb, sizeof sa) != 0;
    }
    EXPECT_EQ(differ, 0) << "level " << l;
  }
}

TEST(TiledTexels, EveryTexelOfEveryLevelIsBitIdenticalToTheResidentImage) {
  auto dir = testing::textureTestDir();
  // An 8-bit RGBA file (sRGB decode, alpha associated by OIIO as for the resident reader) and
  // a float file with texels beyond [0, 1] (clamped) and a scale.
  testing::writeImage(dir / "n.png", kW, kH, 4, noise(kW, kH, 4, 0.0f, 255.0f, 1), StoredAs::Uint8);
  testing::writeImage(dir / "n.exr", kW, kH, 3, noise(kW, kH, 3, -0.2f, 1.4f, 2), StoredAs::Float);
  BudgetScope budget(kBudget);
  for (const char* name : {"n.png", "n.exr"}) {
    SCOPED_TRACE(name);
    Pair p = colourPair(dir / name, Vec3(0.9f, 1.0f, 0.7f), true);
    ASSERT_TRUE(p.tiled && p.tiled->tiled());
    EXPECT_EQ(p.tiled->tiledLevels(), 4);  // 203 x 141 to 26 x 18; 13 x 9 and below held
    EXPECT_LT(p.tiled->bytes(), p.resident->bytes() / 100);
    expectSameTexels(*p.resident, *p.tiled);
    // Load-time statistics from the pass over the file.
    if (std::string(name) == "n.exr") {
      EXPECT_GT(p.resident->clampedTexels(), 0u);
    }
    EXPECT_EQ(p.tiled->clampedTexels(), p.resident->clampedTexels());
    EXPECT_EQ(p.tiled->maxReflectance(), p.resident->maxReflectance());
    EXPECT_EQ(p.tiled->envelope(), p.resident->envelope());
    EXPECT_EQ(p.tiled->envelopeNm(), p.resident->envelopeNm());
    EXPECT_EQ(p.tiled->meanRgb(), p.resident->meanRgb());
  }
  EXPECT_LE(TileCache::textures().stats().peakBytes, kBudget);
}

TEST(TiledTexels, LookupsAtRandomUvWithEveryFilterAndWrapMatchTheResidentImage) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "n.png", kW, kH, 3, noise(kW, kH, 3, 0.0f, 255.0f, 3), StoredAs::Uint8);
  BudgetScope budget(kBudget);
  Pair p = colourPair(dir / "n.png", Vec3(1.0f), true);
  ASSERT_TRUE(p.tiled->tiled());
  auto bind = [](std::shared_ptr<const TextureImage> image, TextureWrap wrap, TextureFilter f) {
    auto t = std::make_shared<SpectrumTexture>();
    t->image = std::move(image);
    t->wrap = wrap;
    t->filter = f;
    return t;
  };
  HeroRepresentation<4> hero;
  RgbRepresentation rgb;
  int compared = 0, differ = 0;
  for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Black})
    for (TextureFilter f :
         {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear}) {
      TextureParam<HeroRepresentation<4>> hr(hero, bind(p.resident, wrap, f)),
          ht(hero, bind(p.tiled, wrap, f));
      TextureParam<RgbRepresentation> rr(rgb, bind(p.resident, wrap, f)),
          rt(rgb, bind(p.tiled, wrap, f));
      uint32_t state = 99;
      auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
      };
      for (int i = 0; i < 2000; ++i) {
        Vec2 uv(3.0f * next() - 1.0f, 3.0f * next() - 1.0f);
        auto wl = hero.sampleWavelengths(next());
        auto a = hr(hero, uv, wl), b = ht(hero, uv, wl);
        auto c = rr(rgb, uv, rgb.sampleWavelengths(0.5f)),
             d = rt(rgb, uv, rgb.sampleWavelengths(0.5f));
        for (int j = 0; j < 4; ++j) differ += a[j] != b[j];
        for (int j = 0; j < 3; ++j) differ += c[j] != d[j];
        // Trilinear through a footprint, which reads the tiled coarse levels.
        const float footprint = 1.0f + 40.0f * next();
        TexelTaps ta = p.resident->lookup(uv, wrap, f, footprint),
                  tb = p.tiled->lookup(uv, wrap, f, footprint);
        ASSERT_EQ(ta.count, tb.count);
        for (int k = 0; k < ta.count; ++k) {
          Vec3 x = p.resident->rgb(ta.level[k], ta.texel[k]),
               y = p.tiled->rgb(tb.level[k], tb.texel[k]);
          differ += x != y || ta.weight[k] != tb.weight[k];
        }
        ++compared;
      }
    }
  EXPECT_EQ(compared, 9 * 2000);
  EXPECT_EQ(differ, 0);
}

TEST(TiledTexels, CacheStaysWithinItsBudgetUnderConcurrentLookups) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "n.png", kW, kH, 3, noise(kW, kH, 3, 0.0f, 255.0f, 4), StoredAs::Uint8);
  BudgetScope budget(kBudget);
  Pair p = colourPair(dir / "n.png", Vec3(1.0f), true);
  TileCache::textures().resetStats();
  std::atomic<size_t> worst{0};
  std::atomic<int> differ{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      uint32_t state = 7u + static_cast<uint32_t>(t);
      for (int i = 0; i < 5000; ++i) {
        state = state * 1664525u + 1013904223u;
        const int level = static_cast<int>(state >> 28) % p.resident->levels();
        const TextureImage::Level& l = p.resident->level(level);
        const int texel =
            static_cast<int>((state >> 4) % static_cast<uint32_t>(l.width * l.height));
        if (p.tiled->spectrum(level, texel).c != p.resident->spectrum(level, texel).c) ++differ;
        size_t now = TileCache::textures().stats().bytes, seen = worst.load();
        while (now > seen && !worst.compare_exchange_weak(seen, now)) {
        }
      }
    });
  for (std::thread& th : threads) th.join();
  const TileCacheStats s = TileCache::textures().stats();
  EXPECT_EQ(differ.load(), 0);
  EXPECT_LE(worst.load(), kBudget);
  EXPECT_LE(s.peakBytes, kBudget);
  EXPECT_GT(s.evictions, 0u);  // the budget holds fewer tiles than the lookups touch
}

// A 512 x 512 colour texture (tiles: 8 x 8 at level 0, 4 x 4, 2 x 2, 1 at level 3) under a
// budget of eight full tiles: 1/16 of it is half a tile, so levels 0-3 are tiled and 32 x 32
// and below are held.
constexpr int kSweepSize = 512;
constexpr size_t kTileBytes = sizeof(TexelTile) + TiledTexels::kTile * TiledTexels::kTile *
                                                      (sizeof(Vec3) + sizeof(TexelSpectrum));
constexpr size_t kSweepBudget = 8 * kTileBytes;

Pair sweepPair(const std::filesystem::path& dir) {
  testing::writeImage(dir / "s.exr", kSweepSize, kSweepSize, 3,
                      noise(kSweepSize, kSweepSize, 3, 0.0f, 1.0f, 8), StoredAs::Float);
  Pair p = colourPair(dir / "s.exr", Vec3(1.0f), true);
  EXPECT_EQ(p.tiled->tiledLevels(), 4);
  return p;
}

// Taps of `taps` that differ from the resident image's, texels and sigmoids bit for bit.
int differingTaps(const Pair& p, const TexelTaps& taps) {
  int differ = 0;
  for (int k = 0; k < taps.count; ++k) {
    const Vec3 a = p.resident->rgb(taps.level[k], taps.texel[k]),
               b = p.tiled->rgb(taps.level[k], taps.texel[k]);
    const TexelSpectrum sa = p.resident->spectrum(taps.level[k], taps.texel[k]),
                        sb = p.tiled->spectrum(taps.level[k], taps.texel[k]);
    differ += std::memcmp(&a, &b, sizeof a) != 0 || std::memcmp(&sa, &sb, sizeof sa) != 0;
  }
  return differ;
}

TEST(TiledTexels, TrilinearSweepAtACoarseLevelFromFourThreadsMakesEachOfItsTilesOnce) {
  auto dir = testing::textureTestDir();
  BudgetScope budget(kSweepBudget);
  Pair p = sweepPair(dir);
  TileCache::textures().resetStats();
  // A footprint of 6 texels reads levels 2 and 3: 4 + 1 tiles, which fit the budget. Made
  // without caching the finer tiles under them, they are never evicted, and a thread that
  // misses a tile another is making waits for it: level 2's 4 tiles are made once each,
  // however long the sweep and however many threads. Caching the 16 + 4 finer tiles under
  // each made them evict one another and the sweep made tiles in proportion to its length.
  constexpr int kThreads = 4, kLookups = 5000;
  std::atomic<int> differ{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      uint32_t state = 11u + static_cast<uint32_t>(t);
      auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / 16777216.0f;
      };
      // Past the bound the sweep has failed; stopping keeps a thrash from taking minutes.
      for (int i = 0; i < kLookups && TileCache::textures().stats().made <= 5u * kThreads; ++i) {
        const Vec2 uv(next(), next());
        const TexelTaps taps =
            p.tiled->lookup(uv, TextureWrap::Repeat, TextureFilter::Trilinear, 6.0f);
        differ += differingTaps(p, taps);
      }
    });
  for (std::thread& th : threads) th.join();
  const TileCacheStats s = TileCache::textures().stats();
  EXPECT_EQ(differ.load(), 0);
  EXPECT_EQ(s.made, 4u);  // level 2's tiles; level 3's was made at load
  EXPECT_EQ(s.evictions, 0u);
  // Each level-2 tile streams at most its 4 + 16 finer tiles.
  EXPECT_LE(s.streamed, 20u * s.made);
  EXPECT_LE(s.peakBytes, kSweepBudget);
}

TEST(TiledTexels, CoarseTilesOutliveTheLevelZeroTilesReadBetweenTheirLookups) {
  auto dir = testing::textureTestDir();
  BudgetScope budget(kSweepBudget);
  Pair p = sweepPair(dir);
  TileCache::textures().resetStats();
  // Each round reads one level-0 tile (nearest, random uv) and, in turn, one of level 2's
  // four tiles with level 3's (trilinear, footprint 6, at a quadrant's centre). All tiles are
  // full, so a level-k tile's priority is 4^k level-0 tiles' (tile_cache.h): between two
  // lookups of a level-2 tile at most 4 level-0 tiles are made, which raises L by at most 4
  // of their weights, short of its 16, and the 3 level-0 tiles the full cache then holds are
  // evicted first. So the coarse tiles are made once and every other tile made is a level-0
  // one: at most rounds + 5. Under LRU each coarse lookup found its tile evicted by the
  // 8 distinct tiles read since its last (3 level-2, level 3's, 4 level-0): a coarse tile
  // made a round.
  constexpr int kRounds = 400;
  uint32_t state = 5u;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  int differ = 0;
  for (int r = 0; r < kRounds && TileCache::textures().stats().made <= kRounds + 5u; ++r) {
    differ += differingTaps(
        p, p.tiled->lookup(Vec2(next(), next()), TextureWrap::Repeat, TextureFilter::Nearest));
    const Vec2 centre((static_cast<float>(r % 2) + 0.5f) / 2.0f,
                      (static_cast<float>(r / 2 % 2) + 0.5f) / 2.0f);
    differ += differingTaps(
        p, p.tiled->lookup(centre, TextureWrap::Repeat, TextureFilter::Trilinear, 6.0f));
  }
  const TileCacheStats s = TileCache::textures().stats();
  EXPECT_EQ(differ, 0);
  EXPECT_LE(s.made, kRounds + 5u);
  EXPECT_GT(s.evictions, 0u);  // level 0's 64 tiles do not fit
  EXPECT_LE(s.peakBytes, kSweepBudget);
}

TEST(TiledTexels, ScalarImageTexelsAndExtremesMatchTheResidentOne) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "r.exr", kW, kH, 1, noise(kW, kH, 1, -0.5f, 3.0f, 5), StoredAs::Float);
  BudgetScope budget(kBudget / 4);
  const std::string path = (dir / "r.exr").string();
  DecodedImage d = readTextureFile(path, TextureEncoding::Linear);
  std::vector<float> values(d.rgb.size());
  for (size_t i = 0; i < values.size(); ++i) values[i] = d.rgb[i].x * 0.5f;
  ScalarImage resident(d.width, d.height, std::move(values), true);
  size_t nonFinite = 1;
  auto tiled = ScalarImage::tiled(
      std::make_shared<TexelFile>(path, TextureEncoding::Linear),
      [](const Vec3& c) { return c.x * 0.5f; }, true, nonFinite);
  ASSERT_TRUE(tiled && tiled->tiled());
  EXPECT_EQ(nonFinite, 0u);
  ASSERT_EQ(tiled->levels(), resident.levels());
  int differ = 0;
  for (int l = 0; l < resident.levels(); ++l)
    for (int i = 0; i < resident.level(l).width * resident.level(l).height; ++i)
      differ += resident.value(l, i) != tiled->value(l, i);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(tiled->minTexel(), resident.minTexel());
  EXPECT_EQ(tiled->maxTexel(), resident.maxTexel());
  EXPECT_EQ(tiled->mean(), resident.mean());
}

TEST(TiledTexels, NonFiniteTexelsAreCountedAndNoImageIsMade) {
  auto dir = testing::textureTestDir();
  std::vector<float> v = noise(kW, kH, 3, 0.0f, 1.0f, 6);
  v[5] = std::numeric_limits<float>::quiet_NaN();
  v[3 * 1000] = std::numeric_limits<float>::infinity();
  testing::writeImage(dir / "bad.exr", kW, kH, 3, v, StoredAs::Float);
  BudgetScope budget(kBudget);
  size_t nonFinite = 0;
  auto image = TextureImage::tiled(
      std::make_shared<TexelFile>((dir / "bad.exr").string(), TextureEncoding::Auto), Vec3(1.0f),
      false, nonFinite);
  EXPECT_FALSE(image);
  EXPECT_EQ(nonFinite, 2u);
  EXPECT_EQ(readTextureFile((dir / "bad.exr").string(), TextureEncoding::Auto).nonFinite, 2u);
}

TEST(TiledTexels, TruncatedFileIsRefusedWithTheWholeFileReadersMessage) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "t.png", kW, kH, 3, noise(kW, kH, 3, 0.0f, 255.0f, 7), StoredAs::Uint8);
  const auto path = dir / "t.png";
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  std::string resident, tiled;
  try {
    readTextureFile(path.string(), TextureEncoding::Auto);
  } catch (const Error& e) {
    resident = e.what();
  }
  BudgetScope budget(kBudget);
  try {
    size_t nonFinite = 0;
    TextureImage::tiled(std::make_shared<TexelFile>(path.string(), TextureEncoding::Auto),
                        Vec3(1.0f), false, nonFinite);
  } catch (const Error& e) {
    tiled = e.what();
  }
  const std::string expected = "cannot read the pixels of texture '" + path.string() + "'";
  EXPECT_EQ(resident.rfind(expected, 0), 0u) << resident;
  EXPECT_EQ(tiled.rfind(expected, 0), 0u) << tiled;
}

}  // namespace
}  // namespace prisme
