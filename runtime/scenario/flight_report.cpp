#include "scenario/flight_report.hpp"

#include <unistd.h>

#include <fmt/core.h>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "plot/atomic_file.hpp"
#include "plot/line_plot.hpp"
#include "plot/top_view_plot.hpp"
#include "scenario/failure_report.hpp"
#include "sim/cylinder_world.hpp"
#include "sim/point_cloud_world.hpp"

namespace loong::scenario {

namespace {

nlohmann::json xyz(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

// JSON has no infinity: an unbounded value (empty world clearance) is null.
nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json trial_json(int index, const TrialResult& t) {
  const TrialMetrics& m = t.metrics;
  return {{"index", index},
          {"start", xyz(t.mission.start)},
          {"yaw", t.mission.yaw},
          {"outcome", to_string(t.log.outcome)},
          {"message", t.log.message},
          {"success", m.success},
          {"flight_time", m.flight_time},
          {"path_length", m.path_length},
          {"avg_speed", m.avg_speed},
          {"peak_speed", m.peak_speed},
          {"compute_ms_mean", m.compute_ms_mean},
          {"compute_ms_p99", m.compute_ms_p99},
          {"compute_ms_max", m.compute_ms_max},
          {"mapping_ms_max", m.mapping_ms_max},
          {"cycles", m.cycles},
          {"fallback_cycles", m.fallback_cycles},
          {"min_clearance", finite_or_null(m.min_clearance)},
          {"max_thrust_ratio", m.max_thrust_ratio},
          {"max_collective", m.max_collective},
          {"max_body_rate", xyz(m.max_body_rate)},
          {"max_body_rate_ratio", m.max_body_rate_ratio},
          {"corridor_cycles", m.corridor_cycles},
          {"corridor_violations", m.corridor_violations},
          {"corridor_outside_cycles", m.corridor_violations},
          {"failure", failure_json(t)},
          {"max_corridor_excess", m.max_corridor_excess},
          {"lidar_frames", t.lidar_frames},
          {"sensed_points", t.sensed_points},
          {"wall_seconds", t.wall_seconds},
          {"cpu_seconds", t.cpu_seconds}};
}

// Obstacles in the flight's height band, thinned to one dot per 0.2 m cell (an SVG with every
// point of a 187k-point map would be tens of megabytes).
void add_obstacles(const sim::World& world, double z_lo, double z_hi, plot::TopViewPlot& view) {
  if (const auto* pc = dynamic_cast<const sim::PointCloudWorld*>(&world)) {
    std::set<std::pair<long, long>> seen;
    for (const Eigen::Vector3d& c : pc->occupied_centres()) {
      if (c.z() < z_lo || c.z() > z_hi) continue;
      if (seen.emplace(long(std::floor(c.x() / 0.2)), long(std::floor(c.y() / 0.2))).second)
        view.scatter.push_back({c.x(), c.y()});
    }
  } else if (const auto* cw = dynamic_cast<const sim::CylinderWorld*>(&world)) {
    for (const sim::Cylinder& c : cw->cylinders()) {
      if (c.z_max < z_lo || c.z_min > z_hi) continue;
      std::vector<plot::Point2> ring;
      for (int i = 0; i < 24; ++i) {
        const double a = 2.0 * M_PI * i / 24.0;
        ring.push_back(
            {c.center.x() + c.radius * std::cos(a), c.center.y() + c.radius * std::sin(a)});
      }
      view.polygons.push_back(ring);
    }
  }
}

void write_folder_contents(const std::filesystem::path& dir, const CampaignResult& r,
                           const ReportContext& ctx, const sim::World& world) {
  // Height band of the flight, for the obstacle slice.
  double z_lo = std::min(ctx.start.z(), ctx.goal.z()), z_hi = std::max(ctx.start.z(), ctx.goal.z());
  for (const TrialResult& t : r.trials)
    for (const TrialSample& s : t.log.samples) {
      z_lo = std::min(z_lo, s.position.z());
      z_hi = std::max(z_hi, s.position.z());
    }
  plot::TopViewPlot view;
  view.title = fmt::format("loong sim: {} ({}/{} successful)", ctx.world_spec, r.metrics.successes,
                           r.metrics.trials);
  view.colour_bar_label = "speed [m/s]";
  add_obstacles(world, z_lo - 0.3, z_hi + 0.3, view);
  plot::LinePlot speed, thrust;
  speed.title = "speed";
  speed.x_label = "time [s]";
  speed.y_label = "speed [m/s]";
  thrust.title = "normalised collective thrust (sum f / sum f_max)";
  thrust.x_label = "time [s]";
  thrust.y_label = "thrust / limit [-]";
  const double thrust_sum_max = ctx.collective_limit * ctx.mass;
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const TrialLog& log = r.trials[i].log;
    plot::ScalarPath path;
    plot::Series sv{.name = fmt::format("trial {} ({})", i, to_string(log.outcome))};
    plot::Series st{.name = sv.name};
    for (const TrialSample& s : log.samples) {
      path.points.push_back({s.position.x(), s.position.y()});
      path.values.push_back(s.velocity.norm());
      sv.x.push_back(s.time);
      sv.y.push_back(s.velocity.norm());
      st.x.push_back(s.time);
      st.y.push_back(s.thrust_sum / thrust_sum_max);
    }
    view.paths.push_back(std::move(path));
    speed.series.push_back(std::move(sv));
    thrust.series.push_back(std::move(st));
  }
  // The yardsticks' optimal speed profiles, for where the flight loses time against them.
  // Black and grey: the palette's first colours are the first trials'.
  const auto overlay = [&](const std::optional<LevelFlightBound>& b, const std::string& name,
                           const char* colour) {
    if (b)
      speed.series.push_back(plot::Series{.name = name, .x = b->t, .y = b->v, .colour = colour});
  };
  overlay(ctx.bound_profile, "point-mass bound (horizontal drag)", "#000000");
  overlay(ctx.body_drag_bound, "point-mass bound (body drag)", "#8c8c8c");
  // Zoom to the mission (the flown paths, start and goal, 10 % margin, at least 3 m), start and
  // goal marked, the legend inside the frame.
  {
    plot::Range2 box{ctx.start.x(), ctx.start.x(), ctx.start.y(), ctx.start.y()};
    const auto extend = [&box](double x, double y) {
      box.x_lo = std::min(box.x_lo, x), box.x_hi = std::max(box.x_hi, x);
      box.y_lo = std::min(box.y_lo, y), box.y_hi = std::max(box.y_hi, y);
    };
    extend(ctx.goal.x(), ctx.goal.y());
    for (const plot::ScalarPath& p : view.paths)
      for (const plot::Point2& q : p.points) extend(q.x, q.y);
    const double m = std::max(3.0, 0.1 * std::max(box.x_hi - box.x_lo, box.y_hi - box.y_lo));
    view.view = plot::Range2{box.x_lo - m, box.x_hi + m, box.y_lo - m, box.y_hi + m};
    view.markers.push_back({{ctx.start.x(), ctx.start.y()}, plot::MarkerShape::circle, "#59a14f"});
    view.markers.push_back({{ctx.goal.x(), ctx.goal.y()}, plot::MarkerShape::square, "#e15759"});
    view.legend = {
        {r.trials.size() > 1 ? "nominal start" : "start", plot::MarkerShape::circle, "#59a14f"},
        {"goal", plot::MarkerShape::square, "#e15759"}};
    if (!view.scatter.empty() || !view.polygons.empty())
      view.legend.push_back({fmt::format("obstacles at z {:.1f}-{:.1f} m", z_lo - 0.3, z_hi + 0.3),
                             plot::MarkerShape::circle, "#555555"});
  }
  view.save((dir / "top_view.svg").string());
  speed.save((dir / "speed.svg").string());
  thrust.save((dir / "thrust.svg").string());
  for (std::size_t i = 0; i < r.trials.size(); ++i)
    write_failure_pictures(dir.string(), static_cast<int>(i), r.trials[i], ctx, world);
  plot::write_file_atomically((dir / "summary.md").string(), summary_markdown(r, ctx));
}

}  // namespace

nlohmann::json campaign_json(const CampaignResult& r, const ReportContext& ctx) {
  const CampaignMetrics& m = r.metrics;
  nlohmann::json j;
  j["trials"] = m.trials;
  j["successes"] = m.successes;
  j["avg_speed"] = optional_json(m.avg_speed);
  j["avg_peak_speed"] = optional_json(m.avg_peak_speed);
  j["avg_flight_time"] = optional_json(m.avg_flight_time);
  j["compute_ms_mean"] = m.compute_ms_mean;
  j["compute_ms_p99"] = m.compute_ms_p99;
  j["compute_ms_max"] = m.compute_ms_max;
  j["mapping_ms_max"] = m.mapping_ms_max;
  j["min_clearance"] = finite_or_null(m.min_clearance);
  j["robot_radius"] = ctx.robot_radius;
  j["max_thrust_ratio"] = m.max_thrust_ratio;
  j["max_collective"] = m.max_collective;
  j["collective_limit"] = ctx.collective_limit;
  j["max_body_rate_ratio"] = m.max_body_rate_ratio;
  j["body_rate_limit"] = xyz(ctx.body_rate_limit);
  j["corridor_violations"] = m.corridor_violations;
  j["max_corridor_excess"] = m.max_corridor_excess;
  j["simulated_time"] = m.simulated_time;
  j["wall_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;
  j["real_time_ratio"] = r.real_time_ratio;
  j["real_time_ratio_cpu"] = r.real_time_ratio_cpu;
  j["world"] = ctx.world_spec;
  j["world_description"] = ctx.world_description;
  j["airframe"] = ctx.airframe;
  j["controller"] = ctx.controller;
  j["start"] = xyz(ctx.start);
  j["goal"] = xyz(ctx.goal);
  j["seed"] = ctx.seed;
  if (ctx.bound) {
    const PointMassBound& b = *ctx.bound;
    j["point_mass_bound"] = {{"time", b.time},
                             {"peak_speed", b.peak_speed},
                             {"accel_time", b.accel_time},
                             {"cruise_time", b.cruise_time},
                             {"brake_time", b.brake_time}};
    if (m.avg_flight_time) j["flight_time_over_bound"] = *m.avg_flight_time / b.time;
  }
  if (ctx.body_drag_bound) {
    const LevelFlightBound& b = *ctx.body_drag_bound;
    j["body_drag_bound"] = {{"time", b.time},
                            {"peak_speed", b.peak_speed},
                            {"accel_time", b.accel_time},
                            {"cruise_time", b.cruise_time},
                            {"brake_time", b.brake_time}};
    if (m.avg_flight_time) j["flight_time_over_body_drag_bound"] = *m.avg_flight_time / b.time;
  }
  j["per_trial"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.trials.size(); ++i)
    j["per_trial"].push_back(trial_json(static_cast<int>(i), r.trials[i]));
  return j;
}

std::string summary_markdown(const CampaignResult& r, const ReportContext& ctx) {
  const CampaignMetrics& m = r.metrics;
  const auto opt = [](const std::optional<double>& v, const char* unit) {
    return v ? fmt::format("{:.2f} {}", *v, unit) : std::string("n/a (no success)");
  };
  std::string s;
  s += fmt::format("# loong sim: {}\n\n", ctx.world_spec);
  s += fmt::format("- world: {}\n- airframe: {}\n- controller: {}\n", ctx.world_description,
                   ctx.airframe, ctx.controller);
  s += fmt::format("- mission: ({:.2f}, {:.2f}, {:.2f}) -> ({:.2f}, {:.2f}, {:.2f}), seed {}\n\n",
                   ctx.start.x(), ctx.start.y(), ctx.start.z(), ctx.goal.x(), ctx.goal.y(),
                   ctx.goal.z(), ctx.seed);
  s += "| metric | value |\n|---|---|\n";
  s += fmt::format("| success | {}/{} |\n", m.successes, m.trials);
  s += fmt::format("| average speed | {} |\n", opt(m.avg_speed, "m/s"));
  s += fmt::format("| average peak speed | {} |\n", opt(m.avg_peak_speed, "m/s"));
  s += fmt::format("| flight time | {} |\n", opt(m.avg_flight_time, "s"));
  s += fmt::format("| computation per cycle (mean / p99, thread CPU) | {:.3f} / {:.3f} ms |\n",
                   m.compute_ms_mean, m.compute_ms_p99);
  s += std::isfinite(m.min_clearance)
           ? fmt::format("| min obstacle clearance (robot centre; radius {:.2f} m) | {:.3f} m |\n",
                         ctx.robot_radius, m.min_clearance)
           : std::string("| min obstacle clearance | no obstacle |\n");
  s += fmt::format("| max collective thrust | {:.2f} of {:.2f} m/s^2 ({:.0f} %) |\n",
                   m.max_collective, ctx.collective_limit, 100.0 * m.max_thrust_ratio);
  s += fmt::format("| max body rate / limit | {:.0f} % |\n", 100.0 * m.max_body_rate_ratio);
  s += fmt::format("| corridor violations (max excess) | {} ({:.4f} m) |\n", m.corridor_violations,
                   m.max_corridor_excess);
  s += fmt::format("| real-time ratio (simulated / wall; / CPU) | {:.2f}; {:.2f} |\n",
                   r.real_time_ratio, r.real_time_ratio_cpu);
  if (ctx.bound) {
    s += fmt::format("| point-mass bound (rest to rest) | {:.3f} s |\n", ctx.bound->time);
    if (m.avg_flight_time)
      s += fmt::format("| flight time / bound | {:.3f} |\n", *m.avg_flight_time / ctx.bound->time);
  }
  if (ctx.body_drag_bound) {
    s += fmt::format("| point-mass bound with the body drag (rest to rest) | {:.3f} s |\n",
                     ctx.body_drag_bound->time);
    if (m.avg_flight_time)
      s += fmt::format("| flight time / body-drag bound | {:.3f} |\n",
                       *m.avg_flight_time / ctx.body_drag_bound->time);
  }
  s += "\n| trial | outcome | time [s] | avg / peak speed [m/s] | compute mean / p99 [ms] |\n";
  s += "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const TrialMetrics& t = r.trials[i].metrics;
    s += fmt::format("| {} | {} | {:.2f} | {:.2f} / {:.2f} | {:.3f} / {:.3f} |\n", i,
                     to_string(r.trials[i].log.outcome), t.flight_time, t.avg_speed, t.peak_speed,
                     t.compute_ms_mean, t.compute_ms_p99);
  }
  if (m.successes < m.trials) {
    s += "\n## Failures\n\n";
    s += fmt::format(
        "Cause rule: `ground` = contact centre <= robot radius + {:.2f} m above z = {:.2f}; "
        "`obstacle` = a sensed point within robot radius + {:.2f} m of the contact centre; "
        "`unobserved_obstacle` = none that near.\n\n",
        ctx.failure.ground_band, ctx.failure.ground_z, ctx.failure.sensed_margin);
    s += "| trial | cause | time [s] | position [m] | speed [m/s] | tilt [deg] | solver | "
         "front end | nearest sensed | corridor outside cycles | pictures |\n";
    s += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.trials.size(); ++i)
      s += failure_summary_row(static_cast<int>(i), r.trials[i]);
  }
  s += "\nPictures: `top_view.svg` (paths coloured by speed), `speed.svg`, `thrust.svg`";
  s +=
      m.successes < m.trials ? "; per failed trial `failure_<i>_{top,side,profile}.svg`.\n" : ".\n";
  return s;
}

void write_report_folder(const std::string& dir, const CampaignResult& r, const ReportContext& ctx,
                         const sim::World& world) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(fs::path(dir).lexically_normal());
  const fs::path parent = target.parent_path();
  const std::string tag = std::to_string(::getpid());
  const fs::path staging = parent / (target.filename().string() + ".partial." + tag);
  const fs::path old = parent / (target.filename().string() + ".old." + tag);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create parent folder: " + ec.message());
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec)
    throw std::runtime_error(dir + ": cannot create " + staging.string() + ": " + ec.message());
  try {
    write_folder_contents(staging, r, ctx, world);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  // Swap into place: the old folder (if any) is moved aside first, removed only afterwards.
  const bool had_old = fs::exists(target);
  if (had_old) {
    fs::rename(target, old, ec);
    if (ec) {
      fs::remove_all(staging, ec);
      throw std::runtime_error(dir + ": cannot move the existing folder aside");
    }
  }
  fs::rename(staging, target, ec);
  if (ec) {
    if (had_old) fs::rename(old, target, ec);
    fs::remove_all(staging, ec);
    throw std::runtime_error(dir + ": cannot rename the report folder into place");
  }
  if (had_old) fs::remove_all(old, ec);
}

}  // namespace loong::scenario
