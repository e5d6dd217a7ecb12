#include "core/memory_budget.h"

#include <unistd.h>

#include <cstdio>
#include <limits>

namespace prisme {
namespace {

std::string gigabytes(uint64_t bytes) {
  char buf[32];
  double gb = static_cast<double>(bytes) / 1e9;
  std::snprintf(buf, sizeof buf, gb < 10.0 ? "%.1f GB" : "%.0f GB", gb);
  return buf;
}

}  // namespace

uint64_t physicalMemoryBytes() {
  long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return 0;
  return saturatingBytes(static_cast<uint64_t>(pages), static_cast<uint64_t>(pageSize));
}

std::optional<std::string> exceedsMemory(uint64_t bytes, const std::string& what,
                                         const std::string& purpose, uint64_t available) {
  if (available == 0 || bytes <= available) return std::nullopt;
  return what + " needs " + gigabytes(bytes) + " for " + purpose + "; this machine has " +
         gigabytes(available);
}

uint64_t saturatingBytes(uint64_t count, uint64_t size) {
  if (size != 0 && count > std::numeric_limits<uint64_t>::max() / size)
    return std::numeric_limits<uint64_t>::max();
  return count * size;
}

}  // namespace prisme
