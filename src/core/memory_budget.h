#pragma once
// Sizes that input can ask for (an image resolution, a PNG header) checked against what the
// machine can hold before anything is allocated: a resolution of 100000x100000 would
// otherwise ask for 240 GB and end in an out-of-memory kill with no message.
#include <cstdint>
#include <optional>
#include <string>

namespace prisme {

// The machine's physical memory in bytes (sysconf), or 0 when it cannot be read.
uint64_t physicalMemoryBytes();

// "<what> needs 240 GB for <purpose>; this machine has 24 GB" when `bytes` exceeds the
// physical memory (`available` stands in for it in tests; 0 = unknown, nothing refused), else
// nullopt. The caller raises it as a located error.
std::optional<std::string> exceedsMemory(uint64_t bytes, const std::string& what,
                                         const std::string& purpose,
                                         uint64_t available = physicalMemoryBytes());

// Bytes for `count` items of `size` bytes, saturating instead of wrapping around.
uint64_t saturatingBytes(uint64_t count, uint64_t size);

}  // namespace prisme
