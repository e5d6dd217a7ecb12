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
  s.lru.splice(s.lru.begin(), s.lru, it->second);
  hits_.fetch_add(1, std::memory_order_relaxed);
  return it->second->tile;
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
    return it->second->tile;
  }
  s.lru.push_front({key, tile, n});
  s.map.emplace(key, s.lru.begin());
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
  for (size_t tried = 0; tried < kShards; ++tried) {
    Shard& s = shards_[hand_.fetch_add(1, std::memory_order_relaxed) % kShards];
    std::lock_guard lock(s.mutex);
    if (s.lru.empty()) continue;
    const Entry& victim = s.lru.back();
    bytes_.fetch_sub(victim.bytes);
    s.map.erase(victim.key);
    s.lru.pop_back();
    evictions_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  return false;
}

void TileCache::drop(uint64_t image) {
  for (Shard& s : shards_) {
    std::lock_guard lock(s.mutex);
    for (auto it = s.lru.begin(); it != s.lru.end();) {
      if (it->key.image != image) {
        ++it;
        continue;
      }
      bytes_.fetch_sub(it->bytes);
      s.map.erase(it->key);
      it = s.lru.erase(it);
    }
  }
}

TileCacheStats TileCache::stats() const {
  TileCacheStats out;
  out.made = made_.load();
  out.hits = hits_.load();
  out.evictions = evictions_.load();
  out.bytes = bytes_.load();
  out.peakBytes = peak_.load();
  out.budget = budget_.load();
  return out;
}

void TileCache::resetStats() {
  made_.store(0);
  hits_.store(0);
  evictions_.store(0);
  peak_.store(bytes_.load());
}

}  // namespace prisme
