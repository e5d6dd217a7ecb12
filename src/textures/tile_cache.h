#pragma once
// Texel tiles of the textures that are not held whole (TextureImage's tiled store), kept in
// one cache bounded in bytes and shared by every texture of the process.
//
// Bound: bytes are reserved before a tile is inserted (evicting until the tile fits), so the
// cache's own count never exceeds the budget, also under concurrent lookups. A tile larger
// than the whole budget is handed out without being kept.
//
// Eviction is GreedyDual-Size (Cao and Irani, "Cost-Aware WWW Proxy Caching Algorithms",
// 1997; Young's GreedyDual, 1994): a tile's priority is L + cost / bytes, set when it is
// inserted or hit, the lowest priority of the whole cache is evicted and L rises to it. The
// cost is the level-0 texels its making reads (TexelTile::sourceTexels): a coarse pyramid
// tile, whose making reads 4^level finer tiles' worth of texels, outlives 4^level
// generations of level-0 tiles that nobody reads again, where plain LRU evicted it first
// and then paid its whole subtree to make it again. Each eviction raises L by at most the
// victim's cost / bytes, so a tile of cost c and b bytes survives at least c / b / (c' / b')
// evictions of tiles of cost c' and b' bytes after its last use. With every cost 0 the
// priorities are the order of last use: LRU.
//
// Readers hold tiles by shared_ptr: an evicted tile lives until its last reader lets go, so a
// lookup never reads freed texels. A tile's texels depend only on its key (the texture, the
// level, the tile's place), never on what the cache holds, so results do not either.
//
// Concurrency: the map is cut into shards, each with its own mutex and LRU list, so threads
// that read different tiles rarely wait for one another. A tile is made once however many
// threads miss it at the same time: the first claims the making, the others wait for its
// result (or its error) instead of making it again.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "core/math.h"
#include "lights/environment_map.h"

namespace prisme {

// Texels of one tile, row by row from its bottom-left corner: colour (rgb and spectra) or
// scalar (values).
struct TexelTile {
  int width = 0, height = 0;
  std::vector<Vec3> rgb;
  std::vector<TexelSpectrum> spectra;
  std::vector<float> values;
  // The level-0 texels read to make it: what evicting it costs (GreedyDual-Size's cost).
  double sourceTexels = 0.0;
  size_t bytes() const {
    return sizeof(TexelTile) + rgb.size() * sizeof(Vec3) + spectra.size() * sizeof(TexelSpectrum) +
           values.size() * sizeof(float);
  }
};
using TilePtr = std::shared_ptr<const TexelTile>;

struct TileKey {
  uint64_t image = 0;  // TileCache::newImageId() of the texture
  int level = 0, x = 0, y = 0;
  bool operator==(const TileKey& o) const {
    return image == o.image && level == o.level && x == o.x && y == o.y;
  }
};

struct TileCacheStats {
  uint64_t made = 0;       // tiles computed (read from a file or filtered from finer ones)
  uint64_t hits = 0;       // lookups the cache answered
  uint64_t evictions = 0;  // tiles dropped to make room
  uint64_t streamed = 0;   // finer tiles computed to make a coarser one, not kept
  uint64_t waited = 0;     // lookups that waited for the tile another thread was making
  size_t bytes = 0, peakBytes = 0, budget = 0;
};

class TileCache {
 public:
  explicit TileCache(size_t budgetBytes);
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  // The textures' cache. Its budget also decides which textures are tiled: one whose resident
  // texels would take more than the budget (README, "Textures", Memory).
  static TileCache& textures();
  static constexpr size_t kDefaultBudgetBytes = size_t(4096) << 20;
  // A key prefix no other texture has, for the life of the process.
  static uint64_t newImageId();

  size_t budget() const { return budget_.load(std::memory_order_relaxed); }
  // Evicts down to the new budget.
  void setBudget(size_t bytes);

  // The tile of `key`, computed by make() (outside any lock) when the cache has none. A
  // thread that misses a tile another is making waits for that one; an exception make()
  // throws reaches every thread that waited for it. make() must not look up, in this
  // cache, a tile that waits for the one it makes (the textures' coarser tiles are made from
  // finer ones only).
  template <class Make>
  TilePtr get(const TileKey& key, Make&& make) {
    if (TilePtr t = find(key)) return t;
    Claim c = claim(key);
    if (c.tile) return c.tile;
    if (!c.maker) return c.future.get();
    TilePtr t;
    try {
      t = insert(key, make());
    } catch (...) {
      settle(key, c, nullptr, std::current_exception());
      throw;
    }
    settle(key, c, t, nullptr);
    return t;
  }
  // The tile of `key` if the cache holds it (a hit), else null.
  TilePtr peek(const TileKey& key) { return find(key); }
  // Whether the cache holds `key`'s tile, without the hit that peek() is.
  bool holds(const TileKey& key);
  // Counts `n` tiles computed and not kept (TileCacheStats::streamed).
  void countStreamed(uint64_t n) { streamed_.fetch_add(n, std::memory_order_relaxed); }
  // Forgets the tiles of a texture that is gone.
  void drop(uint64_t image);
  TileCacheStats stats() const;
  void resetStats();

 private:
  struct KeyHash {
    size_t operator()(const TileKey& k) const;
  };
  struct Entry {
    TileKey key;
    TilePtr tile;
    size_t bytes;
    double weight;  // cost / bytes
  };
  // By priority, the next victim first; equal priorities in the order they were set.
  using Order = std::multimap<double, Entry>;
  // A tile being made: its maker's promise, and the future the waiting threads share.
  struct Making {
    std::promise<TilePtr> promise;
    std::shared_future<TilePtr> future = promise.get_future().share();
  };
  struct Shard {
    std::mutex mutex;
    Order order;
    std::unordered_map<TileKey, Order::iterator, KeyHash> map;
    std::unordered_map<TileKey, std::shared_ptr<Making>, KeyHash> making;
  };
  // What a miss found under the shard's lock: the tile (inserted since), or the making of
  // it, this thread's to do (maker) or another's to wait for.
  struct Claim {
    TilePtr tile;
    std::shared_ptr<Making> making;      // the maker's
    std::shared_future<TilePtr> future;  // a waiter's
    bool maker = false;
  };
  static constexpr size_t kShards = 64;

  TilePtr find(const TileKey& key);
  Claim claim(const TileKey& key);
  // Ends the making that `c` claimed: the waiting threads get `tile`, or `error`.
  void settle(const TileKey& key, Claim& c, TilePtr tile, std::exception_ptr error);
  TilePtr insert(const TileKey& key, TilePtr tile);
  // Room for `n` more bytes, evicting as needed; false if it cannot be made.
  bool reserve(size_t n);
  // Evicts the lowest priority of all shards (their mutexes taken one at a time: an
  // eviction follows the making of a tile, which costs far more than 64 locks).
  bool evictOne();
  Shard& shardOf(const TileKey& key) { return shards_[KeyHash()(key) % kShards]; }

  std::vector<Shard> shards_;
  std::atomic<size_t> budget_, bytes_{0}, peak_{0};
  std::atomic<double> inflation_{0.0};  // GreedyDual-Size's L
  std::atomic<uint64_t> made_{0}, hits_{0}, evictions_{0}, streamed_{0}, waited_{0};
};

}  // namespace prisme
