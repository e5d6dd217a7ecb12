#include "textures/tile_cache.h"

namespace prisme {

TileCache::TileCache(size_t budgetBytes) : shards_(kShards), budget_(budgetBytes) {}

TileCache& TileCache::textures() {
  static TileCache cache(kDefaultBudgetBytes);
  return cache;
}

uint64_t TileCache::newImageId() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

size_t TileCache::KeyHash::operator()(const TileKey& k) const {
  // splitmix64's finaliser over the packed key: neighbouring tiles land in different shards.
  uint64_t h = k.image * 0x9E3779B97F4A7C15ull ^ (uint64_t(uint32_t(k.level)) << 58) ^
               (uint64_t(uint32_t(k.y)) << 29) ^ uint64_t(uint32_t(k.x));
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return static_cast<size_t>(h);
}

void TileCache::setBudget(size_t bytes) {
  budget_.store(bytes);
  while (bytes_.load() > bytes && evictOne()) {
  }
}

TilePtr TileCache::find(const TileKey& key) {
  Shard& s = shardOf(key);
  std::lock_guard lock(s.mutex);
  auto it = s.map.find(key);
  if (it == s.map.end()) return nullptr;
  // A hit restores the tile's priority to L + cost / bytes.
  auto node = s.order.extract(it->second);
  node.key() = inflation_.load(std::memory_order_relaxed) + node.mapped().weight;
  it->second = s.order.insert(std::move(node));
  hits_.fetch_add(1, std::memory_order_relaxed);
  return it->second->second.tile;
}

TileCache::Claim TileCache::claim(const TileKey& key) {
  Shard& s = shardOf(key);
  std::lock_guard lock(s.mutex);
  Claim c;
  // Inserted by another thread since find() looked.
  if (auto it = s.map.find(key); it != s.map.end()) {
    hits_.fetch_add(1, std::memory_order_relaxed);
    c.tile = it->second->second.tile;
    return c;
  }
  if (auto it = s.making.find(key); it != s.making.end()) {
    waited_.fetch_add(1, std::memory_order_relaxed);
    c.future = it->second->future;
    return c;
  }
  c.making = std::make_shared<Making>();
  c.maker = true;
  s.making.emplace(key, c.making);
  return c;
}

void TileCache::settle(const TileKey& key, Claim& c, TilePtr tile, std::exception_ptr error) {
  {
    Shard& s = shardOf(key);
    std::lock_guard lock(s.mutex);
    s.making.erase(key);
  }
  // Outside the lock: the waiters wake to a shard they can use.
  if (error)
    c.making->promise.set_exception(error);
  else
    c.making->promise.set_value(std::move(tile));
}

bool TileCache::holds(const TileKey& key) {
  Shard& s = shardOf(key);
  std::lock_guard lock(s.mutex);
  return s.map.count(key) > 0;
}

TilePtr TileCache::insert(const TileKey& key, TilePtr tile) {
  made_.fetch_add(1, std::memory_order_relaxed);
  const size_t n = tile->bytes();
  if (!reserve(n)) return tile;
  Shard& s = shardOf(key);
  std::lock_guard lock(s.mutex);
  auto it = s.map.find(key);
  if (it != s.map.end()) {
    bytes_.fetch_sub(n);
    return it->second->second.tile;
  }
  const double weight = tile->sourceTexels / static_cast<double>(n);
  auto at = s.order.emplace(inflation_.load(std::memory_order_relaxed) + weight,
                            Entry{key, tile, n, weight});
  s.map.emplace(key, at);
  return tile;
}

bool TileCache::reserve(size_t n) {
  for (;;) {
    const size_t limit = budget_.load();
    if (n > limit) return false;
    size_t cur = bytes_.load();
    if (cur + n <= limit) {
      if (!bytes_.compare_exchange_weak(cur, cur + n)) continue;
      size_t peak = peak_.load();
      while (cur + n > peak && !peak_.compare_exchange_weak(peak, cur + n)) {
      }
      return true;
    }
    // Nothing left to evict: the rest of the budget is reserved by tiles being inserted.
    if (!evictOne()) return false;
  }
}

bool TileCache::evictOne() {
  for (;;) {
    size_t best = kShards;
    double lowest = 0.0;
    for (size_t i = 0; i < kShards; ++i) {
      Shard& s = shards_[i];
      std::lock_guard lock(s.mutex);
      if (!s.order.empty() && (best == kShards || s.order.begin()->first < lowest)) {
        best = i;
        lowest = s.order.begin()->first;
      }
    }
    if (best == kShards) return false;
    Shard& s = shards_[best];
    std::lock_guard lock(s.mutex);
    // Another thread may have emptied the shard since: look again. Its victim may also have
    // changed, to one of at most the priority seen then or a hit one: either is fair.
    if (s.order.empty()) continue;
    auto victim = s.order.begin();
    double l = inflation_.load();
    while (victim->first > l && !inflation_.compare_exchange_weak(l, victim->first)) {
    }
    bytes_.fetch_sub(victim->second.bytes);
    s.map.erase(victim->second.key);
    s.order.erase(victim);
    evictions_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
}

void TileCache::drop(uint64_t image) {
  for (Shard& s : shards_) {
    std::lock_guard lock(s.mutex);
    for (auto it = s.order.begin(); it != s.order.end();) {
      if (it->second.key.image != image) {
        ++it;
        continue;
      }
      bytes_.fetch_sub(it->second.bytes);
      s.map.erase(it->second.key);
      it = s.order.erase(it);
    }
  }
}

TileCacheStats TileCache::stats() const {
  TileCacheStats out;
  out.made = made_.load();
  out.hits = hits_.load();
  out.evictions = evictions_.load();
  out.streamed = streamed_.load();
  out.waited = waited_.load();
  out.bytes = bytes_.load();
  out.peakBytes = peak_.load();
  out.budget = budget_.load();
  return out;
}

void TileCache::resetStats() {
  made_.store(0);
  hits_.store(0);
  evictions_.store(0);
  streamed_.store(0);
  waited_.store(0);
  peak_.store(bytes_.load());
}

}  // namespace prisme
