// The chunk schedule of `prisme compare`: with a time budget every representation must get
// the same time (within a few percent), whatever a sample costs; with a spp target the
// levels are the powers of two with equal halves. Deterministic: the renders are a cost
// model t = overhead + perSample * spp with a reproducible jitter, no clock is read.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/compare_render.h"

namespace prisme::analysis {
namespace {

struct Simulated {
  std::vector<SweepLevel> levels;
  double seconds = 0.0;
  int spp = 0;
};

Simulated simulate(const SweepTarget& target, double overhead, double perSample, double jitter,
                   unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.0 - jitter, 1.0 + jitter);
  Simulated s;
  int expectedChunk = 0;
  driveSweep(
      target,
      [&](int spp, int chunk, ChunkRole role) {
        EXPECT_EQ(chunk, expectedChunk++);  // seeds base + 0, 1, 2, ...: the same for all
        EXPECT_EQ(role == ChunkRole::First, chunk == 0);
        EXPECT_GE(spp, 1);
        s.spp += spp;
        double t = (overhead + perSample * spp) * u(rng);
        s.seconds += t;
        return t;
      },
      [&](const SweepLevel& lv) { s.levels.push_back(lv); });
  return s;
}

TEST(CompareSchedule, TimeBudgetIsUsedToWithinAFewPercentForAnyCostPerSample) {
  // Per-sample costs over a factor 10 (rgb to full:1) and fixed costs per chunk (scene
  // preparation) from none to a lot, on budgets from short to long.
  // (Budgets stay below the sweep's cap of 65536 spp.)
  for (double budget : {0.5, 2.0, 6.0})
    for (double perSample : {1e-4, 1.8e-4, 3e-4, 1e-3})
      for (double overhead : {0.0, 2e-3, 2e-2}) {
        SweepTarget target;
        target.timeBudget = budget;
        Simulated s = simulate(target, overhead, perSample, 0.05, 3);
        // The first two 1-spp chunks are always rendered, even past a tiny budget.
        if (2.0 * (overhead + perSample) * 1.05 > budget) continue;
        EXPECT_NEAR(s.seconds, budget, 0.05 * budget)
            << "budget " << budget << " per sample " << perSample << " overhead " << overhead;
        ASSERT_FALSE(s.levels.empty());
        EXPECT_TRUE(s.levels.back().last);
        EXPECT_DOUBLE_EQ(s.levels.back().seconds, s.seconds);
        EXPECT_EQ(s.levels.back().sppA + s.levels.back().sppB, s.spp);
      }
}

TEST(CompareSchedule, RepresentationsOfDifferentCostGetEqualTime) {
  // rgb and full:5 as measured by render_throughput (full:5 1.66x rgb per sample), 0.5 s:
  // the stop-before-the-next-doubling rule gave them 0.26 s and 0.46 s.
  SweepTarget target;
  target.timeBudget = 0.5;
  // Chunk times scatter by +-30%, as on a shared machine.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Simulated rgb = simulate(target, 1e-3, 1.0e-4, 0.3, seed);
    Simulated full5 = simulate(target, 1e-3, 1.66e-4, 0.3, seed + 100);
    EXPECT_NEAR(full5.seconds / rgb.seconds, 1.0, 0.1) << seed;
  }
}

TEST(CompareSchedule, LevelsSplitIntoIndependentHalvesThatAddUp) {
  SweepTarget target;
  target.timeBudget = 3.0;
  Simulated s = simulate(target, 5e-3, 2e-4, 0.05, 9);
  int before = 1;  // the first chunk
  for (size_t i = 0; i < s.levels.size(); ++i) {
    const SweepLevel& lv = s.levels[i];
    EXPECT_EQ(lv.sppA, before) << i;  // half A: every chunk before the level
    if (!lv.last) {
      EXPECT_EQ(lv.sppB, lv.sppA) << i;
    }
    EXPECT_GE(lv.sppB, lv.sppA) << i;  // the last: the doubling chunk plus top-ups
    EXPECT_EQ(lv.last, i + 1 == s.levels.size());
    before += lv.sppB;
  }
}

TEST(CompareSchedule, SppTargetGivesPowersOfTwoWithEqualHalves) {
  SweepTarget target;
  target.spp = 64;
  Simulated s = simulate(target, 1e-3, 1e-4, 0.0, 1);
  ASSERT_EQ(s.levels.size(), 6u);  // 2, 4, ..., 64
  for (size_t i = 0; i < s.levels.size(); ++i) {
    EXPECT_EQ(s.levels[i].sppA, 1 << i);
    EXPECT_EQ(s.levels[i].sppB, 1 << i);
  }
  EXPECT_EQ(s.spp, 64);
}

TEST(CompareSchedule, CostModelSeparatesTheFixedCostFromThePerSampleCost) {
  ChunkCostModel m;
  m.add(4, 0.01 + 4 * 0.002);
  m.add(8, 0.01 + 8 * 0.002);
  EXPECT_NEAR(m.predict(100), 0.01 + 100 * 0.002, 1e-12);
  EXPECT_EQ(m.sppWithin(0.01 + 50 * 0.002 + 1e-9), 50);
  EXPECT_EQ(m.sppWithin(0.005), 0);
}

}  // namespace
}  // namespace prisme::analysis
