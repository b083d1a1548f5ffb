// bench_frontend MAP [--json OUT]: walks the SUPER mission (0,-50,1.5) -> (0,50,1.5) in 1 m
// steps; at each step the sliding map is recentred and fed the map points in its window, then one
// front-end cycle runs (trajectory reuse: p_G of the previous plan). Prints median / p99 thread
// CPU time per module (the machine is shared; wall time would measure the other users).
#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontend/front_end.hpp"
#include "sim/pcd.hpp"

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || (argc != 2 && !(argc == 4 && std::strcmp(argv[2], "--json") == 0))) {
    std::cerr << "usage: bench_frontend MAP.pcd [--json OUT]\n";
    return 1;
  }
  try {
    using namespace loong;
    const std::vector<Eigen::Vector3d> cloud = sim::load_pcd(argv[1]);
    mapping::LocalMapConfig mcfg;
    mcfg.inflation_radius = 0.4;  // robot radius 0.2 + resolution * sqrt(3)
    const Eigen::Vector3d start(0.0, -50.0, 1.5), goal(0.0, 50.0, 1.5);
    mapping::SlidingVoxelMap map(mcfg, start);
    frontend::FrontEndConfig cfg;
    frontend::FrontEnd fe(map, cfg);

    // Module groups as reported: A*+shortening, corridors, waypoints, MINCO+allocation, total.
    std::vector<double> astar, corridors, waypoints, minco, reference, total;
    int ok = 0, cycles = 0;
    std::optional<Eigen::Vector3d> p_G;
    for (double y = start.y(); y <= goal.y() - 1.0; y += 1.0) {
      const Eigen::Vector3d p(0.0, y, 1.5);
      map.recenter(p);
      map.insert(cloud);  // points outside the window are counted and skipped
      frontend::FrontEndInput in;
      in.position = p;
      in.goal = goal;
      in.previous_p_G = p_G;
      const frontend::FrontEndResult r = fe.cycle(in);
      ++cycles;
      if (r.status == frontend::FrontEndStatus::kOk && !r.plan->braking) {
        ++ok;
        // Reuse only a p_G ahead of the next position (the walk does not follow the plan).
        p_G =
            r.plan->p_G.y() > y + 1.0 ? std::optional<Eigen::Vector3d>(r.plan->p_G) : std::nullopt;
      } else {
        p_G.reset();
      }
      const frontend::FrontEndTimings& t = r.timings;
      astar.push_back(t.astar_ms + t.shorten_ms);
      corridors.push_back(t.corridors_ms);
      waypoints.push_back(t.waypoints_ms);
      minco.push_back(t.allocation_ms + t.minco_ms);
      reference.push_back(t.reference_ms);
      total.push_back(t.total_ms);
    }
    fmt::print("{} cycles, {} planned ok; thread CPU ms  median  p99\n", cycles, ok);
    const auto row = [](const char* name, const std::vector<double>& v) {
      fmt::print("  {:<18} {:8.3f} {:8.3f}\n", name, percentile(v, 0.5), percentile(v, 0.99));
    };
    row("A*+shortening", astar);
    row("corridors", corridors);
    row("waypoints", waypoints);
    row("MINCO+allocation", minco);
    row("reference", reference);
    row("total", total);
    if (argc == 4) {
      nlohmann::json j = {{"cycles", cycles},
                          {"planned_ok", ok},
                          {"frontend_median_ms", percentile(total, 0.5)},
                          {"frontend_p99_ms", percentile(total, 0.99)},
                          {"astar_shortening_median_ms", percentile(astar, 0.5)},
                          {"corridors_median_ms", percentile(corridors, 0.5)},
                          {"waypoints_median_ms", percentile(waypoints, 0.5)},
                          {"minco_allocation_median_ms", percentile(minco, 0.5)},
                          {"reference_median_ms", percentile(reference, 0.5)},
                          {"timing", "thread CPU time"}};
      std::ofstream out(argv[3]);
      if (!out) throw std::runtime_error(std::string("cannot write '") + argv[3] + "'");
      out << j.dump(2) << "\n";
    }
    return ok > 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_frontend: error: " << e.what() << "\n";
    return 1;
  }
}
