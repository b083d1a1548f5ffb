// Time-series line plot: several named series sharing axes, with ticks, labels and a legend.
#pragma once

#include <string>
#include <vector>

#include "plot/svg.hpp"

namespace loong::plot {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string colour;  // "#rrggbb"; empty picks from the default palette
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  double width = 800, height = 450;

  // Throws std::invalid_argument naming the series when x and y differ in length or hold a
  // non-finite value. Series with fewer than one point are listed in the legend only.
  SvgDocument render() const;
  void save(const std::string& path) const { render().save(path); }
};

// Qualitative palette (Tableau 10 colours), cycled.
const std::string& palette_colour(std::size_t i);

}  // namespace loong::plot
