// Plots: tick arithmetic against hand-computed nice numbers, a known line
// landing on the pixels its axes predict, contour fills equal to the colour
// map at the analytic value, the force plot's unit conversion, and errors.
#include "render/contour_plot.hpp"
#include "render/force_plot.hpp"
#include "render/line_plot.hpp"
#include "render/number_format.hpp"
#include "render/surface_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rw {
namespace {

TEST(PlotAxes, NiceTicks) {
  EXPECT_EQ(nice_ticks(0, 9.7).values, (std::vector<double>{0, 2, 4, 6, 8}));
  const Ticks t = nice_ticks(-0.2, 0.6);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_EQ(t.values[1], 0.0);
  EXPECT_DOUBLE_EQ(nice_ticks(0, 1, 4).step, 0.25);
  EXPECT_DOUBLE_EQ(nice_ticks(150, 400, 5).step, 50);
  const AxisRange r = nice_range(3.2, 97);
  EXPECT_DOUBLE_EQ(r.min, 0);
  EXPECT_DOUBLE_EQ(r.max, 100);
  EXPECT_THROW(nice_ticks(1, 1), std::invalid_argument);
  EXPECT_THROW(nice_ticks(0, NAN), std::invalid_argument);
}

TEST(NumberFormat, LabelsUseTheDecimalsTheStepNeeds) {
  EXPECT_EQ(format_tick(0.75, 0.25), "0.75");
  EXPECT_EQ(format_tick(-0.0, 0.1), "0.0");
  EXPECT_EQ(format_tick(-1e-17, 0.2), "0.0");
  EXPECT_EQ(format_tick(250, 50), "250");
  EXPECT_EQ(format_value(133.333, 66.667), "133");
  EXPECT_EQ(format_value(0.1234, 0.0167), "0.123");
  EXPECT_EQ(format_value(1.5e7, 1e6), "1.5e+07");
}

// A plot with a fixed data area: x 0..10 over columns 60..300, y 0..10 over rows 200..20.
LinePlot diagonal_plot() {
  LinePlot p;
  p.x_axis = {"x", 0.0, 10.0};
  p.y_axis = {"y", 0.0, 10.0};
  p.series.push_back({"y = x", {0, 10}, {0, 10}, Rgb{255, 0, 0}, Dash::solid, 2.0});
  p.legend = LegendCorner::none;
  p.grid = false;
  p.font_px = 12;
  p.plot_area = PixelRect{60, 20, 300, 200};
  return p;
}

TEST(LinePlot, KnownLineLandsOnThePixelsTheAxesPredict) {
  Font font = Font::load_default();
  const Image im = render_line_plot(diagonal_plot(), font, 340, 240);
  int checked = 0;
  for (int x = 70; x < 290; ++x) {
    double sum = 0, n = 0;
    for (int y = 20; y < 200; ++y) {
      const Rgb c = im.at(x, y);
      if (c.r > 200 && c.g < 100 && c.b < 100) {
        sum += y + 0.5;
        n += 1;
      }
    }
    ASSERT_GT(n, 0) << "no line in column " << x;
    // y = x maps column centre xc to row 200 - (xc - 60) * 180 / 240.
    const double expected = 200 - (x + 0.5 - 60) * 180.0 / 240.0;
    EXPECT_NEAR(sum / n, expected, 0.75) << "column " << x;
    ++checked;
  }
  EXPECT_EQ(checked, 220);
  // The frame runs along the data area's edges; ticks every 2 (nice step for 0..10): x = 4 sits below column 156.
  EXPECT_LT(im.at(60, 100).r, 60);
  EXPECT_LT(im.at(150, 199).r, 60);
  EXPECT_LT(im.at(156, 201).r, 60);
  EXPECT_EQ(im.at(166, 201), kWhite);
}

TEST(LinePlot, RejectsBadSeries) {
  Font font = Font::load_default();
  LinePlot p = diagonal_plot();
  p.series[0].y.push_back(3);
  try {
    render_line_plot(p, font, 340, 240);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("y = x"), std::string::npos) << e.what();
  }
  p = diagonal_plot();
  p.series[0].x = {NAN, NAN};
  EXPECT_THROW(render_line_plot(p, font, 340, 240), std::invalid_argument);
  p = diagonal_plot();
  p.plot_area.reset();
  EXPECT_THROW(render_line_plot(p, font, 40, 30), std::invalid_argument);  // no room for the labels
}

