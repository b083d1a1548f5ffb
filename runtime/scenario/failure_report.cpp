#include "scenario/failure_report.hpp"

#include <fmt/core.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "plot/axes.hpp"
#include "plot/colormap.hpp"
#include "plot/svg.hpp"
#include "plot/ticks.hpp"
#include "sim/cylinder_world.hpp"
#include "sim/point_cloud_world.hpp"

namespace loong::scenario {

namespace {

using plot::Point2;

constexpr double kHalfView = 15.0;      // m around the failure point
constexpr double kSlab = 1.0;           // m, half width of the side view's slab
constexpr double kSliceHalf = 0.3;      // m, half height of the top view's obstacle slice
constexpr double kThinCell = 0.2;       // m, one drawn dot per cell
constexpr std::size_t kCorridors = 8;   // distinct corridors drawn (newest)
constexpr std::size_t kPlanStride = 5;  // every 5th cycle's plan (and the last one)

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// A 2-D half-plane n . q <= c.
struct HalfPlane {
  double nx, ny, c;
};

// The square [lo, hi]^2 clipped by half-planes (Sutherland-Hodgman); empty if nothing is left.
std::vector<Point2> clip_box(Point2 lo, Point2 hi, const std::vector<HalfPlane>& hs) {
  std::vector<Point2> poly{{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}, next;
  for (const HalfPlane& h : hs) {
    if (poly.empty()) break;
    next.clear();
    const double scale = std::hypot(h.nx, h.ny);
    if (scale < 1e-12) {
      if (h.c < 0.0) poly.clear();  // the face does not depend on the plane: all or nothing
      continue;
    }
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
      const double fa = h.nx * a.x + h.ny * a.y - h.c, fb = h.nx * b.x + h.ny * b.y - h.c;
      if (fa <= 0.0) next.push_back(a);
      if ((fa < 0.0) != (fb < 0.0) && fa != fb) {
        const double t = fa / (fa - fb);
        next.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      }
    }
    std::swap(poly, next);
  }
  if (poly.size() < 3) poly.clear();
  return poly;
}

bool same_corridor(const corridor::Polytope& a, const corridor::Polytope& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i)
    if ((a.faces[i].a - b.faces[i].a).norm() > 1e-9 || std::abs(a.faces[i].b - b.faces[i].b) > 1e-9)
      return false;
  return true;
}

// One map-like view in metres: layers drawn in order, fixed data range.
struct MapView {
  std::string title, x_label, y_label;
  plot::Range2 range;
  bool equal_aspect = true;
  std::vector<Point2> world_points, sensed_points;
  std::vector<std::vector<Point2>> world_polygons;
  std::vector<std::vector<Point2>> corridors;  // oldest first
  std::vector<std::vector<Point2>> plans;      // oldest first
  std::vector<Point2> reference;               // the last cycle's stage reference points
  std::vector<Point2> path;
  std::vector<double> speed;
  std::optional<double> ground;  // y of a ground line
  Point2 failure;
  std::optional<Point2> obstacle, goal;
  std::string failure_label;
  double width = 900, height = 760;
};

bool inside(const plot::Range2& r, Point2 p, double m = 0.0) {
  return p.x >= r.x_lo - m && p.x <= r.x_hi + m && p.y >= r.y_lo - m && p.y <= r.y_hi + m;
}

plot::SvgDocument render(const MapView& v) {
  plot::SvgDocument doc(v.width, v.height);
  const plot::Axes axes(doc, v.range, v.equal_aspect, 70, 110, 40, 110);
  axes.draw(doc, v.title, v.x_label, v.y_label);
  const auto px = [&](Point2 p) { return axes.to_pixel(p.x, p.y); };
  const auto pixels = [&](const std::vector<Point2>& pts) {
    std::vector<Point2> out;
    out.reserve(pts.size());
    for (Point2 p : pts) out.push_back(px(p));
    return out;
  };
  doc.begin_group("id=\"data\" clip-path=\"url(#plot-area)\"");
  if (v.ground) {
    const Point2 a = px({v.range.x_lo - 100, *v.ground}), b = px({v.range.x_hi + 100, *v.ground});
    doc.rect({a.x, b.y}, b.x - a.x, std::max(0.0, axes.bottom() - b.y),
             "fill=\"#d9c7a7\" stroke=\"none\"");
    doc.line(a, b, "stroke=\"#8c6d3f\" stroke-width=\"1.5\"");
  }
  for (const auto& poly : v.world_polygons)
    doc.polygon(pixels(poly), "fill=\"#9a9a9a\" stroke=\"#666\" stroke-width=\"0.6\"");
  // World points large and pale, sensed points small on top: what was never sensed stays grey.
  doc.begin_group("fill=\"#b0b0b0\"");
  for (Point2 p : v.world_points) doc.circle(px(p), 2.2, "");
  doc.end_group();
  doc.begin_group("fill=\"#e8710a\"");
  for (Point2 p : v.sensed_points) doc.circle(px(p), 1.2, "");
  doc.end_group();
  for (std::size_t i = 0; i < v.corridors.size(); ++i) {
    const bool newest = i + 1 == v.corridors.size();
    doc.polygon(pixels(v.corridors[i]),
                newest ? "fill=\"#4e79a7\" fill-opacity=\"0.12\" stroke=\"#2b5d99\" "
                         "stroke-width=\"1.6\""
                       : "fill=\"#4e79a7\" fill-opacity=\"0.04\" stroke=\"#4e79a7\" "
                         "stroke-width=\"0.6\" stroke-opacity=\"0.6\" stroke-dasharray=\"4 3\"");
  }
  for (std::size_t i = 0; i < v.plans.size(); ++i) {
    if (v.plans[i].size() < 2) continue;
    const bool newest = i + 1 == v.plans.size();
    const double age = v.plans.size() > 1 ? double(i) / double(v.plans.size() - 1) : 1.0;
    doc.polyline(pixels(v.plans[i]),
                 fmt::format("fill=\"none\" stroke=\"#c2187a\" stroke-width=\"{}\" "
                             "stroke-opacity=\"{:.2f}\"",
                             newest ? 1.8 : 0.8, newest ? 1.0 : 0.25 + 0.55 * age));
  }
  if (v.reference.size() >= 2)
    doc.polyline(pixels(v.reference),
                 "fill=\"none\" stroke=\"#222222\" stroke-width=\"1.4\" "
                 "stroke-dasharray=\"6 4\"");
  double v_hi = 0.0;
  for (double s : v.speed) v_hi = std::max(v_hi, s);
  const plot::Ticks vt = plot::nice_ticks(0.0, std::max(1.0, v_hi), 5);
  const auto unit = [&](double s) { return (s - vt.lo) / (vt.hi - vt.lo); };
  doc.begin_group("stroke-width=\"3\" stroke-linecap=\"round\"");
  for (std::size_t i = 0; i + 1 < v.path.size(); ++i)
    doc.line(px(v.path[i]), px(v.path[i + 1]),
             "stroke=\"" + plot::viridis(unit(0.5 * (v.speed[i] + v.speed[i + 1]))) + "\"");
  doc.end_group();
  // The failure point: a ring (what is under it stays visible) around a dot; the touched
  // obstacle point as a dark-red dot joined to it.
  const Point2 f = px(v.failure);
  if (v.obstacle) {
    const Point2 o = px(*v.obstacle);
    doc.line(f, o, "stroke=\"#7f0000\" stroke-width=\"1.5\"");
    doc.circle(o, 3.0, "fill=\"#7f0000\" class=\"obstacle-point\"");
  }
  doc.circle(f, 12, "fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\"");
  doc.circle(f, 2.0, "fill=\"#d62728\"");
  if (v.goal) {
    const Point2 g = px(*v.goal);
    doc.circle(g, 8, "fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2.5\"");
    doc.text({g.x + 11, g.y + 4}, "goal", "font-size=\"12\" fill=\"#2ca02c\"");
  }
  doc.end_group();
  doc.text({f.x + 15, f.y - 12}, v.failure_label,
           "font-size=\"12\" fill=\"#d62728\" font-weight=\"bold\" class=\"failure-label\"");

  // Colour bar (speed).
  {
    const double x = axes.right() + 20, w = 18, top = axes.top(), h = axes.bottom() - axes.top();
    const int steps = 64;
    for (int s = 0; s < steps; ++s) {
      const double u0 = static_cast<double>(s) / steps;
      doc.rect({x, top + h * (1.0 - u0 - 1.0 / steps)}, w, h / steps + 0.5,
               "fill=\"" + plot::viridis(u0 + 0.5 / steps) + "\" stroke=\"none\"");
    }
    doc.rect({x, top}, w, h, "fill=\"none\" stroke=\"#000\"");
    for (double t : vt.values) {
      const double y = top + h * (1.0 - unit(t));
      doc.line({x + w, y}, {x + w + 4, y}, "stroke=\"#000\"");
      doc.text({x + w + 7, y + 4}, plot::tick_label(t, vt.step), "font-size=\"11\"");
    }
    const Point2 lp{x + w + 48, top + 0.5 * h};
    doc.text(lp, "flown speed [m/s]",
             "font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 " +
                 plot::SvgDocument::number(lp.x) + " " + plot::SvgDocument::number(lp.y) + ")\"");
  }
  // Legend below the plot area.
  {
    // Two rows when one would run past the frame's right edge (label widths estimated at 7 px
    // per character of the 12 px font).
    double y = v.height - 40;
    double x = axes.left();
    const auto item = [&](const std::string& swatch_style, bool dot, const std::string& label) {
      const double w = 30 + 7.0 * static_cast<double>(label.size());
      if (x + w > v.width - 10 && x > axes.left()) {
        x = axes.left();
        y += 20;
      }
      if (dot)
        doc.circle({x + 8, y - 4}, 3.5, swatch_style);
      else
        doc.line({x, y - 4}, {x + 18, y - 4}, swatch_style);
      doc.text({x + 24, y}, label, "font-size=\"12\"");
      x += w;
    };
    item("fill=\"#b0b0b0\"", true, "world obstacles");
    item("fill=\"#e8710a\"", true, "sensed points");
    item("stroke=\"#2b5d99\" stroke-width=\"3\"", false, "corridor (last; older dashed)");
    item("stroke=\"#c2187a\" stroke-width=\"2\"", false, "MPCC plans (last cycles)");
    item("stroke=\"#222222\" stroke-width=\"1.4\" stroke-dasharray=\"6 4\"", false,
         "MPCC reference (last)");
    item("stroke=\"#d62728\" stroke-width=\"3\"", false, "failure");
  }
  return doc;
}

// Occupied points of the world in a box, thinned to one per kThinCell cell of the drawn plane.
template <class Project>
void world_points(const sim::World& world, const Eigen::AlignedBox3d& box, Project project,
                  std::vector<Point2>& out) {
  const auto* pc = dynamic_cast<const sim::PointCloudWorld*>(&world);
  if (!pc) return;
  std::set<std::pair<long, long>> seen;
  for (const Eigen::Vector3d& c : pc->occupied_centres()) {
    if (!box.contains(c)) continue;
    const Point2 q = project(c);
    if (seen.emplace(long(std::floor(q.x / kThinCell)), long(std::floor(q.y / kThinCell))).second)
      out.push_back(q);
  }
}

template <class Project>
void thin_points(const std::vector<Eigen::Vector3d>& pts, const Eigen::AlignedBox3d& box,
                 Project project, std::vector<Point2>& out) {
  std::set<std::pair<long, long>> seen;
  for (const Eigen::Vector3d& c : pts) {
    if (!box.contains(c)) continue;
    const Point2 q = project(c);
    if (seen.emplace(long(std::floor(q.x / kThinCell)), long(std::floor(q.y / kThinCell))).second)
      out.push_back(q);
  }
}

// Snapshots whose corridor is drawn: the newest kCorridors distinct ones, oldest first.
std::vector<std::size_t> corridor_snapshots(const SnapshotRing& ring) {
  std::vector<std::size_t> idx;
  for (std::size_t i = ring.size(); i-- > 0;) {
    if (ring[i].corridor.size() == 0) continue;
    if (!idx.empty() && same_corridor(ring[idx.back()].corridor, ring[i].corridor)) continue;
    idx.push_back(i);
    if (idx.size() == kCorridors) break;
  }
  std::reverse(idx.begin(), idx.end());
  return idx;
}

std::vector<std::size_t> plan_snapshots(const SnapshotRing& ring) {
  std::vector<std::size_t> idx;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    if ((n - 1 - i) % kPlanStride == 0 && !ring[i].plan.empty()) idx.push_back(i);
  return idx;
}

// The plans of plan_snapshots and the newest cycle's stage references, projected by `to_view`
// (finite points only).
template <class Projection>
void add_plans_and_reference(const SnapshotRing& ring, const Projection& to_view, MapView& v) {
  const auto projected = [&](const std::vector<Eigen::Vector3d>& points) {
    std::vector<Point2> line;
    for (const Eigen::Vector3d& p : points)
      if (p.allFinite()) line.push_back(to_view(p));
    return line;
  };
  for (std::size_t i : plan_snapshots(ring)) v.plans.push_back(projected(ring[i].plan));
  if (ring.size() > 0) v.reference = projected(ring[ring.size() - 1].reference);
}

// Horizontal direction of the last second of flight (the mission's if the vehicle hardly moved).
Eigen::Vector2d track_direction(const TrialResult& t) {
  const auto& s = t.log.samples;
  const Eigen::Vector3d end = s.back().position;
  Eigen::Vector3d from = s.front().position;
  for (std::size_t i = s.size(); i-- > 0;)
    if (s[i].time <= s.back().time - 1.0) {
      from = s[i].position;
      break;
    }
  Eigen::Vector2d d = (end - from).head<2>();
  if (d.norm() < 0.5) d = (t.mission.goal - t.mission.start).head<2>();
  if (d.norm() < 1e-9) d = Eigen::Vector2d(0.0, 1.0);
  return d.normalized();
}

std::string failure_label(const TrialFailure& f) {
  return fmt::format("{} at {:.2f} s, {:.1f} m/s, tilt {:.0f} deg", to_string(f.cause), f.time,
                     f.speed, f.tilt_deg);
}

void write_top(const std::filesystem::path& file, int index, const TrialResult& t,
               const ReportContext& ctx, const sim::World& world) {
  const TrialFailure& f = *t.failure;
  const TrialLog& log = t.log;
  MapView v;
  v.range = {f.position.x() - kHalfView, f.position.x() + kHalfView, f.position.y() - kHalfView,
             f.position.y() + kHalfView};
  // Obstacle slice at the failure height, but never in the ground (a ground contact would fill
  // the view with ground voxels): at least 0.6 m above the ground.
  const double z_s = std::max(f.position.z(), 0.6);
  v.title = fmt::format("trial {} top view: {} (obstacles z {:.1f}..{:.1f} m)", index,
                        to_string(f.cause), z_s - kSliceHalf, z_s + kSliceHalf);
  v.x_label = "x [m]";
  v.y_label = "y [m]";
  const Eigen::AlignedBox3d box(Eigen::Vector3d(v.range.x_lo, v.range.y_lo, z_s - kSliceHalf),
                                Eigen::Vector3d(v.range.x_hi, v.range.y_hi, z_s + kSliceHalf));
  const auto xy = [](const Eigen::Vector3d& c) { return Point2{c.x(), c.y()}; };
  world_points(world, box, xy, v.world_points);
  if (const auto* cw = dynamic_cast<const sim::CylinderWorld*>(&world))
    for (const sim::Cylinder& c : cw->cylinders()) {
      if (c.z_max < box.min().z() || c.z_min > box.max().z()) continue;
      if (!inside(v.range, {c.center.x(), c.center.y()}, c.radius + 1.0)) continue;
      std::vector<Point2> ring;
      for (int i = 0; i < 32; ++i) {
        const double a = 2.0 * M_PI * i / 32.0;
        ring.push_back(
            {c.center.x() + c.radius * std::cos(a), c.center.y() + c.radius * std::sin(a)});
      }
      v.world_polygons.push_back(ring);
    }
  thin_points(t.sensed_near_failure, box, xy, v.sensed_points);
  // Corridors sliced at the vehicle's height of their cycle: a x + b y <= c - a_z z. A vehicle
  // outside the corridor's height range (sinking through its floor) gets the nearest height
  // (0.1 m steps, up to 3 m away) at which the corridor has a slice.
  const Point2 lo{v.range.x_lo - 5, v.range.y_lo - 5}, hi{v.range.x_hi + 5, v.range.y_hi + 5};
  bool moved = false;
  for (std::size_t i : corridor_snapshots(log.recent)) {
    const CycleSnapshot& s = log.recent[i];
    std::vector<HalfPlane> hs;
    std::vector<Point2> poly;
    for (int step = 0; step <= 60 && poly.empty(); ++step) {
      const double dz = 0.1 * ((step + 1) / 2) * (step % 2 == 1 ? 1.0 : -1.0);
      hs.clear();
      for (const auto& h : s.corridor.faces)
        hs.push_back({h.a.x(), h.a.y(), h.b - h.a.z() * (s.position.z() + dz)});
      poly = clip_box(lo, hi, hs);
      if (!poly.empty() && step > 0) moved = true;
    }
    if (!poly.empty()) v.corridors.push_back(std::move(poly));
  }
  if (moved) v.title += "; corridor slices at the nearest height it exists";
  add_plans_and_reference(log.recent, xy, v);
  for (const TrialSample& s : log.samples)
    if (inside(v.range, xy(s.position), 5.0)) {
      v.path.push_back(xy(s.position));
      v.speed.push_back(s.velocity.norm());
    }
  v.failure = xy(f.position);
  if (f.obstacle_point) v.obstacle = xy(*f.obstacle_point);
  if (inside(v.range, xy(t.mission.goal))) v.goal = xy(t.mission.goal);
  v.failure_label = failure_label(f);
  (void)ctx;
  render(v).save(file.string());
}

void write_side(const std::filesystem::path& file, int index, const TrialResult& t,
                const ReportContext& ctx, const sim::World& world) {
  const TrialFailure& f = *t.failure;
  const TrialLog& log = t.log;
  const Eigen::Vector2d d = track_direction(t);
  const Eigen::Vector2d n(-d.y(), d.x());
  const auto sz = [&](const Eigen::Vector3d& c) {
    return Point2{(c - f.position).head<2>().dot(d), c.z()};
  };
  const auto lateral = [&](const Eigen::Vector3d& c) { return (c - f.position).head<2>().dot(n); };
  MapView v;
  v.equal_aspect = false;
  v.height = 520;
  double z_hi = 4.0;
  for (const TrialSample& s : log.samples)
    if (std::abs(sz(s.position).x) <= kHalfView) z_hi = std::max(z_hi, s.position.z() + 0.5);
  const double ground = ctx.failure.ground_z;
  v.range = {-kHalfView, kHalfView, std::min(ground - 0.5, f.position.z() - 0.5), z_hi};
  v.ground = ground;
  v.title = fmt::format(
      "trial {} side view: {} (along ({:.2f}, {:.2f}); obstacles within {:.0f} m; z exaggerated)",
      index, to_string(f.cause), d.x(), d.y(), kSlab);
  v.x_label = "along-track distance from the failure point [m]";
  v.y_label = "z [m]";
  // The slab |lateral| <= kSlab, |along| <= view.
  const double r = kHalfView * std::sqrt(2.0) + kSlab;
  const Eigen::AlignedBox3d box(f.position - Eigen::Vector3d(r, r, 100.0),
                                f.position + Eigen::Vector3d(r, r, 100.0));
  std::vector<Eigen::Vector3d> slab;
  if (const auto* pc = dynamic_cast<const sim::PointCloudWorld*>(&world)) {
    for (const Eigen::Vector3d& c : pc->occupied_centres())
      if (box.contains(c) && std::abs(lateral(c)) <= kSlab && std::abs(sz(c).x) <= kHalfView + 1)
        slab.push_back(c);
    std::set<std::pair<long, long>> seen;
    for (const Eigen::Vector3d& c : slab) {
      const Point2 q = sz(c);
      if (seen.emplace(long(std::floor(q.x / kThinCell)), long(std::floor(q.y / kThinCell))).second)
        v.world_points.push_back(q);
    }
  }
  if (const auto* cw = dynamic_cast<const sim::CylinderWorld*>(&world))
    for (const sim::Cylinder& c : cw->cylinders()) {
      const Eigen::Vector3d cc(c.center.x(), c.center.y(), 0.0);
      const double dn = std::abs(lateral(cc));
      if (dn > c.radius + kSlab) continue;
      const double half = dn < c.radius ? std::sqrt(c.radius * c.radius - dn * dn) : 0.1;
      const double s0 = sz(cc).x;
      if (std::abs(s0) > kHalfView + c.radius) continue;
      v.world_polygons.push_back(
          {{s0 - half, c.z_min}, {s0 + half, c.z_min}, {s0 + half, c.z_max}, {s0 - half, c.z_max}});
    }
  std::vector<Eigen::Vector3d> sensed;
  for (const Eigen::Vector3d& c : t.sensed_near_failure)
    if (std::abs(lateral(c)) <= kSlab) sensed.push_back(c);
  thin_points(sensed, Eigen::AlignedBox3d(box), sz, v.sensed_points);
  // Corridors sliced by the vertical plane through the failure point along d:
  // q = f + s d + z e_z, so a.q <= b reads (a_h . d) s + a_z z <= b - a_h . f_h.
  const Point2 lo{-kHalfView - 5, v.range.y_lo - 5}, hi{kHalfView + 5, v.range.y_hi + 5};
  for (std::size_t i : corridor_snapshots(log.recent)) {
    std::vector<HalfPlane> hs;
    for (const auto& h : log.recent[i].corridor.faces)
      hs.push_back({h.a.head<2>().dot(d), h.a.z(), h.b - h.a.head<2>().dot(f.position.head<2>())});
    auto poly = clip_box(lo, hi, hs);
    if (!poly.empty()) v.corridors.push_back(std::move(poly));
  }
  add_plans_and_reference(log.recent, sz, v);
  for (const TrialSample& s : log.samples)
    if (std::abs(sz(s.position).x) <= kHalfView + 5.0) {
      v.path.push_back(sz(s.position));
      v.speed.push_back(s.velocity.norm());
    }
  v.failure = sz(f.position);
  if (f.obstacle_point) v.obstacle = sz(*f.obstacle_point);
  if (std::abs(lateral(t.mission.goal)) <= kSlab && inside(v.range, sz(t.mission.goal)))
    v.goal = sz(t.mission.goal);
  v.failure_label = failure_label(f);
  render(v).save(file.string());
}

// Speed, collective thrust and tilt over time: three panels sharing the time axis.
void write_profile(const std::filesystem::path& file, int index, const TrialResult& t,
                   const ReportContext& ctx) {
  const TrialFailure& f = *t.failure;
  const auto& samples = t.log.samples;
  const double w = 900, panel = 230, gap = 20, top0 = 40;
  plot::SvgDocument doc(w, top0 + 3 * panel + 2 * gap + 30);
  struct Panel {
    std::string title, y_label, clip;
    std::vector<double> y;
    std::optional<double> limit;
    std::string limit_label, colour;
  };
  std::vector<Panel> panels(3);
  panels[0] = {fmt::format("trial {}: speed (peak {:.1f} m/s)", index, t.metrics.peak_speed),
               "speed [m/s]",
               "panel-speed",
               {},
               std::nullopt,
               "",
               "#4e79a7"};
  panels[1] = {"collective thrust sum f / m",
               "collective [m/s^2]",
               "panel-collective",
               {},
               ctx.collective_limit,
               fmt::format("limit {:.1f} m/s^2", ctx.collective_limit),
               "#f28e2b"};
  panels[2] = {
      "tilt (body z axis vs world z)", "tilt [deg]", "panel-tilt", {}, 90.0, "90 deg", "#59a14f"};
  std::vector<double> time;
  for (const TrialSample& s : samples) {
    time.push_back(s.time);
    panels[0].y.push_back(s.velocity.norm());
    panels[1].y.push_back(s.collective);
    panels[2].y.push_back(s.tilt_deg);
  }
  const double t_hi = std::max(f.time, samples.back().time);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    double y_hi = p.limit ? *p.limit * 1.05 : 1.0;
    for (double y : p.y) y_hi = std::max(y_hi, y);
    const double top = top0 + double(k) * (panel + gap);
    const double bottom_margin = doc.height() - (top + panel - 45);
    const plot::Axes axes(doc, {0.0, std::max(t_hi, 0.1), 0.0, y_hi}, false, 70, 30, top,
                          bottom_margin);
    axes.draw(doc, p.title, k + 1 == panels.size() ? "time [s]" : "", p.y_label, p.clip);
    doc.begin_group("clip-path=\"url(#" + p.clip + ")\"");
    std::vector<Point2> px;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (std::isfinite(p.y[i])) px.push_back(axes.to_pixel(time[i], p.y[i]));
    doc.polyline(px, "fill=\"none\" stroke=\"" + p.colour + "\" stroke-width=\"1.6\"");
    if (p.limit) {
      const Point2 a = axes.to_pixel(0.0, *p.limit), b = axes.to_pixel(t_hi, *p.limit);
      doc.line(a, b, "stroke=\"#d62728\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"");
      doc.text({b.x - 30, a.y + 13}, p.limit_label,
               "font-size=\"11\" fill=\"#d62728\" text-anchor=\"end\"");
    }
    const Point2 a = axes.to_pixel(f.time, 0.0), b = axes.to_pixel(f.time, y_hi);
    doc.line(a, b, "stroke=\"#d62728\" stroke-width=\"1.5\"");
    doc.end_group();
    if (k == 0)
      doc.text({axes.left() + 8, axes.top() + 16}, "failure (red line): " + failure_label(f),
               "font-size=\"12\" fill=\"#d62728\"");
  }
  doc.save(file.string());
}

std::string or_dash(const std::string& s) {
  return s.empty() ? "-" : s;
}

}  // namespace

