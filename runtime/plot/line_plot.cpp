#include "plot/line_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot/axes.hpp"

namespace loong::plot {

const std::string& palette_colour(std::size_t i) {
  static const std::array<std::string, 10> kPalette = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2",
                                                       "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
                                                       "#9c755f", "#bab0ac"};
  return kPalette[i % kPalette.size()];
}

SvgDocument LinePlot::render() const {
  Range2 r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Series& s : series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("LinePlot: series '" + s.name + "' has " +
                                  std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        throw std::invalid_argument("LinePlot: series '" + s.name +
                                    "' has a non-finite value at index " + std::to_string(i));
      r.x_lo = std::min(r.x_lo, s.x[i]);
      r.x_hi = std::max(r.x_hi, s.x[i]);
      r.y_lo = std::min(r.y_lo, s.y[i]);
      r.y_hi = std::max(r.y_hi, s.y[i]);
    }
  }
  if (!(r.x_lo <= r.x_hi)) r = Range2{};  // no data: unit axes
  SvgDocument doc(width, height);
  const Axes axes(doc, r, false);
  axes.draw(doc, title, x_label, y_label);
  doc.begin_group("id=\"series\" clip-path=\"url(#plot-area)\" fill=\"none\" stroke-width=\"1.5\"");
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    if (s.x.empty()) continue;
    std::vector<Point2> px;
    px.reserve(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) px.push_back(axes.to_pixel(s.x[i], s.y[i]));
    const std::string& c = s.colour.empty() ? palette_colour(k) : s.colour;
    doc.polyline(px, "stroke=\"" + SvgDocument::escape(c) + "\" class=\"series\" data-name=\"" +
                         SvgDocument::escape(s.name) + "\"");
  }
  doc.end_group();
  // Legend: top right inside the plot area, one row per series.
  doc.begin_group("id=\"legend\"");
  // The box fits the longest name (about 6.8 px per character at 12 px) and stays inside the
  // plot area: names longer than the area allows are cut with an ellipsis.
  const double row = 18.0, char_w = 6.8;
  const double max_w = std::max(60.0, axes.right() - axes.left() - 16.0);
  std::size_t longest = 0;
  for (const Series& s : series) longest = std::max(longest, s.name.size());
  const double box_w = std::min(max_w, 44.0 + char_w * static_cast<double>(longest));
  // (+1e-9: a box sized for the longest name gives back exactly its length, not one less.)
  const std::size_t max_chars = static_cast<std::size_t>((box_w - 44.0) / char_w + 1e-9);
  const double x0 = axes.right() - box_w - 8.0, y0 = axes.top() + 8.0;
  doc.rect({x0, y0}, box_w, row * static_cast<double>(series.size()) + 6.0,
           "fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#999\"");
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double y = y0 + 3.0 + row * (static_cast<double>(k) + 0.5);
    const std::string& c = series[k].colour.empty() ? palette_colour(k) : series[k].colour;
    doc.line({x0 + 6, y}, {x0 + 30, y},
             "stroke=\"" + SvgDocument::escape(c) + "\" stroke-width=\"2\"");
    std::string name = series[k].name;
    if (name.size() > max_chars && max_chars > 3) name = name.substr(0, max_chars - 3) + "...";
    doc.text({x0 + 36, y + 4}, name, "font-size=\"12\" class=\"legend\"");
  }
  doc.end_group();
  return doc;
}

}  // namespace loong::plot
