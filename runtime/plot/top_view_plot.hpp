// Top view (x-y plane, equal scale) for flight reports: obstacle points as a scatter, the flown
// path as a polyline coloured by a scalar (speed) with a colour bar, and corridor slices as
// translucent polygons.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/svg.hpp"

namespace loong::plot {

struct ScalarPath {
  std::vector<Point2> points;
  std::vector<double> values;  // one per point, e.g. speed
};

// A point symbol: start, goal, the end of a failed trial.
// In legends also: outline (a corridor's unfilled square in the colour), dot (a small filled
// dot without a rim, an obstacle sample), block (a filled grey square with a rim, an obstacle).
enum class MarkerShape { circle, square, cross, outline, dot, block };
struct Marker {
  Point2 at;
  MarkerShape shape = MarkerShape::circle;
  std::string colour = "#000000";
  std::string label;  // optional text beside the marker (e.g. a failed trial's number)
};
struct LegendEntry {
  std::string label;
  MarkerShape shape = MarkerShape::circle;
  std::string colour = "#000000";
};

struct TopViewPlot {
  std::string title, x_label = "x [m]", y_label = "y [m]", colour_bar_label;
  std::vector<Point2> scatter;  // obstacles, drawn as small grey dots
  double scatter_radius_px = 1.0;
  std::vector<std::vector<Point2>> polygons;  // corridor slices (at least 3 vertices each)
  // SVG attributes of every polygon (default: translucent blue fill and outline).
  std::string polygon_style =
      "fill=\"#4e79a7\" fill-opacity=\"0.15\" stroke=\"#4e79a7\" stroke-width=\"0.8\"";
  // Obstacles as filled grey polygons (e.g. tree trunks), drawn under the corridors; with `view`
  // those with no vertex inside the axes are not written.
  std::vector<std::vector<Point2>> obstacle_polygons;
  std::vector<ScalarPath> paths;
  std::vector<Marker> markers;
  // Drawn in a box inside the plot area, in the corner with the fewest drawn points under it.
  std::vector<LegendEntry> legend;
  // The region shown (zoom to the mission); empty: every element's range. Elements outside are
  // clipped, scatter points outside are not drawn at all (smaller files).
  std::optional<Range2> view;
  // With `view`: the document is narrowed (down to min_width) so a tall view box fills the
  // height instead of leaving empty space beside it (equal scale on both axes either way).
  bool fit_width = false;
  // With `view`: the axes span the view box itself (widened only for the equal scale), not the
  // box rounded out to whole ticks, which can add half a picture of empty margin.
  bool exact_view = false;
  // With `view`: when the legend's best corner would still cover a marker or a path, the view
  // grows upward by the legend's height so that it covers none (a narrow, tall mission).
  bool legend_room = false;
  double min_width = 560;
  // With `view`: the document is lowered (down to min_height) so a wide view box fills the width
  // without empty bands above and below it.
  bool fit_height = false;
  double min_height = 420;
  double width = 900, height = 700;

  // The data range covers every element (or is `view`); the colour bar spans the min..max of all
  // path values.
  // Throws std::invalid_argument naming the element with a non-finite value, a polygon with
  // fewer than 3 vertices or a path whose values do not match its points.
  SvgDocument render() const;
  void save(const std::string& path) const { render().save(path); }
};

}  // namespace loong::plot
