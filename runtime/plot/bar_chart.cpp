#include "plot/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/axes.hpp"
#include "plot/line_plot.hpp"

namespace loong::plot {
namespace {

// `text` cut into lines of at most `width` characters at blanks (a longer word stays whole).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line, word;
  const auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (const char c : text) {
    if (c == ' ')
      flush_word();
    else
      word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

SvgDocument BarChart::render() const {
  double hi = 0.0;
  for (const BarSeries& s : series) {
    if (s.values.size() != categories.size())
      throw std::invalid_argument("BarChart: series '" + s.name + "' has " +
                                  std::to_string(s.values.size()) + " values for " +
                                  std::to_string(categories.size()) + " categories");
    for (const auto& v : s.values) {
      if (!v) continue;
      if (!std::isfinite(*v) || *v < 0.0)
        throw std::invalid_argument("BarChart: series '" + s.name +
                                    "' has a non-finite or negative value");
      hi = std::max(hi, *v);
    }
  }
  const std::size_t n = std::max<std::size_t>(1, categories.size());
  SvgDocument doc(width, height);
  // Headroom above the tallest bar for the legend inside the frame.
  const double legend_rows = static_cast<double>(series.size());
  const Axes axes(doc, Range2{0.0, static_cast<double>(n), 0.0, hi > 0.0 ? hi * 1.35 : 1.0}, false,
                  70, 20, 40, 80);
  // The x ticks of Axes mean nothing here: draw frame, y grid and labels by hand via a plot with
  // no x ticks (Axes::draw draws both; the category labels go over the empty x axis).
  doc.begin_group("id=\"axes\"");
  doc.clip_rect("plot-area", {axes.left(), axes.top()}, axes.right() - axes.left(),
                axes.bottom() - axes.top());
  for (double v : axes.y_ticks().values) {
    const Point2 a = axes.to_pixel(0.0, v);
    doc.line(a, {axes.right(), a.y}, "stroke=\"#e0e0e0\" stroke-width=\"1\"");
    doc.line({a.x - 5, a.y}, a, "stroke=\"#000\" stroke-width=\"1\"");
    doc.text({a.x - 8, a.y + 4}, tick_label(v, axes.y_ticks().step),
             "font-size=\"11\" text-anchor=\"end\" class=\"tick\"");
  }
  doc.rect({axes.left(), axes.top()}, axes.right() - axes.left(), axes.bottom() - axes.top(),
           "fill=\"none\" stroke=\"#000\" stroke-width=\"1\"");
  const Point2 yl{axes.left() - 52, 0.5 * (axes.top() + axes.bottom())};
  doc.text(yl, y_label,
           "font-size=\"13\" text-anchor=\"middle\" class=\"ylabel\" transform=\"rotate(-90 " +
               SvgDocument::number(yl.x) + " " + SvgDocument::number(yl.y) + ")\"");
  doc.text({0.5 * (axes.left() + axes.right()), axes.top() - 14}, title,
           "font-size=\"15\" text-anchor=\"middle\" class=\"title\"");
  doc.end_group();

  const double group_px = (axes.right() - axes.left()) / static_cast<double>(n);
  const std::size_t chars = static_cast<std::size_t>(std::max(6.0, group_px / 6.6));
  doc.begin_group("id=\"categories\"");
  for (std::size_t c = 0; c < categories.size(); ++c) {
    const double x = axes.left() + group_px * (static_cast<double>(c) + 0.5);
    const std::vector<std::string> lines = wrap(categories[c], chars);
    for (std::size_t l = 0; l < lines.size() && l < 4; ++l)
      doc.text({x, axes.bottom() + 16.0 + 14.0 * static_cast<double>(l)}, lines[l],
               "font-size=\"11\" text-anchor=\"middle\" class=\"category\"");
  }
  doc.end_group();

  const double bar_px = 0.8 * group_px / std::max(1.0, legend_rows);
  doc.begin_group("id=\"bars\" clip-path=\"url(#plot-area)\"");
  for (std::size_t k = 0; k < series.size(); ++k) {
    const BarSeries& s = series[k];
    const std::string colour = SvgDocument::escape(s.colour.empty() ? palette_colour(k) : s.colour);
    for (std::size_t c = 0; c < categories.size(); ++c) {
      if (!s.values[c]) continue;
      const double x =
          axes.left() + group_px * (static_cast<double>(c) + 0.1) + bar_px * static_cast<double>(k);
      const Point2 top = axes.to_pixel(0.0, *s.values[c]);
      const double h = axes.bottom() - top.y;
      doc.rect({x, top.y}, bar_px * 0.92, h,
               s.hatched ? "fill=\"" + colour + "\" fill-opacity=\"0.35\" stroke=\"" + colour +
                               "\" stroke-width=\"1.5\" class=\"bar\""
                         : "fill=\"" + colour + "\" class=\"bar\"");
      if (value_labels)
        doc.text({x + 0.46 * bar_px, top.y - 4.0},
                 tick_label(*s.values[c], *s.values[c] >= 10.0 ? 1.0 : 0.1),
                 "font-size=\"10\" text-anchor=\"middle\" class=\"value\"");
    }
  }
  doc.end_group();

  // Legend: top right inside the frame (the headroom above the bars keeps it clear).
  std::size_t longest = 0;
  for (const BarSeries& s : series) longest = std::max(longest, s.name.size());
  const double row = 18.0, box_w = 40.0 + 6.8 * static_cast<double>(longest);
  const double x0 = axes.right() - box_w - 8.0, y0 = axes.top() + 8.0;
  doc.begin_group("id=\"legend\"");
  doc.rect({x0, y0}, box_w, row * legend_rows + 6.0,
           "fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#999\"");
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double y = y0 + 3.0 + row * (static_cast<double>(k) + 0.5);
    const std::string colour =
        SvgDocument::escape(series[k].colour.empty() ? palette_colour(k) : series[k].colour);
    doc.rect({x0 + 6, y - 6}, 22, 12,
             series[k].hatched ? "fill=\"" + colour + "\" fill-opacity=\"0.35\" stroke=\"" +
                                     colour + "\" stroke-width=\"1.5\""
                               : "fill=\"" + colour + "\"");
    doc.text({x0 + 34, y + 4}, series[k].name, "font-size=\"12\" class=\"legend\"");
  }
  doc.end_group();
  return doc;
}

}  // namespace loong::plot
