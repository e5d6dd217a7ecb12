// A row of an EXR as a profile: the channel itself, Rec. 709 luminance when Y is asked of
// an RGB image, and errors naming what exists.
#include "analysis/row_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace prisme::analysis {
namespace {

ExrImage rgbImage() {
  ExrImage im;
  im.width = 3;
  im.height = 2;
  im.channelNames = {"B", "G", "R"};
  im.channels = {{0, 0, 0, 1, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 0, 2}};
  return im;
}

TEST(RowProfile, YOfAnRgbImageIsTheRec709Luminance) {
  std::vector<double> p = rowProfile(rgbImage(), 1, "Y");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0], 0.0722, 1e-7);
  EXPECT_NEAR(p[1], 0.7152, 1e-7);
  EXPECT_NEAR(p[2], 2 * 0.2126, 1e-7);
  EXPECT_EQ(rowProfile(rgbImage(), 1, "R")[2], 2.0);
}

TEST(RowProfile, RowsOutsideTheImageAndMissingChannelsAreErrors) {
  try {
    rowProfile(rgbImage(), 2, "Y");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rows 0 to 1"), std::string::npos) << e.what();
  }
  try {
    rowProfile(rgbImage(), 0, "Z");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("its channels: B, G, R"), std::string::npos) << e.what();
  }
}

TEST(RowProfile, PlotHasOnePointPerPixelOnLinearAxes) {
  PlotSpec plot = rowProfilePlot({1, 2, 3, 4}, "strip", "Y", 7);
  EXPECT_FALSE(plot.logX || plot.logY);
  ASSERT_EQ(plot.series.size(), 1u);
  EXPECT_EQ(plot.series[0].points.size(), 4u);
  EXPECT_EQ(plot.series[0].points[2].second, 3.0);
  EXPECT_NE(renderSvg(plot).find("<svg"), std::string::npos);
}

TEST(RowProfile, NonFiniteValuesAreLeftOutOfThePlotAndCounted) {
  PlotSpec plot = rowProfilePlot({1, NAN, 3, INFINITY}, "strip", "Y", 0);
  ASSERT_EQ(plot.series[0].points.size(), 2u);
  EXPECT_EQ(plot.series[0].points[1].second, 3.0);
  EXPECT_NE(plot.footnote.find("2 non-finite values left out (the first at column 1)"),
            std::string::npos)
      << plot.footnote;
  EXPECT_EQ(renderSvg(plot).find("nan"), std::string::npos);
}

}  // namespace
}  // namespace prisme::analysis
