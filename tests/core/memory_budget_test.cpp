#include "core/memory_budget.h"

#include <gtest/gtest.h>

#include <limits>

namespace prisme {
namespace {

TEST(MemoryBudget, SizeBeyondTheMachineIsNamedWithBothAmounts) {
  auto why =
      exceedsMemory(240'000'000'000ull, "resolution 100000x100000", "the film", 24'000'000'000ull);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "resolution 100000x100000 needs 240 GB for the film; this machine has 24 GB");
  EXPECT_FALSE(exceedsMemory(1'000'000ull, "x", "y", 24'000'000'000ull));
  EXPECT_FALSE(exceedsMemory(1ull << 62, "x", "y", 0));  // unknown memory refuses nothing
}

TEST(MemoryBudget, ByteCountsSaturateInsteadOfWrapping) {
  EXPECT_EQ(saturatingBytes(1ull << 40, 1ull << 30), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(saturatingBytes(1000, 24), 24000u);
}

TEST(MemoryBudget, PhysicalMemoryIsReadable) {
  EXPECT_GT(physicalMemoryBytes(), 64ull << 20);  // any machine that runs these tests
}

}  // namespace
}  // namespace prisme
