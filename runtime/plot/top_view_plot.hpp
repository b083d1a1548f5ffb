// Top view (x-y plane, equal scale) for flight reports: obstacle points as a scatter, the flown
// path as a polyline coloured by a scalar (speed) with a colour bar, and corridor slices as
// translucent polygons.
#pragma once

#include <string>
#include <vector>

#include "plot/svg.hpp"

namespace loong::plot {

struct ScalarPath {
  std::vector<Point2> points;
  std::vector<double> values;  // one per point, e.g. speed
};

struct TopViewPlot {
  std::string title, x_label = "x [m]", y_label = "y [m]", colour_bar_label;
  std::vector<Point2> scatter;  // obstacles, drawn as small grey dots
  double scatter_radius_px = 1.0;
  std::vector<std::vector<Point2>> polygons;  // corridor slices (at least 3 vertices each)
  std::vector<ScalarPath> paths;
  double width = 900, height = 700;

  // The data range covers every element; the colour bar spans the min..max of all path values.
  // Throws std::invalid_argument naming the element with a non-finite value, a polygon with
  // fewer than 3 vertices or a path whose values do not match its points.
  SvgDocument render() const;
  void save(const std::string& path) const { render().save(path); }
};

}  // namespace loong::plot
