#include "plot/top_view_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot/axes.hpp"
#include "plot/colormap.hpp"
#include "plot/ticks.hpp"

namespace loong::plot {
namespace {

void require_finite(Point2 p, const std::string& what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw std::invalid_argument("TopViewPlot: " + what + " has a non-finite coordinate");
}

void draw_marker(SvgDocument& doc, Point2 p, MarkerShape shape, const std::string& colour) {
  const std::string c = SvgDocument::escape(colour);
  switch (shape) {
    case MarkerShape::circle:
      doc.circle(p, 5.0, "fill=\"" + c + "\" stroke=\"#000\" stroke-width=\"1\"");
      break;
    case MarkerShape::square:
      doc.rect({p.x - 5.0, p.y - 5.0}, 10.0, 10.0,
               "fill=\"" + c + "\" stroke=\"#000\" stroke-width=\"1\"");
      break;
    case MarkerShape::outline:
      doc.rect({p.x - 6.0, p.y - 5.0}, 12.0, 10.0,
               "fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.2\"");
      break;
    case MarkerShape::dot:
      doc.circle(p, 2.5, "fill=\"" + c + "\"");
      break;
    case MarkerShape::block:
      doc.rect({p.x - 5.0, p.y - 5.0}, 10.0, 10.0,
               "fill=\"" + c + "\" stroke=\"#555\" stroke-width=\"0.8\"");
      break;
    case MarkerShape::cross:
      doc.line({p.x - 5.0, p.y - 5.0}, {p.x + 5.0, p.y + 5.0},
               "stroke=\"" + c + "\" stroke-width=\"2.5\"");
      doc.line({p.x - 5.0, p.y + 5.0}, {p.x + 5.0, p.y - 5.0},
               "stroke=\"" + c + "\" stroke-width=\"2.5\"");
      break;
  }
}

struct LegendPlace {
  Point2 corner;
  long count = 0;  // what its box covers: 200 per marker, 20 per path point, 1 per scatter point
};

// The corner of the plot area whose legend-sized box covers the fewest drawn points.
LegendPlace legend_place(const TopViewPlot& p, const Axes& axes, double box_w, double box_h,
                         double pad) {
  const std::array<Point2, 4> corners = {
      Point2{axes.left() + pad, axes.top() + pad},
      Point2{axes.right() - pad - box_w, axes.top() + pad},
      Point2{axes.left() + pad, axes.bottom() - pad - box_h},
      Point2{axes.right() - pad - box_w, axes.bottom() - pad - box_h}};
  LegendPlace best{corners[0], -1};
  for (const Point2& c : corners) {
    long count = 0;
    const auto under = [&](Point2 d) {
      const Point2 q = axes.to_pixel(d.x, d.y);
      return q.x >= c.x && q.x <= c.x + box_w && q.y >= c.y && q.y <= c.y + box_h;
    };
    for (const auto& path : p.paths)
      for (Point2 q : path.points) count += under(q) ? 20 : 0;           // paths matter most
    for (const Marker& mk : p.markers) count += under(mk.at) ? 200 : 0;  // never hide one
    for (Point2 q : p.scatter) count += under(q) ? 1 : 0;
    if (best.count < 0 || count < best.count) best = {c, count};
  }
  return best;
}

}  // namespace

SvgDocument TopViewPlot::render() const {
  const double inf = std::numeric_limits<double>::infinity();
  Range2 r{inf, -inf, inf, -inf};
  auto extend = [&r](Point2 p) {
    r.x_lo = std::min(r.x_lo, p.x), r.x_hi = std::max(r.x_hi, p.x);
    r.y_lo = std::min(r.y_lo, p.y), r.y_hi = std::max(r.y_hi, p.y);
  };
  for (std::size_t i = 0; i < scatter.size(); ++i) {
    require_finite(scatter[i], "scatter point " + std::to_string(i));
    extend(scatter[i]);
  }
  for (std::size_t k = 0; k < obstacle_polygons.size(); ++k) {
    if (obstacle_polygons[k].size() < 3)
      throw std::invalid_argument("TopViewPlot: obstacle polygon " + std::to_string(k) +
                                  " has fewer than 3 vertices");
    for (Point2 p : obstacle_polygons[k]) {
      require_finite(p, "obstacle polygon " + std::to_string(k));
      extend(p);
    }
  }
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    if (polygons[k].size() < 3)
      throw std::invalid_argument("TopViewPlot: polygon " + std::to_string(k) +
                                  " has fewer than 3 vertices");
    for (Point2 p : polygons[k]) {
      require_finite(p, "polygon " + std::to_string(k));
      extend(p);
    }
  }
  double v_lo = inf, v_hi = -inf;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (paths[k].points.size() != paths[k].values.size())
      throw std::invalid_argument("TopViewPlot: path " + std::to_string(k) + " has " +
                                  std::to_string(paths[k].points.size()) + " points but " +
                                  std::to_string(paths[k].values.size()) + " values");
    for (std::size_t i = 0; i < paths[k].points.size(); ++i) {
      require_finite(paths[k].points[i], "path " + std::to_string(k));
      if (!std::isfinite(paths[k].values[i]))
        throw std::invalid_argument("TopViewPlot: path " + std::to_string(k) +
                                    " has a non-finite value at index " + std::to_string(i));
      extend(paths[k].points[i]);
      v_lo = std::min(v_lo, paths[k].values[i]);
      v_hi = std::max(v_hi, paths[k].values[i]);
    }
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {
    require_finite(markers[i].at, "marker " + std::to_string(i));
    extend(markers[i].at);
  }
  if (view) {
    if (!std::isfinite(view->x_lo) || !std::isfinite(view->x_hi) || !std::isfinite(view->y_lo) ||
        !std::isfinite(view->y_hi) || !(view->x_lo < view->x_hi) || !(view->y_lo < view->y_hi))
      throw std::invalid_argument("TopViewPlot: the view box must be finite and non-empty");
    r = *view;
  }
  if (!(r.x_lo <= r.x_hi)) r = Range2{};
  const bool has_bar = v_lo <= v_hi;
  const double margin_right = has_bar ? 110 : 30;
  // The document's size for a view box: narrowed for a tall box (fit_width), lowered for a wide
  // one (fit_height), so the equal scale leaves little empty space beside or above the data.
  const auto doc_size_for = [&](const Range2& range) {
    Point2 size{width, height};
    const double dx = range.x_hi - range.x_lo, dy = range.y_hi - range.y_lo;
    if (view && fit_width)
      size.x = std::clamp((height - 40 - 55) * dx / dy + 70 + margin_right,
                          std::min(min_width, width), width);
    if (view && fit_height)
      size.y = std::clamp((size.x - 70 - margin_right) * dy / dx + 40 + 55,
                          std::min(min_height, height), height);
    return size;
  };
  const bool exact = view.has_value() && exact_view;
  std::size_t longest = 0;
  for (const LegendEntry& e : legend) longest = std::max(longest, e.label.size());
  const double row = 18.0, box_w = 34.0 + 6.8 * static_cast<double>(longest),
               box_h = row * static_cast<double>(legend.size()) + 8.0, pad = 8.0;
  if (view && legend_room && !legend.empty()) {
    // Grow the view upward by the legend's height while its best corner still covers a marker
    // or a path point (twice at most: the equal scale may shrink as the view grows).
    for (int attempt = 0; attempt < 3; ++attempt) {
      const Point2 size = doc_size_for(r);
      const SvgDocument probe(size.x, size.y);
      const Axes a(probe, r, true, 70, margin_right, 40, 55, exact);
      if (legend_place(*this, a, box_w, box_h, pad).count < 20 || attempt == 2) break;
      r.y_hi += (box_h + 2.0 * pad) * (a.y_ticks().hi - a.y_ticks().lo) / (a.bottom() - a.top());
    }
  }
  const Point2 size = doc_size_for(r);
  SvgDocument doc(size.x, size.y);
  const Axes axes(doc, r, true, 70, margin_right, 40, 55, exact);
  axes.draw(doc, title, x_label, y_label);

