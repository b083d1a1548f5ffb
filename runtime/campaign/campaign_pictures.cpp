#include "campaign/campaign_pictures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <utility>

#include "plot/bar_chart.hpp"
#include "plot/top_view_plot.hpp"
#include "sim/cylinder_world.hpp"
#include "sim/point_cloud_world.hpp"
#include "sim/world_spec.hpp"

namespace loong::campaign {
namespace {

namespace fs = std::filesystem;

const char* kOurs = "#4e79a7";
const char* kOursPeak = "#f28e2b";

}  // namespace

void write_charts(const fs::path& out, const std::string& title,
                  const std::vector<ChartRow>& rows) {
  plot::BarChart success;
  success.title = title + ": success";
  success.y_label = "successful trials [%]";
  plot::BarSeries ours{.name = "loong (this run)", .values = {}, .colour = kOurs, .hatched = false};
  plot::BarSeries paper{.name = "paper", .values = {}, .colour = kOurs, .hatched = true};
  plot::BarChart speed;
  speed.title = title + ": speed";
  speed.y_label = "speed [m/s]";
  plot::BarSeries avg{.name = "avg speed", .values = {}, .colour = kOurs, .hatched = false};
  plot::BarSeries avg_p{
      .name = "avg speed (paper)", .values = {}, .colour = kOurs, .hatched = true};
  plot::BarSeries peak{
      .name = "avg max speed", .values = {}, .colour = kOursPeak, .hatched = false};
  plot::BarSeries peak_p{
      .name = "avg max speed (paper)", .values = {}, .colour = kOursPeak, .hatched = true};
  for (const ChartRow& r : rows) {
    success.categories.push_back(r.label);
    speed.categories.push_back(r.label);
    ours.values.push_back(r.success_rate);
    paper.values.push_back(r.paper_success_rate);
    avg.values.push_back(r.avg_speed);
    avg_p.values.push_back(r.paper_avg_speed);
    peak.values.push_back(r.avg_peak_speed);
    peak_p.values.push_back(r.paper_avg_peak_speed);
  }
  success.series = {ours, paper};
  speed.series = {avg, avg_p, peak, peak_p};
  success.save((out / "success.svg").string());
  speed.save((out / "speed.svg").string());
}

double drawn_corridor_spacing(const std::vector<TrialTrack>& tracks) {
  double spacing = 0.0, flown = 0.0;
  for (const TrialTrack& t : tracks) {
    spacing = std::max(spacing, t.corridor_spacing);
    if (!t.corridors.empty()) flown += t.corridors.back().flown;
  }
  return std::max(spacing, std::ceil(flown / kMaxDrawnCorridors));
}

void write_row_picture(const fs::path& out, const RowPicture& pic) {
  plot::TopViewPlot view;
  view.title = pic.title;
  view.colour_bar_label = "speed [m/s]";
  const double inf = std::numeric_limits<double>::infinity();
  plot::Range2 box{inf, -inf, inf, -inf};
  const auto extend = [&](double x, double y) {
    box.x_lo = std::min(box.x_lo, x), box.x_hi = std::max(box.x_hi, x);
    box.y_lo = std::min(box.y_lo, y), box.y_hi = std::max(box.y_hi, y);
  };
  int failed = 0;
  const double corridor_spacing = drawn_corridor_spacing(pic.tracks);
  std::size_t corridors = 0;
  for (const TrialTrack& t : pic.tracks) {
    extend(t.start.x(), t.start.y());
    extend(t.goal.x(), t.goal.y());
    plot::ScalarPath path;
    for (const Eigen::Vector4d& p : t.points) {
      path.points.push_back({p.x(), p.y()});
      path.values.push_back(p[3]);
      extend(p.x(), p.y());
    }
    if (path.points.size() >= 2) view.paths.push_back(std::move(path));
    std::vector<std::size_t> drawn = decimate_by_distance(t.corridors, corridor_spacing);
    // A failed trial's last corridor too: where the vehicle was when it failed.
    if (!t.success && !t.corridors.empty() && drawn.back() + 1 != t.corridors.size())
      drawn.push_back(t.corridors.size() - 1);
    for (std::size_t i : drawn) {
      std::vector<plot::Point2> poly;
      for (const Eigen::Vector2d& q : t.corridors[i].polygon) poly.push_back({q.x(), q.y()});
      view.polygons.push_back(std::move(poly));
      ++corridors;
    }
    // The trial's own start (perturbed starts differ from the nominal one).
    const Eigen::Vector2d s0 =
        t.points.empty() ? t.start : Eigen::Vector2d(t.points.front().x(), t.points.front().y());
    view.markers.push_back({{s0.x(), s0.y()}, plot::MarkerShape::circle, "#59a14f", ""});
    view.markers.push_back({{t.goal.x(), t.goal.y()}, plot::MarkerShape::square, "#e15759", ""});
  }
  // Failures on top of every start and goal, each with its trial and cause.
  for (const TrialTrack& t : pic.tracks)
    if (!t.success && !t.points.empty()) {
      view.markers.push_back({{t.points.back().x(), t.points.back().y()},
                              plot::MarkerShape::cross,
                              "#d62728",
                              fmt::format("{}: {}", t.trial, t.cause)});
      ++failed;
    }
  // Thin translucent outlines: where many overlap the free space they share reads darker.
  view.polygon_style =
      "fill=\"#4e79a7\" fill-opacity=\"0.025\" stroke=\"#4e79a7\" stroke-opacity=\"0.45\" "
      "stroke-width=\"0.6\"";
  if (box.x_lo <= box.x_hi) {
    // Zoom to the missions: their bounding box and a margin of 10 % (at least 3 m).
    const double m = std::max(3.0, 0.1 * std::max(box.x_hi - box.x_lo, box.y_hi - box.y_lo));
    box = {box.x_lo - m, box.x_hi + m, box.y_lo - m, box.y_hi + m};
    view.view = box;
    view.fit_width = true;
    view.fit_height = true;
    view.exact_view = true;
    view.legend_room = true;
  }
  std::string obstacles;
  plot::MarkerShape obstacle_shape = plot::MarkerShape::dot;
  const auto add_cylinder = [&](const sim::Cylinder& c) {
    std::vector<plot::Point2> ring;
    for (int i = 0; i < 24; ++i) {
      const double a = 2.0 * M_PI * i / 24.0;
      ring.push_back(
          {c.center.x() + c.radius * std::cos(a), c.center.y() + c.radius * std::sin(a)});
    }
    view.obstacle_polygons.push_back(std::move(ring));
  };
  const double lo = pic.z_lo, hi = pic.z_hi;
  // The obstacles of a square around the view box: the equal scale widens the shorter side,
  // and what the picture shows beside the missions should not look like free space.
  plot::Range2 obox = box;
  if (box.x_lo <= box.x_hi) {
    const double half = 0.5 * std::max(box.x_hi - box.x_lo, box.y_hi - box.y_lo);
    const double cx = 0.5 * (box.x_lo + box.x_hi), cy = 0.5 * (box.y_lo + box.y_hi);
    obox = {cx - half, cx + half, cy - half, cy + half};
  }
  const auto in_band_and_box = [&](const sim::Cylinder& c) {
    return c.z_max >= lo && c.z_min <= hi && c.center.x() + c.radius >= obox.x_lo &&
           c.center.x() - c.radius <= obox.x_hi && c.center.y() + c.radius >= obox.y_lo &&
           c.center.y() - c.radius <= obox.y_hi;
  };
  if (pic.worlds.size() == 1) {
    // The obstacles of the flight band: one dot per 0.2 m cell, or the trunks' discs.
    const std::unique_ptr<sim::World> world = sim::make_world(pic.worlds.front());
    if (const auto* pc = dynamic_cast<const sim::PointCloudWorld*>(world.get())) {
      std::set<std::pair<long, long>> seen;
      for (const Eigen::Vector3d& c : pc->occupied_centres()) {
        if (c.z() < lo || c.z() > hi || c.x() < obox.x_lo || c.x() > obox.x_hi ||
            c.y() < obox.y_lo || c.y() > obox.y_hi)
          continue;
        if (seen.emplace(long(std::floor(c.x() / 0.2)), long(std::floor(c.y() / 0.2))).second)
          view.scatter.push_back({c.x(), c.y()});
      }
    } else if (const auto* cw = dynamic_cast<const sim::CylinderWorld*>(world.get())) {
      obstacle_shape = plot::MarkerShape::block;
      for (const sim::Cylinder& c : cw->cylinders())
        if (in_band_and_box(c)) add_cylinder(c);
    }
    if (!view.scatter.empty() || !view.obstacle_polygons.empty())
      obstacles = fmt::format("obstacles at z {:.1f}-{:.1f} m", lo, hi);
  } else if (pic.worlds.size() > 1) {
    // A world per trial: of each trial's world the trunks near that trial's own path.
    bool cylinders = true;
    for (const TrialTrack& t : pic.tracks) {
      const std::unique_ptr<sim::World> world = sim::make_world(t.world);
      const auto* cw = dynamic_cast<const sim::CylinderWorld*>(world.get());
      if (cw == nullptr) {
        cylinders = false;
        continue;
      }
      for (const sim::Cylinder& c : cw->cylinders()) {
        if (!in_band_and_box(c)) continue;
        double d = inf;
        for (std::size_t i = 0; i + 1 < t.points.size(); ++i) {
          const Eigen::Vector2d a = t.points[i].head<2>(), b = t.points[i + 1].head<2>();
          const Eigen::Vector2d ab = b - a;
          const double u = ab.squaredNorm() > 0.0
                               ? std::clamp((c.center - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                               : 0.0;
          d = std::min(d, (a + u * ab - c.center).norm());
        }
        if (d - c.radius <= kOwnWorldRadius) add_cylinder(c);
      }
    }
    if (cylinders) {
      obstacle_shape = plot::MarkerShape::block;
      view.title += " (a world per trial)";
      obstacles = fmt::format("trunks within {:.0f} m of their own trial's path", kOwnWorldRadius);
    } else {
      view.obstacle_polygons.clear();
      view.title += " (a world per trial: no obstacles drawn)";
    }
  }
  // A tall mission (the SUPER map's 100 m corridor) gets a taller picture, so the narrowed
  // width still holds the legend and a metre is not squeezed to a few pixels.
  if (view.view && (view.view->y_hi - view.view->y_lo) > 1.6 * (view.view->x_hi - view.view->x_lo))
    view.height = 1000;
  view.legend = {
      {fmt::format("start ({} trials)", pic.tracks.size()), plot::MarkerShape::circle, "#59a14f"},
      {"goal", plot::MarkerShape::square, "#e15759"}};
  if (failed > 0)
    view.legend.push_back({fmt::format("end of a failed trial ({}; trial: cause)", failed),
                           plot::MarkerShape::cross, "#d62728"});
  if (corridors > 0)
    view.legend.push_back({fmt::format("corridor at flight height, 1 per {:.0f} m flown ({})",
                                       corridor_spacing, corridors),
                           plot::MarkerShape::outline, "#4e79a7"});
  if (!obstacles.empty()) view.legend.push_back({obstacles, obstacle_shape, "#9a9a9a"});
  view.save((out / ("top_" + pic.id + ".svg")).string());
}

}  // namespace loong::campaign
