#include "campaign/corridor_slice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace loong::campaign {
namespace {

double r2(double v) {
  const double r = std::round(v * 100.0) / 100.0;
  return r == 0.0 ? 0.0 : r;  // never -0
}

double twice_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a;
}

}  // namespace

std::vector<Eigen::Vector2d> slice_polytope(const corridor::Polytope& p, double z,
                                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  // Sutherland-Hodgman: the box clipped by each face's half-plane a_x x + a_y y <= b - a_z z.
  std::vector<Eigen::Vector2d> poly{
      {lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}},
      next;
  for (const corridor::Halfspace& h : p.faces) {
    if (poly.empty()) break;
    const double nx = h.a.x(), ny = h.a.y(), c = h.b - h.a.z() * z;
    if (std::hypot(nx, ny) < 1e-12) {
      if (c < 0.0) poly.clear();  // a floor or ceiling: all or nothing at this height
      continue;
    }
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      const double fa = nx * a.x() + ny * a.y() - c, fb = nx * b.x() + ny * b.y() - c;
      if (fa <= 0.0) next.push_back(a);
      if ((fa < 0.0) != (fb < 0.0) && fa != fb) next.push_back(a + fa / (fa - fb) * (b - a));
    }
    std::swap(poly, next);
  }
  // Merge vertices closer than 1 mm (a face through a vertex duplicates it).
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& q : poly)
    if (out.empty() || (q - out.back()).norm() > 1e-3) out.push_back(q);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-3) out.pop_back();
  if (out.size() < 3 || std::abs(twice_area(out)) < 1e-6) return {};
  if (twice_area(out) < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Eigen::Vector2d> simplify_polygon(std::vector<Eigen::Vector2d> poly,
                                              std::size_t max_vertices) {
  max_vertices = std::max<std::size_t>(3, max_vertices);
  while (poly.size() > max_vertices) {
    std::size_t best = 0;
    double best_area = std::numeric_limits<double>::infinity();
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = poly[(i + n - 1) % n];
      const Eigen::Vector2d& b = poly[i];
      const Eigen::Vector2d& c = poly[(i + 1) % n];
      const double area = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      if (area < best_area) best = i, best_area = area;
    }
    poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return poly;
}

std::vector<CorridorSlice> trace_slices(const std::vector<scenario::TracedCorridor>& trace) {
  std::vector<CorridorSlice> out;
  for (const scenario::TracedCorridor& t : trace) {
    const Eigen::Vector2d c = t.position.head<2>();
    const Eigen::Vector2d h = Eigen::Vector2d::Constant(kSliceHalfBox);
    // The vehicle's height first, then 0.1 m above and below it, alternating, up to 1 m.
    for (int step = 0; step <= 20; ++step) {
      const double dz = 0.1 * ((step + 1) / 2) * (step % 2 == 1 ? 1.0 : -1.0);
      std::vector<Eigen::Vector2d> poly =
          slice_polytope(t.corridor, t.position.z() + dz, c - h, c + h);
      if (poly.empty()) continue;
      poly = simplify_polygon(std::move(poly), kMaxSliceVertices);
      CorridorSlice s{r2(t.time), r2(t.flown), r2(t.position.z() + dz), {}};
      for (const Eigen::Vector2d& q : poly) {
        const Eigen::Vector2d r(r2(q.x()), r2(q.y()));
        if (s.polygon.empty() || r != s.polygon.back()) s.polygon.push_back(r);
      }
      if (s.polygon.size() > 1 && s.polygon.front() == s.polygon.back()) s.polygon.pop_back();
      if (s.polygon.size() >= 3) out.push_back(std::move(s));
      break;
    }
  }
  return out;
}

nlohmann::json slices_json(const std::vector<CorridorSlice>& slices, double spacing) {
  nlohmann::json arr = nlohmann::json::array();
  for (const CorridorSlice& s : slices) {
    nlohmann::json xy = nlohmann::json::array();
    for (const Eigen::Vector2d& q : s.polygon) {
      xy.push_back(q.x());
      xy.push_back(q.y());
    }
    arr.push_back({{"t", s.time}, {"s", s.flown}, {"z", s.z}, {"xy", std::move(xy)}});
  }
  return {{"spacing", spacing}, {"slices", std::move(arr)}};
}

std::vector<CorridorSlice> read_slices(const nlohmann::json& corridors) {
  std::vector<CorridorSlice> out;
  for (const nlohmann::json& j : corridors.at("slices")) {
    CorridorSlice s;
    s.time = j.at("t").get<double>();
    s.flown = j.at("s").get<double>();
    s.z = j.at("z").get<double>();
    const nlohmann::json& xy = j.at("xy");
    if (!xy.is_array() || xy.size() % 2 != 0 || xy.size() < 6)
      throw std::invalid_argument("corridor slice: \"xy\" needs at least 3 x, y pairs");
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2)
      s.polygon.emplace_back(xy[i].get<double>(), xy[i + 1].get<double>());
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::size_t> decimate_by_distance(const std::vector<CorridorSlice>& slices,
                                              double spacing) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < slices.size(); ++i)
    if (idx.empty() || slices[i].flown >= slices[idx.back()].flown + spacing) idx.push_back(i);
  return idx;
}

}  // namespace loong::campaign