  const auto pixels = [&](const std::vector<Point2>& poly) {
    std::vector<Point2> px;
    for (Point2 p : poly) px.push_back(axes.to_pixel(p.x, p.y));
    return px;
  };
  if (!obstacle_polygons.empty()) {
    doc.begin_group(
        "id=\"obstacles\" clip-path=\"url(#plot-area)\" fill=\"#9a9a9a\" stroke=\"#666\" "
        "stroke-width=\"0.6\"");
    for (const auto& poly : obstacle_polygons) {
      // With a view, like the scatter: a polygon wholly outside the axes is not written.
      bool outside = view.has_value();
      for (Point2 p : poly)
        outside = outside && !(p.x >= axes.x_ticks().lo && p.x <= axes.x_ticks().hi &&
                               p.y >= axes.y_ticks().lo && p.y <= axes.y_ticks().hi);
      if (!outside) doc.polygon(pixels(poly), "");
    }
    doc.end_group();
  }
  doc.begin_group("id=\"corridors\" clip-path=\"url(#plot-area)\"");
  for (const auto& poly : polygons) doc.polygon(pixels(poly), polygon_style);
  doc.end_group();

  doc.begin_group("id=\"scatter\" clip-path=\"url(#plot-area)\" fill=\"#555555\"");
  const double sx0 = axes.x_ticks().lo, sx1 = axes.x_ticks().hi;
  const double sy0 = axes.y_ticks().lo, sy1 = axes.y_ticks().hi;
  for (Point2 p : scatter)
    if (!view || (p.x >= sx0 && p.x <= sx1 && p.y >= sy0 && p.y <= sy1))
      doc.circle(axes.to_pixel(p.x, p.y), scatter_radius_px, "");
  doc.end_group();

