// The texel tile cache: its byte bound under concurrent lookups from several threads, tiles
// larger than the budget, hits, and that a tile's texels are its key's whatever was evicted.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "textures/tile_cache.h"

namespace prisme {
namespace {

// A tile whose texels say which key made it.
TilePtr tileFor(const TileKey& k, int texels) {
  auto t = std::make_shared<TexelTile>();
  t->width = texels;
  t->height = 1;
  t->values.assign(static_cast<size_t>(texels), static_cast<float>(k.x * 1000 + k.y));
  return t;
}

TEST(TileCache, ResidentBytesNeverExceedTheBudgetUnderConcurrentLookups) {
  const size_t tileBytes = tileFor({}, 256).get()->bytes();
  const size_t budget = 10 * tileBytes + tileBytes / 2;  // ten tiles and a half
  TileCache cache(budget);
  std::atomic<size_t> worst{0};
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      uint32_t state = 12345u + static_cast<uint32_t>(t);
      for (int i = 0; i < 20000; ++i) {
        state = state * 1664525u + 1013904223u;
        TileKey key{7, 0, static_cast<int>(state >> 24) % 40, static_cast<int>(state >> 16) % 3};
        TilePtr tile = cache.get(key, [&] { return tileFor(key, 256); });
        if (tile->values[255] != static_cast<float>(key.x * 1000 + key.y)) ++wrong;
        size_t now = cache.stats().bytes, seen = worst.load();
        while (now > seen && !worst.compare_exchange_weak(seen, now)) {
        }
      }
    });
  for (std::thread& th : threads) th.join();
  const TileCacheStats s = cache.stats();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_LE(worst.load(), budget);
  EXPECT_LE(s.peakBytes, budget);
  EXPECT_GE(s.peakBytes, 9 * tileBytes);  // the cache did fill up
  EXPECT_GT(s.evictions, 0u);
  EXPECT_GT(s.hits, 0u);
  EXPECT_EQ(s.made + s.hits, 4u * 20000u);
}

TEST(TileCache, ATileLargerThanTheBudgetIsHandedOutButNotKept) {
  TileCache cache(1000);
  TilePtr big = cache.get({1, 0, 0, 0}, [] { return tileFor({1, 0, 0, 0}, 1000); });
  EXPECT_EQ(big->values.size(), 1000u);
  EXPECT_EQ(cache.stats().bytes, 0u);
  cache.get({1, 0, 0, 0}, [] { return tileFor({1, 0, 0, 0}, 1000); });
  EXPECT_EQ(cache.stats().made, 2u);  // made again: nothing was kept
  EXPECT_EQ(cache.stats().hits, 0u);
}

TEST(TileCache, ASecondLookupHitsAndDropForgetsATexturesTiles) {
  TileCache cache(1 << 20);
  int made = 0;
  auto make = [&] {
    ++made;
    return tileFor({2, 0, 3, 4}, 16);
  };
  cache.get({2, 0, 3, 4}, make);
  cache.get({2, 0, 3, 4}, make);
  EXPECT_EQ(made, 1);
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_EQ(cache.stats().bytes, tileFor({}, 16)->bytes());
  cache.drop(2);
  EXPECT_EQ(cache.stats().bytes, 0u);
  cache.get({2, 0, 3, 4}, make);
  EXPECT_EQ(made, 2);
}

TEST(TileCache, LoweringTheBudgetEvictsDownToIt) {
  const size_t tileBytes = tileFor({}, 64)->bytes();
  TileCache cache(100 * tileBytes);
  for (int i = 0; i < 50; ++i) cache.get({3, 0, i, 0}, [&] { return tileFor({3, 0, i, 0}, 64); });
  EXPECT_EQ(cache.stats().bytes, 50 * tileBytes);
  cache.setBudget(10 * tileBytes);
  EXPECT_EQ(cache.stats().bytes, 10 * tileBytes);
  EXPECT_EQ(cache.stats().evictions, 40u);
}

}  // namespace
}  // namespace prisme
