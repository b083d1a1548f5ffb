// bench_frontend MAP [--json OUT] [--weights FILE]: the front end along the SUPER mission
// (0,-50,1.5) -> (0,50,1.5) in 1 m steps, 5 passes after a warm-up (frontend/mission_bench.hpp).
// Prints median / p99 thread
// CPU time per module (the machine is shared; wall time would measure the other users). With
// --weights the time allocation uses that MLP (heuristic fallback), else the heuristic;
// --no-corridor-reuse builds every corridor afresh.
#include <fmt/core.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontend/mission_bench.hpp"
#include "sim/pcd.hpp"

int main(int argc, char** argv) {
  std::string map, json, weights;
  bool no_reuse = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) {
      json = argv[++i];
    } else if (std::strcmp(argv[i], "--no-corridor-reuse") == 0) {
      no_reuse = true;
    } else if (std::strcmp(argv[i], "--weights") == 0 && i + 1 < argc) {
      weights = argv[++i];
    } else if (map.empty() && argv[i][0] != '-') {
      map = argv[i];
    } else {
      map.clear();
      break;
    }
  }
  if (map.empty()) {
    std::cerr << "usage: bench_frontend MAP.pcd [--json OUT] [--weights FILE] "
                 "[--no-corridor-reuse]\n";
    return 1;
  }
  try {
    using namespace loong::frontend;
    const std::vector<Eigen::Vector3d> cloud = loong::sim::load_pcd(map);
    MissionBenchOptions opt;
    opt.config.time_allocation_weights = weights;
    if (no_reuse) opt.config.corridor_reuse = false;
    const MissionBenchTimes t = run_mission_bench(cloud, opt);
    const double per_plan = t.planned_ok > 0 ? 1.0 / t.planned_ok : 0.0;
    fmt::print(
        "{} cycles ({} passes after {} warm-up), {} planned ok ({} MLP allocations, {:.1f} "
        "segments and {:.1f} reused corridors per plan)\n",
        t.cycles, t.passes, opt.warmup_passes, t.planned_ok, t.mlp_allocations,
        t.segments * per_plan, t.reused_corridors * per_plan);
    fmt::print("thread CPU ms          median      p99\n");
    const auto row = [](const char* name, const std::vector<double>& v) {
      fmt::print("  {:<18} {:8.3f} {:8.3f}\n", name, percentile(v, 0.5), percentile(v, 0.99));
    };
    row("A*+shortening", t.astar);
    row("corridors", t.corridors);
    row("waypoints", t.waypoints);
    row("MINCO+allocation", t.minco_alloc);
    row("reference", t.reference);
    row("total", t.total);
    if (!json.empty()) {
      nlohmann::json j = {{"cycles", t.cycles},
                          {"planned_ok", t.planned_ok},
                          {"frontend_median_ms", percentile(t.total, 0.5)},
                          {"frontend_p99_ms", percentile(t.total, 0.99)},
                          {"timing", "thread CPU time"}};
      std::ofstream out(json);
      if (!out) throw std::runtime_error("cannot write '" + json + "'");
      out << j.dump(2) << "\n";
    }
    return t.planned_ok > 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_frontend: error: " << e.what() << "\n";
    return 1;
  }
}
