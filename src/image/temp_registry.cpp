#include "image/temp_registry.h"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace prisme {
namespace {

// A command writes at most a handful of files at once (EXR, PNG); a few spare slots cover
// concurrent writers in tests.
constexpr int kSlots = 16;

// Free -> Filling (a writer copies the name) -> Ready (the handler may unlink it) -> Free.
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

Slot gSlots[kSlots];

static_assert(std::atomic<int>::is_always_lock_free, "the handler reads slot states");

}  // namespace

int registerTemporary(const char* path) noexcept {
  const std::size_t length = std::strlen(path);
  if (length >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (gSlots[i].state.compare_exchange_strong(expected, kFilling)) {
      std::memcpy(gSlots[i].path, path, length + 1);
      gSlots[i].state.store(kReady);
      return i;
    }
  }
  return -1;
}

void unregisterTemporary(int slot) noexcept {
  if (slot >= 0 && slot < kSlots) gSlots[slot].state.store(kFree);
}

void removeRegisteredTemporaries() noexcept {
  for (Slot& s : gSlots)
    if (s.state.load() == kReady) ::unlink(s.path);
}

}  // namespace prisme
