// `loong plan`: one front-end cycle on a point-cloud map (A*, shortening, corridors, waypoints,
// time allocation, MINCO, MPCC reference); summary, JSON and an SVG top view.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"
#include "cli_io.hpp"
#include "commands.hpp"
#include "config/closed_loop_config.hpp"
#include "config/frontend_config_json.hpp"
#include "config/runtime_config.hpp"
#include "frontend/front_end.hpp"
#include "frontend/polytope_slice.hpp"
#include "loong/mapping/path_shortening.hpp"
#include "plot/atomic_file.hpp"
#include "plot/top_view_plot.hpp"
#include "shipped_files.hpp"
#include "sim/pcd.hpp"

namespace loong::cli {

namespace {

struct PlanArgs {
  std::string map, from, to, json, report, airframe;
  double window = config::FrontEndSettings{}.window;  // the runtime config's, unless given
  double band = 0.5;  // half-height of the map slice drawn in the top view [m]
  std::string weights = timealloc_weights_path();  // the shipped time-allocation MLP
  bool heuristic = false;
  std::string config;              // --config (empty: the built-in defaults)
  config::RuntimeConfig settings;  // the file's, with the flags given applied (resolve_settings)
};

// The runtime config the plan uses: the file's, then the flags given (flags win). --heuristic
// and --weights choose the time allocation (heuristic / the MLP in that file).
void resolve_settings(PlanArgs& args, const CLI::App& sub) {
  if (!args.config.empty()) args.settings = config::load_runtime_config(args.config);
  config::FrontEndSettings& f = args.settings.frontend;
  if (sub.count("--window") > 0)
    f.window = args.window;
  else
    args.window = f.window;
  if (args.heuristic)
    f.time_allocation = config::TimeAllocation::heuristic;
  else if (sub.count("--weights") > 0)
    f.time_allocation = config::TimeAllocation::mlp;
}

nlohmann::json xyz(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

nlohmann::json plan_json(const frontend::FrontEndResult& r) {
  const frontend::FrontEndPlan& p = *r.plan;
  nlohmann::json j;
  j["status"] = frontend::to_string(r.status);
  j["braking"] = p.braking;
  j["astar_status"] = mapping::toString(r.astar_status);
  j["time_allocation"] = frontend::to_string(r.allocation);
  for (const char* k : {"astar_path", "path", "waypoints", "corridors", "samples", "stages"})
    j[k] = nlohmann::json::array();
  for (const auto& v : p.astar_path) j["astar_path"].push_back(xyz(v));
  for (const auto& v : p.path) j["path"].push_back(xyz(v));
  for (int i = 0; i < p.num_segments; ++i)
    j["corridors"].push_back(polytope_json(p.corridors[i].full));
  if (p.num_segments > 0) {
    for (int i = 0; i <= p.num_segments; ++i) j["waypoints"].push_back(xyz(p.waypoints.col(i)));
    j["durations"] = std::vector<double>(p.durations.data(), p.durations.data() + p.num_segments);
  }
  const double T = p.trajectory.total_duration();
  for (int k = 0; k <= 200; ++k) {
    const double t = T * k / 200.0;
    j["samples"].push_back(
        {{"t", t}, {"p", xyz(p.trajectory.position(t))}, {"v", xyz(p.trajectory.velocity(t))}});
  }
  for (const auto& s : p.stages)
    j["stages"].push_back(
        {{"theta", s.theta}, {"p_d", xyz(s.position)}, {"tangent", xyz(s.tangent)}});
  j["local_corridor"] = polytope_json(p.local_corridor.mpcc);
  j["p_G"] = xyz(p.p_G);
  const frontend::FrontEndTimings& t = r.timings;
  j["timings_cpu_ms"] = {{"astar", t.astar_ms},           {"shorten", t.shorten_ms},
                         {"corridors", t.corridors_ms},   {"waypoints", t.waypoints_ms},
                         {"allocation", t.allocation_ms}, {"minco", t.minco_ms},
                         {"reference", t.reference_ms},   {"total", t.total_ms}};
  return j;
}

std::vector<plot::Point2> to_points(const std::vector<Eigen::Vector3d>& v) {
  std::vector<plot::Point2> out;
  for (const auto& p : v) out.push_back({p.x(), p.y()});
  return out;
}

void write_report(const std::string& dir, const std::vector<Eigen::Vector3d>& cloud,
                  const frontend::FrontEndResult& r, double z0, double band) {
  const frontend::FrontEndPlan& p = *r.plan;
  std::filesystem::create_directories(dir);
  plot::TopViewPlot view;
  view.title =
      fmt::format("loong plan: {} (z = {:.2f} m slice)", frontend::to_string(r.status), z0);
  view.colour_bar_label = "speed [m/s]";
  Eigen::Vector2d lo(p.p_c.x(), p.p_c.y()), hi = lo;
  for (const auto& v : p.astar_path) {
    lo = lo.cwiseMin(v.head<2>());
    hi = hi.cwiseMax(v.head<2>());
  }
  lo.array() -= 4.0;
  hi.array() += 4.0;
  for (const auto& q : cloud)
    if (std::abs(q.z() - z0) <= band && (q.head<2>().array() >= lo.array()).all() &&
        (q.head<2>().array() <= hi.array()).all())
      view.scatter.push_back({q.x(), q.y()});
  for (int i = 0; i < p.num_segments; ++i) {
    const Eigen::Vector2d c = 0.5 * (p.path[i] + p.path[i + 1]).head<2>();
    const auto slice = frontend::slice_polytope(p.corridors[i].full, z0, c, 50.0);
    if (slice.size() < 3) continue;
    std::vector<plot::Point2> poly;
    for (const auto& v : slice) poly.push_back({v.x(), v.y()});
    view.polygons.push_back(poly);
  }
  // The polynomial coloured by speed; A* and shortened paths as constant-speed (0) lines, and the
  // waypoints as 0.15 m diamonds, since the plot has one colour scale.
  plot::ScalarPath poly_path;
  const double T = p.trajectory.total_duration();
  for (int k = 0; k <= 400; ++k) {
    const double t = T * k / 400.0;
    const Eigen::Vector3d q = p.trajectory.position(t);
    poly_path.points.push_back({q.x(), q.y()});
    poly_path.values.push_back(p.trajectory.velocity(t).norm());
  }
  view.paths.push_back(poly_path);
  for (const auto* line : {&p.astar_path, &p.path}) {
    if (line->size() < 2) continue;
    plot::ScalarPath sp;
    sp.points = to_points(*line);
    sp.values.assign(sp.points.size(), 0.0);
    view.paths.push_back(sp);
  }
  for (int i = 0; i <= p.num_segments && p.num_segments > 0; ++i) {
    const Eigen::Vector3d w = p.waypoints.col(i);
    const double d = 0.15;
    view.polygons.push_back(
        {{w.x() + d, w.y()}, {w.x(), w.y() + d}, {w.x() - d, w.y()}, {w.x(), w.y() - d}});
  }
  view.save((std::filesystem::path(dir) / "plan_top_view.svg").string());
}

int run_plan(const PlanArgs& args) {
  const Eigen::Vector3d from = parse_point(args.from, "--from");
  const Eigen::Vector3d to = parse_point(args.to, "--to");
  if (!(args.window > 1.0)) throw std::runtime_error("--window must be larger than 1 m");
  // The front end `loong sim --reference frontend` flies with this runtime config and airframe
  // (the same function builds both): corridor radius, map inflation, window, flight band, time
  // allocation and the solver's horizon and corridor rows.
  const airframe::Airframe af =
      airframe::load_airframe(args.airframe.empty() ? default_airframe_path() : args.airframe);
  const scenario::FrontEndReferenceConfig fc =
      config::frontend_config(args.settings, config::shape_of(af), args.weights);
  for (const auto& [what, p] : {std::pair{"--from", from}, std::pair{"--to", to}})
    if (p.z() < fc.z_min || p.z() > fc.z_max)
      throw std::runtime_error(fmt::format("{}: z = {} is outside the flight band [{}, {}]", what,
                                           p.z(), fc.z_min, fc.z_max));
  const std::vector<Eigen::Vector3d> cloud = sim::load_pcd(args.map);

  mapping::SlidingVoxelMap map(scenario::frontend_map_window(fc),
                               config::frontend_map_centre(fc, from));
  const mapping::InsertStats ins = map.insert(cloud);
  frontend::FrontEnd fe(map, fc.front_end);
  frontend::FrontEndInput in;
  in.position = from;
  in.goal = to;
  const frontend::FrontEndResult r = fe.cycle(in);
  const frontend::FrontEndPlan& p = *r.plan;

  fmt::print("map {}: {} points, {} in the {:.0f} m window ({} voxels occupied)\n", args.map,
             cloud.size(), ins.inserted, args.window, map.occupiedCount());
  fmt::print("status: {} (A*: {}, {} expansions){}\n", frontend::to_string(r.status),
             mapping::toString(r.astar_status), r.astar_expansions,
             r.holding_previous ? ", holding previous plan" : (p.braking ? ", braking plan" : ""));
  fmt::print(
      "A* path {:.2f} m ({} voxels), shortened {:.2f} m, {} corridors, {} waypoint fallbacks\n",
      mapping::polylineLength(p.astar_path), p.astar_path.size(), mapping::polylineLength(p.path),
      p.num_segments, p.waypoint_fallbacks);
  fmt::print("trajectory duration {:.3f} s (time allocation: {}), local corridor {} faces ({})\n",
             p.braking ? 0.0 : p.trajectory.total_duration(), frontend::to_string(r.allocation),
             p.local_corridor.mpcc.size(), corridor::to_string(p.local_corridor_status));
  const frontend::FrontEndTimings& t = r.timings;
  fmt::print(
      "CPU ms: A* {:.3f}, shorten {:.3f}, corridors {:.3f}, waypoints {:.3f}, allocation {:.3f}, "
      "MINCO {:.3f}, reference {:.3f}, total {:.3f}\n",
      t.astar_ms, t.shorten_ms, t.corridors_ms, t.waypoints_ms, t.allocation_ms, t.minco_ms,
      t.reference_ms, t.total_ms);

  if (!args.json.empty()) {
    nlohmann::json j = plan_json(r);
    j["frontend_config"] = config::frontend_config_json(fc);
    plot::write_file_atomically(args.json, j.dump(2) + "\n");
  }
  if (!args.report.empty()) write_report(args.report, cloud, r, from.z(), args.band);
  return r.status == frontend::FrontEndStatus::kOk ? 0 : 2;
}

}  // namespace

void register_plan(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "one planning front-end cycle on a point-cloud map");
  sub->add_option("--map", args->map, "point-cloud map (PCD)")->required();
  sub->add_option("--from", args->from, "start position X,Y,Z")->required();
  sub->add_option("--to", args->to, "goal X,Y,Z")->required();
  sub->add_option("--window", args->window, "sliding map window edge (m; default: the config's)")
      ->capture_default_str();
  sub->add_option("--json", args->json, "write path, corridors, waypoints, polynomial as JSON");
  sub->add_option("--report", args->report, "directory for the SVG top view");
  sub->add_option("--weights", args->weights,
                  "time-allocation MLP weights; given: the MLP (else the config's "
                  "frontend.time_allocation, heuristic by default, as `loong sim`)")
      ->capture_default_str();
  sub->add_flag("--heuristic", args->heuristic, "heuristic time allocation, whatever the config");
  sub->add_option("--airframe", args->airframe,
                  "airframe whose solver the plan feeds (default: airframes/default.yaml)");
  sub->add_option("--config", args->config,
                  "runtime configuration (YAML, as `loong sim --config`); the flags given "
                  "override it");
  commands.emplace_back(sub, [args, sub] {
    resolve_settings(*args, *sub);
    return run_plan(*args);
  });
}

}  // namespace loong::cli
