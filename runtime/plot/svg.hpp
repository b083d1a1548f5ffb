// A minimal SVG 1.1 document builder: shapes and text with attribute strings, XML escaping,
// fixed-precision coordinates, and an atomic save. No dependencies beyond the standard library.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace loong::plot {

struct Point2 {
  double x = 0.0, y = 0.0;
};

class SvgDocument {
 public:
  // Throws std::invalid_argument unless 0 < width, height <= 100000 (pixels).
  SvgDocument(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  // `style` is inserted as-is as extra attributes, e.g. R"(stroke="#000" fill="none")".
  // Coordinates must be finite (std::invalid_argument otherwise: SVG has no NaN).
  void line(Point2 a, Point2 b, const std::string& style);
  void polyline(const std::vector<Point2>& pts, const std::string& style);
  void polygon(const std::vector<Point2>& pts, const std::string& style);
  void circle(Point2 c, double r, const std::string& style);
  void rect(Point2 corner, double w, double h, const std::string& style);
  // `text` is escaped (&, <, >, ", ').
  void text(Point2 at, const std::string& text, const std::string& style);
  // <defs><clipPath id=ID><rect/></clipPath></defs>, used by groups with clip-path="url(#ID)".
  void clip_rect(const std::string& id, Point2 corner, double w, double h);
  void begin_group(const std::string& attributes);
  void end_group();

  // The complete document; throws std::logic_error if a group is still open.
  std::string str() const;
  // Writes str() atomically (temporary + rename).
  void save(const std::string& path) const;

  static std::string escape(const std::string& text);
  static std::string number(double v);  // 2 decimals, no trailing zeros, never "-0"

 private:
  std::string points_attr(const std::vector<Point2>& pts) const;
  double width_, height_;
  std::string body_;
  int open_groups_ = 0;
};

// "#rrggbb" for components in [0, 1] (clamped).
std::string rgb_hex(double r, double g, double b);

}  // namespace loong::plot
