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

void write_row_picture(const fs::path& out, const RowPicture& pic) {
  plot::TopViewPlot view;
  view.title = pic.title;
  view.colour_bar_label = "speed [m/s]";
  const double inf = std::numeric_limits<double>::infinity();
  plot::Range2 box{inf, -inf, inf, -inf};
  double z_lo = inf, z_hi = -inf;
  const auto extend = [&](double x, double y) {
    box.x_lo = std::min(box.x_lo, x), box.x_hi = std::max(box.x_hi, x);
    box.y_lo = std::min(box.y_lo, y), box.y_hi = std::max(box.y_hi, y);
  };
  int failed = 0;
  for (const TrialTrack& t : pic.tracks) {
    extend(t.start.x(), t.start.y());
    extend(t.goal.x(), t.goal.y());
    plot::ScalarPath path;
    for (const Eigen::Vector4d& p : t.points) {
      path.points.push_back({p.x(), p.y()});
      path.values.push_back(p[3]);
      extend(p.x(), p.y());
      z_lo = std::min(z_lo, p.z());
      z_hi = std::max(z_hi, p.z());
    }
    if (path.points.size() >= 2) view.paths.push_back(std::move(path));
    // The trial's own start (perturbed starts differ from the nominal one).
    const Eigen::Vector2d s0 =
        t.points.empty() ? t.start : Eigen::Vector2d(t.points.front().x(), t.points.front().y());
    view.markers.push_back({{s0.x(), s0.y()}, plot::MarkerShape::circle, "#59a14f"});
    view.markers.push_back({{t.goal.x(), t.goal.y()}, plot::MarkerShape::square, "#e15759"});
    if (!t.success && !t.points.empty()) {
      view.markers.push_back(
          {{t.points.back().x(), t.points.back().y()}, plot::MarkerShape::cross, "#000000"});
      ++failed;
    }
  }
  if (box.x_lo <= box.x_hi) {
    // Zoom to the missions: their bounding box and a margin of 10 % (at least 3 m).
    const double m = std::max(3.0, 0.1 * std::max(box.x_hi - box.x_lo, box.y_hi - box.y_lo));
    box = {box.x_lo - m, box.x_hi + m, box.y_lo - m, box.y_hi + m};
    view.view = box;
    view.fit_width = true;
  }
  std::string obstacles;
  (void)z_lo;
  (void)z_hi;
  if (pic.worlds.size() == 1) {
    // The obstacles of the flight band, one dot per 0.2 m cell.
    const std::unique_ptr<sim::World> world = sim::make_world(pic.worlds.front());
    const double lo = pic.z_lo, hi = pic.z_hi;
    if (const auto* pc = dynamic_cast<const sim::PointCloudWorld*>(world.get())) {
      std::set<std::pair<long, long>> seen;
      for (const Eigen::Vector3d& c : pc->occupied_centres()) {
        if (c.z() < lo || c.z() > hi || c.x() < box.x_lo || c.x() > box.x_hi || c.y() < box.y_lo ||
            c.y() > box.y_hi)
          continue;
        if (seen.emplace(long(std::floor(c.x() / 0.2)), long(std::floor(c.y() / 0.2))).second)
          view.scatter.push_back({c.x(), c.y()});
      }
    } else if (const auto* cw = dynamic_cast<const sim::CylinderWorld*>(world.get())) {
      for (const sim::Cylinder& c : cw->cylinders()) {
        if (c.z_max < lo || c.z_min > hi) continue;
        std::vector<plot::Point2> ring;
        for (int i = 0; i < 24; ++i) {
          const double a = 2.0 * M_PI * i / 24.0;
          ring.push_back(
              {c.center.x() + c.radius * std::cos(a), c.center.y() + c.radius * std::sin(a)});
        }
        view.polygons.push_back(std::move(ring));
      }
    }
    if (!view.scatter.empty() || !view.polygons.empty())
      obstacles = fmt::format("obstacles at z {:.1f}-{:.1f} m", lo, hi);
  } else if (pic.worlds.size() > 1) {
    view.title += " (a world per trial: no obstacles drawn)";
  }
  view.legend = {
      {fmt::format("start ({} trials)", pic.tracks.size()), plot::MarkerShape::circle, "#59a14f"},
      {"goal", plot::MarkerShape::square, "#e15759"}};
  if (failed > 0)
    view.legend.push_back(
        {fmt::format("end of a failed trial ({})", failed), plot::MarkerShape::cross, "#000000"});
  if (!obstacles.empty()) view.legend.push_back({obstacles, plot::MarkerShape::circle, "#555555"});
  view.save((out / ("top_" + pic.id + ".svg")).string());
}

}  // namespace loong::campaign
