#include "plot/axes.hpp"

#include <algorithm>

namespace loong::plot {

Axes::Axes(const SvgDocument& doc, Range2 d, bool equal_aspect, double ml, double mr, double mt,
           double mb, bool exact_range)
    : left_(ml), right_(doc.width() - mr), top_(mt), bottom_(doc.height() - mb) {
  if (right_ - left_ < 10.0 || bottom_ - top_ < 10.0) {
    left_ = 0.0;
    right_ = doc.width();
    top_ = 0.0;
    bottom_ = doc.height();
  }
  xt_ = nice_ticks(d.x_lo, d.x_hi);
  yt_ = nice_ticks(d.y_lo, d.y_hi);
  auto inside = [](Ticks& t) {
    std::erase_if(t.values, [&](double v) { return v < t.lo - 1e-9 || v > t.hi + 1e-9; });
  };
  if (exact_range && d.x_lo < d.x_hi && d.y_lo < d.y_hi) {
    xt_.lo = d.x_lo, xt_.hi = d.x_hi;
    yt_.lo = d.y_lo, yt_.hi = d.y_hi;
    inside(xt_);
    inside(yt_);
  }
  if (equal_aspect) {
    // Widen the axis with fewer metres per pixel around its centre, then re-tick it; the tick
    // range may only grow, so the scales stay equal to within one tick rounding.
    const double sx = (xt_.hi - xt_.lo) / (right_ - left_);
    const double sy = (yt_.hi - yt_.lo) / (bottom_ - top_);
    const double s = std::max(sx, sy);
    const double cx = 0.5 * (xt_.lo + xt_.hi), cy = 0.5 * (yt_.lo + yt_.hi);
    const double hx = 0.5 * s * (right_ - left_), hy = 0.5 * s * (bottom_ - top_);
    xt_ = nice_ticks(cx - hx, cx + hx);
    yt_ = nice_ticks(cy - hy, cy + hy);
    xt_.lo = cx - hx, xt_.hi = cx + hx;
    yt_.lo = cy - hy, yt_.hi = cy + hy;
    inside(xt_);
    inside(yt_);
  }
}

Point2 Axes::to_pixel(double x, double y) const {
  return {left_ + (x - xt_.lo) / (xt_.hi - xt_.lo) * (right_ - left_),
          bottom_ - (y - yt_.lo) / (yt_.hi - yt_.lo) * (bottom_ - top_)};
}

void Axes::draw(SvgDocument& doc, const std::string& title, const std::string& x_label,
                const std::string& y_label, const std::string& clip_id) const {
  doc.begin_group(clip_id == "plot-area" ? std::string("id=\"axes\"")
                                         : "id=\"axes-" + clip_id + "\"");
  doc.clip_rect(clip_id, {left_, top_}, right_ - left_, bottom_ - top_);
  for (double v : xt_.values) {
    const Point2 a = to_pixel(v, yt_.lo), b = to_pixel(v, yt_.hi);
    doc.line(a, b, "stroke=\"#e0e0e0\" stroke-width=\"1\"");
    doc.line(a, {a.x, a.y + 5}, "stroke=\"#000\" stroke-width=\"1\"");
    doc.text({a.x, a.y + 18}, tick_label(v, xt_.step),
             "font-size=\"11\" text-anchor=\"middle\" class=\"tick\"");
  }
  for (double v : yt_.values) {
    const Point2 a = to_pixel(xt_.lo, v), b = to_pixel(xt_.hi, v);
    doc.line(a, b, "stroke=\"#e0e0e0\" stroke-width=\"1\"");
    doc.line({a.x - 5, a.y}, a, "stroke=\"#000\" stroke-width=\"1\"");
    doc.text({a.x - 8, a.y + 4}, tick_label(v, yt_.step),
             "font-size=\"11\" text-anchor=\"end\" class=\"tick\"");
  }
  doc.rect({left_, top_}, right_ - left_, bottom_ - top_,
           "fill=\"none\" stroke=\"#000\" stroke-width=\"1\"");
  doc.text({0.5 * (left_ + right_), bottom_ + 40}, x_label,
           "font-size=\"13\" text-anchor=\"middle\" class=\"xlabel\"");
  const Point2 yl{left_ - 52, 0.5 * (top_ + bottom_)};
  doc.text(yl, y_label,
           "font-size=\"13\" text-anchor=\"middle\" class=\"ylabel\" transform=\"rotate(-90 " +
               SvgDocument::number(yl.x) + " " + SvgDocument::number(yl.y) + ")\"");
  doc.text({0.5 * (left_ + right_), top_ - 14}, title,
           "font-size=\"15\" text-anchor=\"middle\" class=\"title\"");
  doc.end_group();
}

}  // namespace loong::plot
