// Grouped bar chart: one group of bars per category (a campaign row), one bar per series (ours,
// the paper's), a legend inside the plot area and category labels wrapped under the axis.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plot/svg.hpp"

namespace loong::plot {

struct BarSeries {
  std::string name;
  std::vector<std::optional<double>> values;  // one per category; empty: no bar
  std::string colour;                         // empty: palette
  bool hatched = false;                       // drawn lighter with a dark outline (references)
};

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  double width = 900, height = 480;
  bool value_labels = true;  // the value above each bar

  // Throws std::invalid_argument naming the series whose value count differs from the
  // categories or that holds a non-finite or negative value.
  SvgDocument render() const;
  void save(const std::string& path) const { render().save(path); }
};

}  // namespace loong::plot
