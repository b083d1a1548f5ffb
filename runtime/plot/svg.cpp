#include "plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plot/atomic_file.hpp"

namespace loong::plot {
namespace {

void check(Point2 p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw std::invalid_argument(std::string("SvgDocument::") + what + ": non-finite coordinate");
}

}  // namespace

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {
  if (!(width > 0.0 && width <= 1e5 && height > 0.0 && height <= 1e5))
    throw std::invalid_argument("SvgDocument: width and height must be in (0, 100000] px");
}

std::string SvgDocument::number(double v) {
  char buf[64];
  if (std::abs(v) < 0.005) v = 0.0;  // avoids "-0"
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string SvgDocument::escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string SvgDocument::points_attr(const std::vector<Point2>& pts) const {
  std::string s;
  s.reserve(pts.size() * 14);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    check(pts[i], "points");
    if (i) s += ' ';
    s += number(pts[i].x);
    s += ',';
    s += number(pts[i].y);
  }
  return s;
}

void SvgDocument::line(Point2 a, Point2 b, const std::string& style) {
  check(a, "line");
  check(b, "line");
  body_ += "<line x1=\"" + number(a.x) + "\" y1=\"" + number(a.y) + "\" x2=\"" + number(b.x) +
           "\" y2=\"" + number(b.y) + "\" " + style + "/>\n";
}

void SvgDocument::polyline(const std::vector<Point2>& pts, const std::string& style) {
  body_ += "<polyline points=\"" + points_attr(pts) + "\" " + style + "/>\n";
}

void SvgDocument::polygon(const std::vector<Point2>& pts, const std::string& style) {
  body_ += "<polygon points=\"" + points_attr(pts) + "\" " + style + "/>\n";
}

void SvgDocument::circle(Point2 c, double r, const std::string& style) {
  check(c, "circle");
  check({r, 0.0}, "circle");
  body_ += "<circle cx=\"" + number(c.x) + "\" cy=\"" + number(c.y) + "\" r=\"" + number(r) +
           "\" " + style + "/>\n";
}

void SvgDocument::rect(Point2 corner, double w, double h, const std::string& style) {
  check(corner, "rect");
  check({w, h}, "rect");
  body_ += "<rect x=\"" + number(corner.x) + "\" y=\"" + number(corner.y) + "\" width=\"" +
           number(std::max(w, 0.0)) + "\" height=\"" + number(std::max(h, 0.0)) + "\" " + style +
           "/>\n";
}

void SvgDocument::text(Point2 at, const std::string& text, const std::string& style) {
  check(at, "text");
  body_ += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" " + style + ">" +
           escape(text) + "</text>\n";
}

void SvgDocument::clip_rect(const std::string& id, Point2 corner, double w, double h) {
  body_ += "<defs><clipPath id=\"" + escape(id) + "\">";
  rect(corner, w, h, "");
  body_.pop_back();  // keep the clip path on one line
  body_ += "</clipPath></defs>\n";
}

void SvgDocument::begin_group(const std::string& attributes) {
  body_ += "<g " + attributes + ">\n";
  ++open_groups_;
}

void SvgDocument::end_group() {
  if (open_groups_ == 0) throw std::logic_error("SvgDocument::end_group: no open group");
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgDocument::str() const {
  if (open_groups_ != 0) throw std::logic_error("SvgDocument::str: a group is still open");
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "version=\"1.1\" width=\"" +
         number(width_) + "\" height=\"" + number(height_) + "\" viewBox=\"0 0 " + number(width_) +
         " " + number(height_) + "\" font-family=\"sans-serif\">\n" +
         "<rect x=\"0\" y=\"0\" width=\"" + number(width_) + "\" height=\"" + number(height_) +
         "\" fill=\"#ffffff\"/>\n" + body_ + "</svg>\n";
}

void SvgDocument::save(const std::string& path) const {
  write_file_atomically(path, str());
}

std::string rgb_hex(double r, double g, double b) {
  auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * 255.0));
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(r), byte(g), byte(b));
  return buf;
}

}  // namespace loong::plot