  // A path is drawn as one short line per segment so each can carry its own colour (SVG has no
  // per-vertex colour); the segment takes the mean of its end values.
  const Ticks vt = has_bar ? nice_ticks(v_lo, v_hi, 5) : Ticks{};
  auto unit = [&](double v) { return (v - vt.lo) / (vt.hi - vt.lo); };
  doc.begin_group(
      "id=\"paths\" clip-path=\"url(#plot-area)\" stroke-width=\"2.5\" stroke-linecap=\"round\"");
  for (const auto& path : paths) {
    for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
      const double v = 0.5 * (path.values[i] + path.values[i + 1]);
      doc.line(axes.to_pixel(path.points[i].x, path.points[i].y),
               axes.to_pixel(path.points[i + 1].x, path.points[i + 1].y),
               "stroke=\"" + viridis(unit(v)) + "\"");
    }
  }
  doc.end_group();

  doc.begin_group("id=\"markers\" clip-path=\"url(#plot-area)\"");
  // Labels beside their marker: the first of eight places (right above, right below, left
  // above, left below, then further out) whose box overlaps no label placed before.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  for (const Marker& m : markers)
    if (!m.label.empty()) {  // a label never covers a labelled marker (a failure's cross)
      const Point2 q = axes.to_pixel(m.at.x, m.at.y);
      placed.push_back({q.x - 5, q.y - 5, q.x + 5, q.y + 5});
    }
  for (const Marker& m : markers) {
    const Point2 q = axes.to_pixel(m.at.x, m.at.y);
    draw_marker(doc, q, m.shape, m.colour);
    if (m.label.empty()) continue;
    const double w = 6.2 * static_cast<double>(m.label.size()), h = 12.0;
    const std::array<Point2, 8> at = {Point2{q.x + 7, q.y - 6},      Point2{q.x + 7, q.y + 15},
                                      Point2{q.x - 7 - w, q.y - 6},  Point2{q.x - 7 - w, q.y + 15},
                                      Point2{q.x + 7, q.y - 20},     Point2{q.x + 7, q.y + 29},
                                      Point2{q.x - 7 - w, q.y - 20}, Point2{q.x - 7 - w, q.y + 29}};
    Point2 best = at[0];
    for (Point2 a : at) {
      const Box b{a.x, a.y - h + 2, a.x + w, a.y + 2};
      bool clear = true;
      for (const Box& o : placed)
        clear = clear && (b.x1 < o.x0 || b.x0 > o.x1 || b.y1 < o.y0 || b.y0 > o.y1);
      if (clear) {
        best = a;
        break;
      }
    }
    placed.push_back({best.x, best.y - h + 2, best.x + w, best.y + 2});
    doc.text(best, m.label,
             "font-size=\"11\" class=\"marker-label\" stroke=\"#fff\" stroke-width=\"3\" "
             "paint-order=\"stroke\"");
  }
  doc.end_group();

  if (!legend.empty()) {
    const Point2 o = legend_place(*this, axes, box_w, box_h, pad).corner;
    doc.begin_group("id=\"legend\"");
    doc.rect(o, box_w, box_h, "fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#999\"");
    for (std::size_t k = 0; k < legend.size(); ++k) {
      const double y = o.y + 4.0 + row * (static_cast<double>(k) + 0.5);
      draw_marker(doc, {o.x + 14.0, y}, legend[k].shape, legend[k].colour);
      doc.text({o.x + 28.0, y + 4.0}, legend[k].label, "font-size=\"12\" class=\"legend\"");
    }
    doc.end_group();
  }

  if (has_bar) {
    doc.begin_group("id=\"colour-bar\"");
    const double x = axes.right() + 20, w = 18, top = axes.top(), h = axes.bottom() - axes.top();
    const int steps = 64;
    for (int s = 0; s < steps; ++s) {
      const double u0 = static_cast<double>(s) / steps;
      doc.rect({x, top + h * (1.0 - u0 - 1.0 / steps)}, w, h / steps + 0.5,
               "fill=\"" + viridis(u0 + 0.5 / steps) + "\" stroke=\"none\"");
    }
    doc.rect({x, top}, w, h, "fill=\"none\" stroke=\"#000\"");
    for (double v : vt.values) {
      const double y = top + h * (1.0 - unit(v));
      doc.line({x + w, y}, {x + w + 4, y}, "stroke=\"#000\"");
      doc.text({x + w + 7, y + 4}, tick_label(v, vt.step), "font-size=\"11\" class=\"bar-tick\"");
    }
    const Point2 lp{x + w + 48, top + 0.5 * h};
    doc.text(lp, colour_bar_label,
             "font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 " +
                 SvgDocument::number(lp.x) + " " + SvgDocument::number(lp.y) + ")\"");
    doc.end_group();
  }
  return doc;
}

}  // namespace loong::plot
