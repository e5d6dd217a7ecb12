// The figure primitives: bitmap font, heat-map scale and legend, contact sheet, SVG plots,
// the JSON writer (read back with prisme's own parser).
#include <gtest/gtest.h>

#include "analysis/bitmap_font.h"
#include "analysis/contact_sheet.h"
#include "analysis/heatmap.h"
#include "analysis/json_writer.h"
#include "analysis/svg_plot.h"
#include "scene/json.h"

namespace prisme::analysis {
namespace {

int ink(const Glyph& g) {
  int n = 0;
  for (unsigned char row : g) n += __builtin_popcount(row);
  return n;
}

TEST(BitmapFont, EveryDigitHasItsOwnGlyph) {
  for (char a = '0'; a <= '9'; ++a) {
    EXPECT_GT(ink(glyphFor(a)), 5) << a;
    for (char b = a + 1; b <= '9'; ++b) EXPECT_NE(glyphFor(a), glyphFor(b)) << a << b;
  }
  EXPECT_EQ(glyphFor('e'), glyphFor('E'));  // lower case drawn as upper case
  EXPECT_EQ(glyphFor('~'), glyphFor('?'));  // unknown characters are visible
  EXPECT_EQ(ink(glyphFor(' ')), 0);
  EXPECT_EQ(textWidth("10+"), 3 * kGlyphAdvance - 1);
  EXPECT_EQ(textWidth("10+", 2), 2 * (3 * kGlyphAdvance - 1));
}

TEST(BitmapFont, DrawsTheGlyphPixels) {
  Canvas c(20, 10, {255, 255, 255});
  c.drawText(1, 1, "1", {0, 0, 0});
  const Glyph& g = glyphFor('1');
  for (int r = 0; r < kGlyphHeight; ++r)
    for (int col = 0; col < kGlyphWidth; ++col) {
      bool on = g[r] & (1u << (kGlyphWidth - 1 - col));
      EXPECT_EQ(c.at(1 + col, 1 + r).r, on ? 0 : 255);
    }
}

double lightness(Rgb8 c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

TEST(Heatmap, ScaleRisesInLightnessToYellowAndClamps) {
  double previous = -1.0;
  for (int i = 0; i <= 80; ++i) {
    double l = lightness(heatColour(i / 100.0));
    EXPECT_GT(l, previous) << i;
    previous = l;
  }
  Rgb8 top = heatColour(1.0), over = heatColour(7.0);
  EXPECT_EQ(top.r, over.r);
  EXPECT_EQ(heatColour(-1.0).g, heatColour(0.0).g);
  EXPECT_EQ(heatColour(std::nan("")).b, heatColour(0.0).b);
}

TEST(Heatmap, LegendTicksAreRoundNumbersUpToTheTop) {
  EXPECT_EQ(legendTicks(10.0), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(legendTicks(5.0), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(tickLabel(2.5), "2.5");
  EXPECT_EQ(tickLabel(10.0), "10");
}

TEST(Heatmap, MapIsZoomedAndColouredWithALegend) {
  DeltaEMap m{4, 3, std::vector<float>(12, 0.0f)};
  m.values[5] = 20.0f;  // above the scale: the top colour
  HeatmapStyle style;
  style.targetSize = 40;
  Canvas c = drawHeatmap(m, style);
  const int zoom = 10, top = 2 * kGlyphHeight + 8 + 8;
  EXPECT_GT(c.width(), 4 * zoom + 16);
  Rgb8 hot = c.at(8 + 1 * zoom + 5, top + 1 * zoom + 5), cold = c.at(8 + 5, top + 5);
  EXPECT_EQ(hot.r, heatColour(1.0).r);
  EXPECT_EQ(cold.b, heatColour(0.0).b);
}

TEST(ContactSheet, LaysOutCellsWithCaptions) {
  SheetCell cell{std::vector<std::uint8_t>(8 * 6 * 3, 128), 8, 6, {"RGB", "DE 1.0"}};
  Canvas c = drawContactSheet({cell, cell, cell}, 2, 40);
  const int zoom = 5;
  EXPECT_EQ(c.at(10 + 2, 10 + 2).r, 128);
  EXPECT_GT(c.height(), 2 * (6 * zoom + 2 * kGlyphHeight));
  EXPECT_GT(c.width(), 2 * 8 * zoom);
}

TEST(SvgPlot, OneLinePerSeriesAndLogTicks) {
  PlotSpec p;
  p.title = "a <b> & c";
  p.series.push_back({"rgb", {{0.1, 3.0}, {0.2, 2.0}, {0.4, 1.9}}, false, -1});
  p.series.push_back({"hero", {{0.1, 9.0}, {0.0, 1.0}, {0.4, 2.0}}, true, -1});  // 0 skipped
  std::string svg = renderSvg(p);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; c"), std::string::npos);
  size_t lines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1))
    ++lines;
  EXPECT_EQ(lines, 2u);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(axisTicks(0.9, 120, true), (std::vector<double>{1, 2, 5, 10, 20, 50, 100}));
  EXPECT_EQ(axisTicks(0.5, 2000, true), (std::vector<double>{1, 10, 100, 1000}));
  EXPECT_EQ(axisTicks(0, 10, false), (std::vector<double>{0, 2, 4, 6, 8, 10}));
}

TEST(JsonWriter, ProducesJsonThatParsesBack) {
  JsonWriter w;
  w.beginObject().field("name", "full:5 \"q\"\n").field("n", 3).field("x", 0.25);
  w.field("inf", 1.0 / 0.0).field("ok", true);
  w.key("list").beginArray().value(1).value(2.5).beginObject().endObject().endArray();
  w.key("empty").beginArray().endArray().endObject();
  auto doc = json::Document::parse(w.str());
  const json::Value& root = doc->root();
  EXPECT_EQ(root.find("name")->asString(), "full:5 \"q\"\n");
  EXPECT_EQ(root.find("n")->asNumber(), 3.0);
  EXPECT_EQ(root.find("x")->asNumber(), 0.25);
  EXPECT_TRUE(root.find("inf")->isNull());
  EXPECT_TRUE(root.find("ok")->asBool());
  EXPECT_EQ(root.find("list")->size(), 3u);
  EXPECT_EQ(root.find("empty")->size(), 0u);
}

}  // namespace
}  // namespace prisme::analysis