nlohmann::json failure_json(const TrialResult& t) {
  if (!t.failure) return nullptr;
  const TrialFailure& f = *t.failure;
  return {{"cause", to_string(f.cause)},
          {"time", f.time},
          {"position", {f.position.x(), f.position.y(), f.position.z()}},
          {"speed", f.speed},
          {"tilt_deg", f.tilt_deg},
          {"last_solver_status", f.last_solver_status},
          {"last_frontend_status", f.last_frontend_status},
          {"nearest_sensed_distance", finite_or_null(f.nearest_sensed)},
          {"obstacle_point",
           f.obstacle_point
               ? nlohmann::json{f.obstacle_point->x(), f.obstacle_point->y(), f.obstacle_point->z()}
               : nlohmann::json(nullptr)}};
}

std::string failure_summary_row(int index, const TrialResult& t) {
  if (!t.failure) return "";
  const TrialFailure& f = *t.failure;
  const std::string near = std::isfinite(f.nearest_sensed)
                               ? fmt::format("{:.2f} m", f.nearest_sensed)
                               : std::string("none near");
  return fmt::format(
      "| {} | {} | {:.2f} | ({:.2f}, {:.2f}, {:.2f}) | {:.1f} | {:.0f} | {} | {} | {} | {} | "
      "`failure_{}_top.svg`, `failure_{}_side.svg`, `failure_{}_profile.svg` |\n",
      index, to_string(f.cause), f.time, f.position.x(), f.position.y(), f.position.z(), f.speed,
      f.tilt_deg, or_dash(f.last_solver_status), or_dash(f.last_frontend_status), near,
      t.metrics.corridor_violations, index, index, index);
}

void write_failure_pictures(const std::string& dir, int index, const TrialResult& t,
                            const ReportContext& ctx, const sim::World& world) {
  if (!t.failure || t.log.samples.empty()) return;
  const std::filesystem::path d(dir);
  write_top(d / fmt::format("failure_{}_top.svg", index), index, t, ctx, world);
  write_side(d / fmt::format("failure_{}_side.svg", index), index, t, ctx, world);
  write_profile(d / fmt::format("failure_{}_profile.svg", index), index, t, ctx);
}

}  // namespace loong::scenario
