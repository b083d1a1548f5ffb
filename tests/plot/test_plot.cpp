// SVG plots: documents parse back as well-formed XML with the expected elements, data map to
// the right pixels, bad data is rejected, files are written atomically.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "mini_xml.hpp"
#include "plot/bar_chart.hpp"
#include "plot/colormap.hpp"
#include "plot/line_plot.hpp"
#include "plot/ticks.hpp"
#include "plot/top_view_plot.hpp"

namespace {

struct XmlElementRect {
  double x, y, w, h;
};

using namespace loong::plot;
using loong::plot::testing::elements_named;
using loong::plot::testing::parse_points;
using loong::plot::testing::parse_xml;

TEST(MiniXml, RejectsMalformedDocuments) {
  // The checker itself must be able to fail.
  EXPECT_THROW(parse_xml("<svg><g></svg>"), std::runtime_error);
  EXPECT_THROW(parse_xml("<svg a=\"1\" a=\"2\"/>"), std::runtime_error);
  EXPECT_THROW(parse_xml("<svg>a & b</svg>"), std::runtime_error);
  EXPECT_THROW(parse_xml("<svg/><svg/>"), std::runtime_error);
  EXPECT_NO_THROW(parse_xml("<svg><g x=\"&lt;\">t</g></svg>"));
}

TEST(Ticks, NiceSteps) {
  const Ticks a = nice_ticks(0, 10);
  EXPECT_DOUBLE_EQ(a.step, 2.0);
  EXPECT_EQ(a.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const Ticks b = nice_ticks(0.13, 0.87);
  EXPECT_NEAR(b.step, 0.1, 1e-15);
  EXPECT_NEAR(b.lo, 0.1, 1e-12);
  EXPECT_NEAR(b.hi, 0.9, 1e-12);
  EXPECT_EQ(b.values.size(), 9u);
  const Ticks c = nice_ticks(-3, 47);  // raw step 10 -> 10
  EXPECT_DOUBLE_EQ(c.step, 10.0);
  EXPECT_DOUBLE_EQ(c.lo, -10.0);
  EXPECT_DOUBLE_EQ(c.hi, 50.0);
  const Ticks d = nice_ticks(5, 5);  // degenerate: widened, still covers the value
  EXPECT_LT(d.lo, 5.0);
  EXPECT_GT(d.hi, 5.0);
  EXPECT_THROW(nice_ticks(1, 0), std::invalid_argument);
  EXPECT_THROW(nice_ticks(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_EQ(tick_label(1.25, 0.25), "1.25");
  EXPECT_EQ(tick_label(20, 10), "20");
  EXPECT_EQ(tick_label(-1e-17, 0.1), "0.0");
}

TEST(Colormap, ViridisEnds) {
  EXPECT_EQ(viridis(0.0), "#440154");
  EXPECT_EQ(viridis(1.0), "#fde725");
  EXPECT_EQ(viridis(0.5), "#21918c");
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
  EXPECT_EQ(viridis(std::numeric_limits<double>::quiet_NaN()), viridis(0.0));
}

LinePlot three_series() {
  LinePlot p;
  p.title = "speed & thrust <test>";
  p.x_label = "t [s]";
  p.y_label = "v [m/s]";
  for (int s = 0; s < 3; ++s) {
    Series ser;
    ser.name = s == 1 ? "a<b" : "series " + std::to_string(s);
    for (int i = 0; i <= 20 + 10 * s; ++i) {
      ser.x.push_back(0.1 * i);
      ser.y.push_back(std::sin(0.3 * i + s) * (s + 1));
    }
    p.series.push_back(ser);
  }
  return p;
}

TEST(LinePlot, ParsesBackWithOnePolylinePerSeriesInsideThePlotArea) {
  const LinePlot p = three_series();
  const auto xml = parse_xml(p.render().str());
  const auto svg = elements_named(xml, "svg");
  ASSERT_EQ(svg.size(), 1u);
  EXPECT_EQ(svg[0].attributes.at("width"), "800");
  std::vector<loong::plot::testing::XmlElement> polylines;
  for (const auto& e : elements_named(xml, "polyline"))
    if (e.attributes.count("class") && e.attributes.at("class") == "series") polylines.push_back(e);
  ASSERT_EQ(polylines.size(), 3u);
  // Plot area from the clip path.
  const auto clip = elements_named(xml, "rect");
  double left = 0, top = 0, w = 0, h = 0;
  for (const auto& r : clip)
    if (!r.ancestors.empty() && r.ancestors.back() == "clipPath") {
      left = std::stod(r.attributes.at("x"));
      top = std::stod(r.attributes.at("y"));
      w = std::stod(r.attributes.at("width"));
      h = std::stod(r.attributes.at("height"));
    }
  ASSERT_GT(w, 0);
  for (std::size_t s = 0; s < 3; ++s) {
    const auto pts = parse_points(polylines[s].attributes.at("points"));
    EXPECT_EQ(pts.size(), p.series[s].x.size());
    EXPECT_EQ(polylines[s].attributes.at("data-name"), p.series[s].name);  // escaped and back
    for (const auto& [x, y] : pts) {
      EXPECT_GE(x, left - 0.01);
      EXPECT_LE(x, left + w + 0.01);
      EXPECT_GE(y, top - 0.01);
      EXPECT_LE(y, top + h + 0.01);
    }
    // x is linear in data: equal time steps give equal pixel steps (2-decimal rounding).
    const double dx = pts[1].first - pts[0].first;
    for (std::size_t i = 1; i < pts.size(); ++i)
      EXPECT_NEAR(pts[i].first - pts[i - 1].first, dx, 0.011);
  }
  // Legend lists the three names; the title survived escaping.
  std::vector<std::string> legend, titles;
  for (const auto& t : elements_named(xml, "text")) {
    if (t.attributes.count("class") && t.attributes.at("class") == "legend")
      legend.push_back(t.text);
    if (t.attributes.count("class") && t.attributes.at("class") == "title")
      titles.push_back(t.text);
  }
  EXPECT_EQ(legend, (std::vector<std::string>{"series 0", "a<b", "series 2"}));
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_EQ(titles[0], p.title);
}

// The legend box is sized for the longest name: that name is drawn in full at every length the
// plot area fits (a rounding of the box's width had cut "trial 9 (goal)" to "trial 0 (g...").
TEST(LinePlot, LegendNamesThatFitAreDrawnInFull) {
  for (std::size_t n = 1; n <= 60; ++n) {
    LinePlot p = three_series();
    p.series[2].name = std::string(n, 'x');
    std::vector<std::string> legend;
    for (const auto& t : elements_named(parse_xml(p.render().str()), "text"))
      if (t.attributes.count("class") && t.attributes.at("class") == "legend")
        legend.push_back(t.text);
    ASSERT_EQ(legend.size(), 3u);
    EXPECT_EQ(legend[2], p.series[2].name) << n << " characters";
  }
}

TEST(LinePlot, TickLabelsAreEvenlySpacedNumbersCoveringTheData) {
  const auto xml = parse_xml(three_series().render().str());
  std::vector<std::pair<double, double>> xticks;  // (value, pixel x)
  for (const auto& t : elements_named(xml, "text"))
    if (t.attributes.count("class") && t.attributes.at("class") == "tick" &&
        t.attributes.at("text-anchor") == "middle")
      xticks.emplace_back(std::stod(t.text), std::stod(t.attributes.at("x")));
  ASSERT_GE(xticks.size(), 3u);
  EXPECT_LE(xticks.front().first, 0.0);
  EXPECT_GE(xticks.back().first, 4.0);  // longest series ends at t = 4
  const double dv = xticks[1].first - xticks[0].first, dp = xticks[1].second - xticks[0].second;
  for (std::size_t i = 1; i < xticks.size(); ++i) {
    EXPECT_NEAR(xticks[i].first - xticks[i - 1].first, dv, 1e-9);
    EXPECT_NEAR(xticks[i].second - xticks[i - 1].second, dp, 0.011);
  }
}

TEST(LinePlot, BadDataIsRejectedWithTheSeriesName) {
  LinePlot p = three_series();
  p.series[2].y[5] = std::numeric_limits<double>::quiet_NaN();
  try {
    p.render();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'series 2'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("index 5"), std::string::npos) << e.what();
  }
  p = three_series();
  p.series[0].y.pop_back();
  EXPECT_THROW(p.render(), std::invalid_argument);
  LinePlot empty;  // no data at all still gives a valid document
  EXPECT_NO_THROW(parse_xml(empty.render().str()));
}

TEST(TopViewPlot, ElementsCountsColoursAndEqualScale) {
  TopViewPlot p;
  p.title = "flight";
  p.colour_bar_label = "speed [m/s]";
  p.scatter = {{0, 0}, {10, 0}, {0, 10}, {3, 7}};
  p.polygons = {{{1, 1}, {4, 1}, {4, 3}, {1, 3}}, {{5, 5}, {8, 5}, {6, 9}}};
  ScalarPath path;
  for (int i = 0; i <= 50; ++i) {
    path.points.push_back({0.2 * i, 0.1 * i});
    path.values.push_back(0.2 * i);  // 0..10
  }
  p.paths.push_back(path);
  const auto xml = parse_xml(p.render().str());
  std::size_t circles = 0, path_lines = 0, polys = 0;
  std::vector<std::string> seg_colours;
  std::vector<std::pair<double, double>> scatter_px;
  // Walk groups by id: elements follow their <g> start in document order.
  std::string group;
  for (const auto& e : xml) {
    if (e.name == "g") {
      group = e.attributes.count("id") ? e.attributes.at("id") : "";
      continue;
    }
    if (group == "scatter" && e.name == "circle") {
      ++circles;
      scatter_px.emplace_back(std::stod(e.attributes.at("cx")), std::stod(e.attributes.at("cy")));
    }
    if (group == "paths" && e.name == "line") {
      ++path_lines;
      seg_colours.push_back(e.attributes.at("stroke"));
    }
    if (group == "corridors" && e.name == "polygon") {
      ++polys;
      EXPECT_GE(parse_points(e.attributes.at("points")).size(), 3u);
    }
  }
  EXPECT_EQ(circles, 4u);
  EXPECT_EQ(polys, 2u);
  ASSERT_EQ(path_lines, 50u);
  // Colours follow the scalar: first segment (mean value 0.1 of 0..10) and last (9.9).
  EXPECT_EQ(seg_colours.front(), viridis(0.01));
  EXPECT_EQ(seg_colours.back(), viridis(0.99));
  // Equal aspect: 10 m along x and 10 m along y have the same pixel length; y points up.
  const double lx = scatter_px[1].first - scatter_px[0].first;
  const double ly = scatter_px[0].second - scatter_px[2].second;
  EXPECT_GT(lx, 100.0);
  EXPECT_NEAR(lx, ly, 0.02);
  // Colour bar with its label.
  bool bar_label = false;
  for (const auto& t : elements_named(xml, "text")) bar_label |= t.text == "speed [m/s]";
  EXPECT_TRUE(bar_label);
}

// The group id of each element (elements follow their <g> start in document order).
std::vector<std::pair<std::string, loong::plot::testing::XmlElement>> by_group(
    const std::vector<loong::plot::testing::XmlElement>& xml) {
  std::vector<std::pair<std::string, loong::plot::testing::XmlElement>> out;
  std::string group;
  for (const auto& e : xml) {
    if (e.name == "g") {
      group = e.attributes.count("id") ? e.attributes.at("id") : "";
      continue;
    }
    out.emplace_back(group, e);
  }
  return out;
}

TEST(TopViewPlot, ViewBoxZoomsMarkersAndLegendStayInsideTheFrame) {
  TopViewPlot p;
  p.scatter = {{0, 0}, {1, 1}, {500, 500}};  // the last one is far outside the mission
  ScalarPath path{.points = {{0, 0}, {10, 10}}, .values = {1, 2}};
  p.paths.push_back(path);
  p.markers = {{{0, 0}, MarkerShape::circle, "#00ff00"}, {{10, 10}, MarkerShape::cross, "#000"}};
  p.legend = {
      {"start", MarkerShape::circle, "#00ff00"},
      {"a rather long legend entry for the end of a failed trial", MarkerShape::cross, "#000"}};
  p.view = Range2{-2, 12, -2, 12};
  const auto xml = parse_xml(p.render().str());
  std::size_t scatter = 0, marker_circles = 0, marker_lines = 0;
  double frame_left = 0, frame_right = 0, frame_top = 0, frame_bottom = 0;
  std::vector<XmlElementRect> legend_boxes;
  for (const auto& [group, e] : by_group(xml)) {
    if (group == "scatter" && e.name == "circle") ++scatter;
    if (group == "markers" && e.name == "circle") ++marker_circles;
    if (group == "markers" && e.name == "line") ++marker_lines;
    if (group == "axes" && e.name == "rect" && e.attributes.count("fill") &&
        e.attributes.at("fill") == "none") {
      frame_left = std::stod(e.attributes.at("x"));
      frame_top = std::stod(e.attributes.at("y"));
      frame_right = frame_left + std::stod(e.attributes.at("width"));
      frame_bottom = frame_top + std::stod(e.attributes.at("height"));
    }
    if (group == "legend" && e.name == "rect")
      legend_boxes.push_back({std::stod(e.attributes.at("x")), std::stod(e.attributes.at("y")),
                              std::stod(e.attributes.at("width")),
                              std::stod(e.attributes.at("height"))});
  }
  EXPECT_EQ(scatter, 2u);  // the point outside the view box is not drawn at all
  EXPECT_EQ(marker_circles, 1u);
  EXPECT_EQ(marker_lines, 2u);  // a cross
  ASSERT_EQ(legend_boxes.size(), 1u);
  const XmlElementRect& b = legend_boxes.front();
  EXPECT_GT(b.w, 6.0 * 50);  // sized to the long entry
  EXPECT_GE(b.x, frame_left);
  EXPECT_LE(b.x + b.w, frame_right);
  EXPECT_GE(b.y, frame_top);
  EXPECT_LE(b.y + b.h, frame_bottom);
  // The path runs corner to corner (bottom left to top right): the legend avoids both corners.
  const bool top_left =
      b.x < 0.5 * (frame_left + frame_right) && b.y < 0.5 * (frame_top + frame_bottom);
  const bool bottom_right =
      b.x > 0.5 * (frame_left + frame_right) && b.y > 0.5 * (frame_top + frame_bottom);
  EXPECT_TRUE(top_left || bottom_right);
  p.view = Range2{1, 1, 0, 1};
  EXPECT_THROW(p.render(), std::invalid_argument);
}

TEST(LinePlot, LegendFitsItsLongestNameInsideThePlotArea) {
  LinePlot p;
  p.series = {{.name = "short", .x = {0, 1}, .y = {0, 1}, .colour = ""},
              {.name = "point-mass bound (horizontal drag) with a long name",
               .x = {0, 1},
               .y = {1, 0},
               .colour = ""}};
  const auto xml = parse_xml(p.render().str());
  for (const auto& [group, e] : by_group(xml))
    if (group == "legend" && e.name == "rect") {
      const double x = std::stod(e.attributes.at("x")), w = std::stod(e.attributes.at("width"));
      EXPECT_GT(w, 6.0 * 50);  // about 6.8 px per character at 12 px
      EXPECT_GE(x, 70.0);      // the plot area's left edge
      EXPECT_LE(x + w, p.width - 30.0);
    }
}

TEST(BarChart, OneBarPerValueLegendAndBadInput) {
  BarChart c;
  c.title = "success";
  c.categories = {"Default (G=10)", "G=1", "w.o. passing SFC intersection"};
  c.series = {{.name = "ours", .values = {10, 6, std::nullopt}, .colour = "", .hatched = false},
              {.name = "paper", .values = {10, 6, 1}, .colour = "", .hatched = true}};
  const auto xml = parse_xml(c.render().str());
  std::size_t bars = 0, categories = 0;
  std::vector<double> heights;
  for (const auto& [group, e] : by_group(xml)) {
    if (group == "bars" && e.name == "rect") {
      ++bars;
      heights.push_back(std::stod(e.attributes.at("height")));
    }
    if (group == "categories" && e.name == "text") ++categories;
  }
  EXPECT_EQ(bars, 5u);  // the missing value draws no bar
  ASSERT_EQ(heights.size(), 5u);
  EXPECT_NEAR(heights[0] / heights[1], 10.0 / 6.0, 1e-3);  // bars scale with the values
  EXPECT_GE(categories, 3u);                               // long labels wrap onto more lines
  c.series[0].values.pop_back();
  EXPECT_THROW(c.render(), std::invalid_argument);
  c.series[0].values = {1, -1, 2};
  EXPECT_THROW(c.render(), std::invalid_argument);
}

TEST(TopViewPlot, BadInputIsRejected) {
  TopViewPlot p;
  p.polygons = {{{0, 0}, {1, 1}}};
  EXPECT_THROW(p.render(), std::invalid_argument);
  p.polygons.clear();
  p.paths = {ScalarPath{{{0, 0}, {1, 1}}, {1.0}}};
  EXPECT_THROW(p.render(), std::invalid_argument);
  p.paths = {ScalarPath{{{0, 0}, {1, 1}}, {1.0, std::numeric_limits<double>::infinity()}}};
  EXPECT_THROW(p.render(), std::invalid_argument);
  p.paths.clear();
  p.scatter = {{std::numeric_limits<double>::quiet_NaN(), 0}};
  EXPECT_THROW(p.render(), std::invalid_argument);
}

TEST(TopViewPlot, ObstaclePolygonsCorridorStyleAndMarkerLabels) {
  TopViewPlot p;
  p.obstacle_polygons = {{{0, 0}, {1, 0}, {1, 1}}};
  p.polygons = {{{2, 2}, {4, 2}, {4, 4}}, {{5, 5}, {6, 5}, {6, 6}}};
  p.polygon_style = "fill=\"none\" stroke=\"#123456\"";
  p.markers = {{{3, 3}, MarkerShape::cross, "#d62728", "7: obstacle"}};
  p.legend = {{"corridor", MarkerShape::outline, "#123456"},
              {"tree", MarkerShape::block, "#9a9a9a"},
              {"map point", MarkerShape::dot, "#9a9a9a"}};
  const auto xml = parse_xml(p.render().str());
  std::size_t obstacles = 0, corridors = 0, legend_rects = 0, legend_dots = 0;
  bool label = false;
  for (const auto& [group, e] : by_group(xml)) {
    if (group == "obstacles" && e.name == "polygon") ++obstacles;
    if (group == "corridors" && e.name == "polygon") {
      ++corridors;
      EXPECT_EQ(e.attributes.at("stroke"), "#123456");
      EXPECT_EQ(e.attributes.at("fill"), "none");
    }
    if (group == "markers" && e.name == "text") label |= e.text == "7: obstacle";
    if (group == "legend" && e.name == "rect") ++legend_rects;
    if (group == "legend" && e.name == "circle") ++legend_dots;
  }
  EXPECT_EQ(obstacles, 1u);
  EXPECT_EQ(corridors, 2u);
  EXPECT_TRUE(label);
  EXPECT_EQ(legend_rects, 3u);  // the box, the outline, the block
  EXPECT_EQ(legend_dots, 1u);
  p.obstacle_polygons = {{{0, 0}, {1, 0}}};
  EXPECT_THROW(p.render(), std::invalid_argument);
}

// The frame of a rendered top view in pixels (the axes group's unfilled rect).
XmlElementRect frame_of(const std::vector<loong::plot::testing::XmlElement>& xml) {
  for (const auto& [group, e] : by_group(xml))
    if (group == "axes" && e.name == "rect" && e.attributes.count("fill") &&
        e.attributes.at("fill") == "none")
      return {std::stod(e.attributes.at("x")), std::stod(e.attributes.at("y")),
              std::stod(e.attributes.at("width")), std::stod(e.attributes.at("height"))};
  return {0, 0, 0, 0};
}

TEST(TopViewPlot, ExactViewKeepsTheBoxAndLegendRoomUncoversATallMission) {
  // A narrow mission 124 m long: rounded out to whole ticks of 50 m its box would be -100..100.
  TopViewPlot p;
  ScalarPath path{.points = {{0, -50}, {0.5, 0}, {0, 50}}, .values = {1, 2, 3}};
  p.paths.push_back(path);
  p.markers = {{{0, -50}, MarkerShape::circle, "#0f0"}, {{0, 50}, MarkerShape::square, "#f00"}};
  p.legend = {{"a legend entry as wide as the whole narrow plot", MarkerShape::circle, "#0f0"},
              {"goal", MarkerShape::square, "#f00"}};
  p.view = Range2{-12, 12, -62, 62};
  p.fit_width = true;
  p.height = 1000;
  const auto scale_of = [](const TopViewPlot& q) {
    const auto xml = parse_xml(q.render().str());
    double y_goal = 0;
    for (const auto& [group, e] : by_group(xml))
      if (group == "markers" && e.name == "rect") y_goal = std::stod(e.attributes.at("y")) + 5;
    const XmlElementRect f = frame_of(xml);
    return std::pair<double, double>(f.h, y_goal - f.y);  // frame height, goal below its top
  };
  const auto rounded = scale_of(p);
  p.exact_view = true;
  const auto exact = scale_of(p);
  // 124 m fill the frame's height: the goal sits 12 m below the top (rounded out to whole
  // ticks and re-centred for the equal scale, the frame spans 160 m, the goal 30 m below its top).
  EXPECT_NEAR(exact.second / exact.first, 12.0 / 124.0, 1e-3);
  EXPECT_NEAR(rounded.second / rounded.first, 30.0 / 160.0, 1e-3);
  // With the legend on top of the goal, legend_room grows the view until it covers no marker.
  p.legend_room = true;
  const auto xml = parse_xml(p.render().str());
  double legend_bottom = 0, goal_top = 0;
  for (const auto& [group, e] : by_group(xml)) {
    if (group == "legend" && e.name == "rect" && legend_bottom == 0)
      legend_bottom = std::stod(e.attributes.at("y")) + std::stod(e.attributes.at("height"));
    if (group == "markers" && e.name == "rect") goal_top = std::stod(e.attributes.at("y"));
  }
  EXPECT_GT(goal_top, legend_bottom);
  const XmlElementRect f = frame_of(xml);
  EXPECT_LE(legend_bottom, f.y + f.h);
}

TEST(TopViewPlot, FitHeightLowersAWideView) {
  TopViewPlot p;
  p.paths.push_back(ScalarPath{.points = {{-40, 0}, {40, 1}}, .values = {1, 2}});
  p.view = Range2{-40, 40, -5, 5};
  p.fit_width = true;
  EXPECT_EQ(p.render().height(), 700);
  p.fit_height = true;
  EXPECT_EQ(p.render().height(), 420);  // 80 x 10 m would need 90 px: at least min_height
  p.view = Range2{-40, 40, -20, 20};
  EXPECT_NEAR(p.render().height(), (900 - 70 - 110) * 0.5 + 95, 1e-9);  // 455 px
  p.view = Range2{-10, 10, -20, 20};
  EXPECT_EQ(p.render().height(), 700);  // a tall box keeps the height (fit_width narrows it)
  EXPECT_LT(p.render().width(), 900);
}

TEST(SvgFile, SavedAtomicallyAndReadable) {
  const auto dir = std::filesystem::temp_directory_path() / "loong_test_plot";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "line.svg").string();
  three_series().save(path);
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(elements_named(parse_xml(ss.str()), "polyline").size(), 3u);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_NE(e.path().string().rfind(path + ".tmp", 0), 0u) << e.path();
  try {
    three_series().save("/nonexistent_dir_loong/x.svg");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_loong/x.svg"), std::string::npos);
  }
}

TEST(SvgDocument, RejectsNonFiniteCoordinatesAndBadSize) {
  SvgDocument d(100, 100);
  EXPECT_THROW(d.line({0, 0}, {std::numeric_limits<double>::quiet_NaN(), 1}, ""),
               std::invalid_argument);
  EXPECT_THROW(d.polyline({{0, 0}, {1, std::numeric_limits<double>::infinity()}}, ""),
               std::invalid_argument);
  EXPECT_THROW(SvgDocument(0, 10), std::invalid_argument);
  d.begin_group("");
  EXPECT_THROW((void)d.str(), std::logic_error);
  EXPECT_EQ(SvgDocument::number(-0.001), "0");
  EXPECT_EQ(SvgDocument::number(12.5), "12.5");
}

}  // namespace
