// The texel tile cache: its byte bound under concurrent lookups from several threads, tiles
// larger than the budget, hits, that a tile's texels are its key's whatever was evicted, and
// its GreedyDual-Size eviction (LRU without costs, costly tiles kept in proportion), and that
// threads missing a tile at the same time make it once.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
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
  EXPECT_EQ(s.made + s.hits + s.waited, 4u * 20000u);
}

// kThreads threads look up one key at once; the make() that runs first holds on until the
// others wait for it (or 2 s have passed, which is the failure: they made it themselves).
constexpr int kThreads = 4;
template <class Lookup>
void missTogether(Lookup&& lookup) {
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&] {
      ++ready;
      while (ready.load() < kThreads) std::this_thread::yield();
      lookup();
    });
  for (std::thread& th : threads) th.join();
}

void waitForWaiters(TileCache& cache) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (cache.stats().waited < kThreads - 1 && std::chrono::steady_clock::now() < until)
    std::this_thread::yield();
}

TEST(TileCache, ThreadsMissingATileBeingMadeWaitForItInsteadOfMakingItAgain) {
  TileCache cache(1 << 20);
  const TileKey key{3, 1, 2, 5};
  std::atomic<int> made{0};
  std::vector<TilePtr> got(kThreads);
  std::atomic<int> slot{0};
  missTogether([&] {
    got[static_cast<size_t>(slot++)] = cache.get(key, [&] {
      ++made;
      waitForWaiters(cache);
      return tileFor(key, 64);
    });
  });
  EXPECT_EQ(made.load(), 1);
  EXPECT_EQ(cache.stats().made, 1u);
  EXPECT_EQ(cache.stats().waited, static_cast<uint64_t>(kThreads - 1));
  for (const TilePtr& t : got) EXPECT_EQ(t, got[0]);  // one tile, shared
  // And kept: the next lookup is a hit.
  cache.get(key, [&] { return ++made, tileFor(key, 64); });
  EXPECT_EQ(made.load(), 1);
}

TEST(TileCache, AnErrorMakingATileReachesEveryThreadThatWaitedForItAndIsNotKept) {
  TileCache cache(1 << 20);
  const TileKey key{4, 0, 1, 1};
  std::atomic<int> made{0}, failed{0};
  missTogether([&] {
    try {
      cache.get(key, [&]() -> TilePtr {
        ++made;
        waitForWaiters(cache);
        throw std::runtime_error("truncated file");
      });
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()) == "truncated file") ++failed;
    }
  });
  EXPECT_EQ(made.load(), 1);
  EXPECT_EQ(failed.load(), kThreads);
  // Nothing is left claimed: the next lookup makes the tile.
  TilePtr t = cache.get(key, [&] { return ++made, tileFor(key, 8); });
  EXPECT_EQ(made.load(), 2);
  EXPECT_EQ(t->values.size(), 8u);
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

TEST(TileCache, WithoutCostsTheLeastRecentlyUsedTileIsEvicted) {
  const size_t tileBytes = tileFor({}, 64)->bytes();
  TileCache cache(3 * tileBytes);
  auto get = [&](int x) {
    return cache.get({4, 0, x, 0}, [&] { return tileFor({4, 0, x, 0}, 64); });
  };
  get(0);
  get(1);
  get(2);
  get(0);  // 1 is now the least recently used
  get(3);
  EXPECT_EQ(cache.stats().evictions, 1u);
  EXPECT_FALSE(cache.holds({4, 0, 1, 0}));
  for (int x : {0, 2, 3}) EXPECT_TRUE(cache.holds({4, 0, x, 0})) << x;
}

TEST(TileCache, ACostlyTileOutlivesCheapOnesInProportionToItsCost) {
  // Ten tiles of b bytes: one of cost 1000 c, then cheap ones of cost c, never read again.
  // Each eviction raises L by at most its victim's c / b, so the costly tile (priority
  // 1000 c / b) outlives at least 1000 evictions; the 9 cheap slots are first in, first out,
  // each cheap victim entered when L was that of 9 evictions before, so L rises by c / b
  // every 9 evictions and the costly tile goes within 9 x 1001 of them.
  auto make = [](int x, double cost) {
    auto t = std::make_shared<TexelTile>();
    t->width = 64;
    t->height = 1;
    t->values.assign(64, static_cast<float>(x));
    t->sourceTexels = cost;
    return TilePtr(t);
  };
  const size_t tileBytes = make(0, 0.0)->bytes();
  TileCache cache(10 * tileBytes);
  const TileKey costly{5, 3, 0, 0};
  cache.get(costly, [&] { return make(-1, 64000.0); });
  int x = 0;
  auto cheap = [&] {
    ++x;
    cache.get({5, 0, x, 0}, [&] { return make(x, 64.0); });
  };
  while (cache.stats().evictions < 999) cheap();
  EXPECT_TRUE(cache.holds(costly));
  while (cache.stats().evictions < 9 * 1001 && cache.holds(costly)) cheap();
  EXPECT_FALSE(cache.holds(costly));
  EXPECT_GE(cache.stats().evictions, 1000u);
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
