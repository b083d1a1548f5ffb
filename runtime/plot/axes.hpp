// A rectangular data-to-pixel mapping with drawn axes: frame, grid, nice ticks, tick labels,
// axis labels and title. Shared by the line plot and the top-view plot.
#pragma once

#include <string>

#include "plot/svg.hpp"
#include "plot/ticks.hpp"

namespace loong::plot {

struct Range2 {
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;
};

class Axes {
 public:
  // The plot area is the document minus margins (left, right, top, bottom pixels). With
  // `equal_aspect` the data ranges are widened so one metre is the same length on both axes.
  // `exact_range`: the axes start from the data range itself, not from it rounded out to whole
  // ticks (a zoom box stays the box; equal_aspect may still widen one axis).
  Axes(const SvgDocument& doc, Range2 data, bool equal_aspect, double margin_left = 70,
       double margin_right = 30, double margin_top = 40, double margin_bottom = 55,
       bool exact_range = false);

  Point2 to_pixel(double x, double y) const;
  const Ticks& x_ticks() const { return xt_; }
  const Ticks& y_ticks() const { return yt_; }
  double left() const { return left_; }
  double right() const { return right_; }
  double top() const { return top_; }
  double bottom() const { return bottom_; }

  // Draws grid, frame, ticks with labels, axis labels and the title; adds a clip path with the
  // id "plot-area" so data can be drawn inside a group with clip-path="url(#plot-area)".
  // `clip_id` names the clip path (several axes in one document need distinct ids).
  void draw(SvgDocument& doc, const std::string& title, const std::string& x_label,
            const std::string& y_label, const std::string& clip_id = "plot-area") const;

 private:
  Ticks xt_, yt_;
  double left_, right_, top_, bottom_;
};

}  // namespace loong::plot
