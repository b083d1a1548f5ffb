// `loong corridor`: one CIRI corridor from a line seed on a point-cloud map, printed as A p <= b
// (and written as JSON with --json).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_io.hpp"
#include "commands.hpp"
#include "corridor/ciri.hpp"
#include "corridor/cloud_corridor.hpp"
#include "corridor/point_crop.hpp"
#include "corridor/segment_clearance.hpp"
#include "plot/atomic_file.hpp"
#include "sim/pcd.hpp"

namespace loong::cli {

namespace {

struct CorridorArgs {
  std::string map, from, to, json;
  double radius = 0.2;
  double margin = 5.0;
  int max_faces = 32;
};

int run_corridor(const CorridorArgs& args) {
  const Eigen::Vector3d from = parse_point(args.from, "--from");
  const Eigen::Vector3d to = parse_point(args.to, "--to");
  if (!(args.margin > 0.0)) throw std::runtime_error("--margin must be positive");
  if (!(std::isfinite(args.radius) && args.radius >= 0.0))
    throw std::runtime_error("--radius must be finite and >= 0");
  const std::vector<Eigen::Vector3d> cloud = sim::load_pcd(args.map);

  const Eigen::Vector3d lo = from.cwiseMin(to).array() - args.margin;
  const Eigen::Vector3d hi = from.cwiseMax(to).array() + args.margin;
  std::vector<Eigen::Vector3d> local;
  corridor::CorridorOptions opt;
  opt.robot_radius = args.radius;
  opt.max_faces = args.max_faces;
  corridor::CorridorBuilder builder;
  corridor::Corridor c;
  // Every map point, also those just outside the box, is at least --radius from the corridor.
  const corridor::CorridorStatus st =
      corridor::build_cloud_corridor(builder, cloud, from, to, args.margin, opt, c, local);

  fmt::print("map {}: {} points, {} in the box [{:.2f},{:.2f},{:.2f}]..[{:.2f},{:.2f},{:.2f}]\n",
             args.map, cloud.size(), local.size(), lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  fmt::print("seed clearance {:.3f} m, robot radius {:.3f} m: status {}\n",
             corridor::segment_clearance(local, from, to), args.radius, corridor::to_string(st));
  if (corridor::usable(st)) {
    fmt::print("{} faces ({} for the MPCC), {} rounds, inscribed ellipsoid volume {:.3f} m^3\n",
               c.full.size(), c.mpcc.size(), c.rounds, c.ellipsoid.volume());
    for (const corridor::Halfspace& h : c.full.faces)
      fmt::print("  {:+.6f} x {:+.6f} y {:+.6f} z <= {:+.6f}\n", h.a.x(), h.a.y(), h.a.z(), h.b);
  }

  if (!args.json.empty()) {
    nlohmann::json j = polytope_json(c.full);
    j["status"] = corridor::to_string(st);
    j["mpcc"] = polytope_json(c.mpcc);
    j["seed"] = {{from.x(), from.y(), from.z()}, {to.x(), to.y(), to.z()}};
    j["robot_radius"] = args.radius;
    j["box"] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}};
    j["points_in_box"] = local.size();
    plot::write_file_atomically(args.json, j.dump(2) + "\n");
  }
  return corridor::usable(st) ? 0 : 2;
}

}  // namespace

void register_corridor(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<CorridorArgs>();
  CLI::App* sub = app.add_subcommand("corridor", "convex corridor (A p <= b) around a line seed");
  sub->add_option("--map", args->map, "point-cloud map (ASCII PCD)")->required();
  sub->add_option("--from", args->from, "seed start X,Y,Z")->required();
  sub->add_option("--to", args->to, "seed end X,Y,Z")->required();
  sub->add_option("--radius", args->radius, "robot radius (m)")->capture_default_str();
  sub->add_option("--margin", args->margin, "local box: seed bounding box +- margin (m)")
      ->capture_default_str();
  sub->add_option("--max-faces", args->max_faces, "face budget of the MPCC rows")
      ->capture_default_str();
  sub->add_option("--json", args->json, "write A, b, status (and the MPCC rows) as JSON");
  commands.emplace_back(sub, [args] { return run_corridor(*args); });
}

}  // namespace loong::cli