TEST(ForcePlot, ShowsKilonewtonsAndLabelsPeaks) {
  const std::vector<ForceRun> runs{{"300 km/h", {-0.1, 0.0, 0.1}, {170e3, 250e3, 160e3}}};
  const LinePlot p = make_force_plot("t", runs, {{"P1", 0.0, 250e3, 0}, {"min", 0.1, 160e3, 0}},
                                     WeldProfile{{-0.05, 0, 0.05}, {0, 0.2, 0}});
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].y, (std::vector<double>{170, 250, 160}));
  ASSERT_EQ(p.markers.size(), 2u);
  EXPECT_EQ(p.markers[0].label, "P1 250.0 kN");
  EXPECT_EQ(p.markers[0].y, 250);
  EXPECT_EQ(p.markers[1].shape, Marker::diamond);
  ASSERT_TRUE(p.underlay.has_value());
  EXPECT_EQ(p.underlay->y, (std::vector<double>{0, 0.2, 0}));
  EXPECT_THROW(make_force_plot("t", runs, {{"P2", 0, 1, 1}}, std::nullopt), std::invalid_argument);
}

// v = x on [0, 1]^2, 10 bands, data area columns 50..250.
ContourPlot linear_contour() {
  ContourPlot p;
  p.field.x = {0, 0.5, 1};
  p.field.y = {0, 1};
  p.field.values = {0, 0.5, 1, 0, 0.5, 1};
  p.color_map = make_color_map("fe_classic", 10, 0, 1);
  p.highlight_levels = {0.58};
  p.font_px = 12;
  p.plot_area = PixelRect{50, 10, 250, 110};
  return p;
}

TEST(ContourPlot, FillEqualsTheColourMapAtTheAnalyticValue) {
  Font font = Font::load_default();
  const ContourPlot p = linear_contour();
  const Image im = render_contour_plot(p, font, 360, 150);
  for (int k = 0; k < 10; ++k) {
    const int column = 50 + 20 * k + 10;  // middle of band k
    for (int y : {20, 60}) EXPECT_EQ(im.at(column, y), p.color_map.colors()[static_cast<std::size_t>(k)]) << k;
  }
  // Isolines at band boundaries x = k / 10 (column 50 + 20 k) are dark; the thick highlight at 0.58 -> column 166.
  EXPECT_NE(im.at(89, 60), p.color_map.colors()[1]);
  EXPECT_NE(im.at(90, 60), p.color_map.colors()[2]);
  EXPECT_LT(im.at(166, 60).g, 80);
  EXPECT_LT(im.at(166, 60).r, 80);
}

TEST(ContourPlot, RejectsBadGrids) {
  Font font = Font::load_default();
  ContourPlot p = linear_contour();
  p.field.x = {0, 1, 0.5};
  EXPECT_THROW(render_contour_plot(p, font, 360, 150), std::invalid_argument);
  p = linear_contour();
  p.field.values.pop_back();
  EXPECT_THROW(render_contour_plot(p, font, 360, 150), std::invalid_argument);
  p = linear_contour();
  p.field.values[2] = NAN;
  EXPECT_THROW(render_contour_plot(p, font, 360, 150), std::invalid_argument);
}

TEST(SurfacePlot, RejectsBadInput) {
  Font font = Font::load_default();
  SurfacePlot p;
  p.field = linear_contour().field;
  p.elevation_deg = 90;
  EXPECT_THROW(render_surface_plot(p, font, 320, 240), std::invalid_argument);
  p.elevation_deg = 30;
  p.points.push_back({0.5, 0.5, NAN, kBlack});
  EXPECT_THROW(render_surface_plot(p, font, 320, 240), std::invalid_argument);
}

}  // namespace
}  // namespace rw
