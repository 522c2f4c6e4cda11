// The two canvases the report's charts are drawn on (tools/analysis/report/chart_canvas.hpp) and
// the XML escaping of hand-written SVG (tools/analysis/report/svg_text.hpp).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/analysis/report/chart_canvas.hpp"
#include "tools/analysis/report/svg_text.hpp"

namespace mmc::tools {
namespace {

using ::testing::HasSubstr;

TEST(SvgText, EscapesWhatXmlReserves) {
  EXPECT_EQ(xml_escaped("a < b & \"c\" > d"), "a &lt; b &amp; &quot;c&quot; &gt; d");
  EXPECT_EQ(xml_escaped("plain 40°"), "plain 40°");
}

TEST(ChartCanvas, TheSvgCanvasWritesEachCallAsAShape) {
  SvgCanvas svg({200, 100});
  svg.line({0, 0}, {10, 20}, {255, 0, 0}, 1.5, true);
  svg.fill_polygon({{1, 1}, {5, 1}, {5, 5}}, {0, 128, 255});
  svg.circle({50, 50}, 3, {0, 0, 0}, 1.0);
  svg.text("n < 5", {20, 30}, 10.0, {40, 40, 40}, sim::TextAlign::kRight, true);
  svg.vertical_text("cost (rad)", {18, 50}, 10.0, {40, 40, 40});
  const std::string doc = svg.document();
  EXPECT_EQ(doc.rfind("<svg ", 0), 0u);
  EXPECT_THAT(doc, HasSubstr("width=\"200\" height=\"100\""));
  EXPECT_THAT(doc, HasSubstr("stroke=\"#ff0000\" stroke-width=\"1.5\" stroke-dasharray="));
  EXPECT_THAT(doc, HasSubstr("<polygon points=\"1.0,1.0 5.0,1.0 5.0,5.0\" fill=\"#0080ff\"/>"));
  EXPECT_THAT(doc, HasSubstr("<circle cx=\"50.0\" cy=\"50.0\" r=\"3\""));
  EXPECT_THAT(doc, HasSubstr("text-anchor=\"end\" fill=\"#282828\" font-weight=\"bold\">n &lt; 5</text>"));
  EXPECT_THAT(doc, HasSubstr("rotate(-90)"));
  EXPECT_EQ(doc.substr(doc.size() - 7), "</svg>\n");
}

TEST(ChartCanvas, TheRasterCanvasPaintsWhereItIsToldAndDashesHaveGaps) {
  RasterCanvas raster({100, 60});
  const sim::Rgb blue{0, 0, 255};
  raster.fill_polygon({{10, 10}, {30, 10}, {30, 30}, {10, 30}}, blue);
  EXPECT_EQ(sim::pixel_rgb(raster.image(), 20, 20), blue);
  EXPECT_EQ(sim::pixel_rgb(raster.image(), 50, 20), (sim::Rgb{255, 255, 255}));
  raster.line({0, 50}, {100, 50}, {0, 0, 0}, 1.0, true);
  int ink = 0;
  for (int x = 0; x < 100; ++x) ink += sim::pixel_rgb(raster.image(), x, 50).r < 128;
  EXPECT_GT(ink, 40);  // dashes
  EXPECT_LT(ink, 90);  // and gaps between them
  raster.vertical_text("cost", {80, 20}, 8.0, {0, 0, 0});
  int dark = 0;
  for (int y = 0; y < 60; ++y) dark += sim::pixel_rgb(raster.image(), 80, y).r < 128;
  EXPECT_GT(dark, 0);
}

}  // namespace
}  // namespace mmc::tools
