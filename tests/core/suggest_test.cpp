// "Did you mean": the edit distance and the closeness rule shared by scene keys and the
// command line.
#include "core/suggest.h"

#include <gtest/gtest.h>

namespace prisme {
namespace {

TEST(Suggest, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("spp", "spp"), 0u);
  EXPECT_EQ(editDistance("sp", "spp"), 1u);
  EXPECT_EQ(editDistance("rendr", "render"), 1u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
}

TEST(Suggest, ClosestMatchFindsANearNameAndNothingForAFarOne) {
  std::vector<std::string> options = {"--spp", "--seed", "--spectral", "--png"};
  ASSERT_NE(closestMatch("--sp", options), nullptr);
  EXPECT_EQ(*closestMatch("--sp", options), "--spp");
  ASSERT_NE(closestMatch("--spectra", options), nullptr);
  EXPECT_EQ(*closestMatch("--spectra", options), "--spectral");
  EXPECT_EQ(closestMatch("--working-space", options), nullptr);
  std::vector<std::string> keys = {"kd", "ks"};
  EXPECT_EQ(closestMatch("colour", keys), nullptr);
  ASSERT_NE(closestMatch("kD", keys), nullptr);
  EXPECT_EQ(*closestMatch("kD", keys), "kd");
}

TEST(Suggest, CaseCostsNothingAndTheCandidateCloserAsTypedWinsATie) {
  std::vector<std::string> distributions = {"beckmann", "ggx"};
  ASSERT_NE(closestMatch("GGX", distributions), nullptr);
  EXPECT_EQ(*closestMatch("GGX", distributions), "ggx");
  std::vector<std::string> names = {"red", "Red"};
  ASSERT_NE(closestMatch("RED", names), nullptr);
  EXPECT_EQ(*closestMatch("RED", names), "Red");
  EXPECT_EQ(*closestMatch("red", names), "red");
  EXPECT_EQ(closestMatch("BLUE", names), nullptr);
}

TEST(Suggest, DidYouMeanIsEmptyWhenNothingIsClose) {
  std::vector<std::string> types = {"point", "spot"};
  EXPECT_EQ(didYouMean("Point", types), "; did you mean 'point'?");
  EXPECT_EQ(didYouMean("environment", types), "");
}

}  // namespace
}  // namespace prisme
