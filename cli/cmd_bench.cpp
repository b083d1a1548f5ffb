// `loong bench`: timing modes, one function each. `--frontend` runs the planning front end along
// the map's mission (frontend/mission_bench.hpp) and reports thread-CPU medians / p99 per module.
// `--airframe F` times one RTI step of that airframe's generated solver (run_solver_bench).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"
#include "commands.hpp"
#include "frontend/mission_bench.hpp"
#include "plot/atomic_file.hpp"
#include "shipped_files.hpp"
#include "sim/pcd.hpp"
#include "solver/airframe_bounds.hpp"
#include "solver/mpcc_solver.hpp"
#include "solver/rti_benchmark.hpp"

namespace loong::cli {

namespace {

struct BenchArgs {
  bool frontend = false;
  std::string airframe;
  int repeats = 5;
  std::string map, json;
  std::string weights = timealloc_weights_path();  // the shipped MLP
  bool heuristic = false;
  bool native = false;  // --airframe: compile the solver for this machine's ISA
  std::string record;   // --airframe: write the QPs of the first closed-loop run to this folder
};

int run_frontend_bench(const BenchArgs& a) {
  if (a.map.empty()) throw std::runtime_error("--frontend needs --map PATH.pcd");
  const std::vector<Eigen::Vector3d> cloud = sim::load_pcd(a.map);
  if (a.repeats < 1) throw std::runtime_error("--repeats must be at least 1");
  frontend::MissionBenchOptions opt;
  opt.passes = a.repeats;
  if (!a.heuristic) opt.config.time_allocation_weights = a.weights;
  const frontend::MissionBenchTimes t = frontend::run_mission_bench(cloud, opt);

  using frontend::percentile;
  fmt::print("front end along ({:.0f},{:.0f},{:.1f}) -> ({:.0f},{:.0f},{:.1f}) on {}\n",
             opt.start.x(), opt.start.y(), opt.start.z(), opt.goal.x(), opt.goal.y(), opt.goal.z(),
             a.map);
  fmt::print(
      "{} cycles ({} passes after {} warm-up), {} planned ok, time allocation: {} ({} MLP)\n",
      t.cycles, t.passes, opt.warmup_passes, t.planned_ok,
      a.heuristic ? "heuristic" : "MLP " + a.weights, t.mlp_allocations);
  fmt::print("thread CPU ms        median      p99\n");
  const std::pair<const char*, const std::vector<double>*> rows[] = {
      {"astar", &t.astar},         {"corridors", &t.corridors},
      {"waypoints", &t.waypoints}, {"minco_alloc", &t.minco_alloc},
      {"reference", &t.reference}, {"frontend", &t.total}};
  nlohmann::json j = {{"cycles", t.cycles},
                      {"passes", t.passes},
                      {"warmup_passes", opt.warmup_passes},
                      {"planned_ok", t.planned_ok},
                      {"mlp_allocations", t.mlp_allocations},
                      {"time_allocation", a.heuristic ? "heuristic" : "mlp"},
                      {"timing", "thread CPU time"}};
  for (const auto& [name, v] : rows) {
    fmt::print("  {:<14} {:9.3f} {:9.3f}\n", name, percentile(*v, 0.5), percentile(*v, 0.99));
    j[std::string(name) + "_median_ms"] = percentile(*v, 0.5);
    j[std::string(name) + "_p99_ms"] = percentile(*v, 0.99);
  }
  if (!a.json.empty()) {
    plot::write_file_atomically(a.json, j.dump(2) + "\n");
  }
  return t.planned_ok > 0 ? 0 : 2;
}

// The generated solver of the airframe (generated, compiled -O3 and loaded at run time) on the
// closed-loop circle with the corridor active (runtime/solver/rti_benchmark.hpp).
int run_solver_bench(const BenchArgs& a) {
  const airframe::Airframe af = airframe::load_airframe(a.airframe);
  // Baseline ISA by default (what an embedder's generic x86-64 build runs; the QP still picks
  // its AVX2+FMA kernel at run time); --native: -march=native, like a solver built on and for
  // this machine (the HPIPM reference numbers are such a build).
  const std::string arch = a.native ? "-march=native" : "";
  solver::MpccSolver s = solver::MpccSolver::from_airframe(a.airframe, {}, arch);
  const solver::MpccBoxes box = solver::mpcc_boxes(af);
  const solver::CircleScenario scenario;
  // The untimed warm-up run is the first: its QPs are the recorded sequence (bench_qp_replay).
  if (!a.record.empty())
    s.record_qps(a.record, solver::QpRecordMode::kAll, static_cast<int>(scenario.steps));
  const solver::RtiBenchmark b =
      solver::benchmark_rti(s, scenario, a.repeats, box.x_lo, box.x_hi, box.u_lo, box.u_hi);
  nlohmann::json j = b.to_json();
  j["airframe"] = af.params.name;
  j["solver_isa"] = a.native ? "native (-march=native)" : "baseline";
  j["nx"] = s.nx();
  j["nu"] = s.nu();
  j["horizon"] = s.horizon();
  j["corridor_stages"] = s.iface().corridor_last - s.iface().g_first + 1;
  j["corridor_rows"] = s.iface().ng;
  j["workload"] = fmt::format("closed-loop circle r = {} m, {} cycles x {} runs, tube {} m",
                              scenario.radius, scenario.steps, a.repeats, scenario.tube_half_width);
  std::cout << fmt::format(
      "{} ({} ISA): RTI step median {:.3f} ms, p99 {:.3f} ms (preparation {:.3f} ms, feedback "
      "{:.3f} ms); "
      "QP iterations median {:.0f} (p99 {:.0f}), {:.1f} us per QP iteration; {} failures\n",
      af.params.name, a.native ? "native" : "baseline", b.rti_median_ms, b.rti_p99_ms,
      b.prep_median_ms, b.feedback_median_ms, b.qp_iterations_median, b.qp_iterations_p99,
      1e3 * b.qp_ms_per_iteration, b.failures);
  if (!a.json.empty()) {
    plot::write_file_atomically(a.json, j.dump(2) + "\n");
  }
  return b.failures == 0 ? 0 : 2;
}

int run_bench(const BenchArgs& a) {
  if (a.frontend) return run_frontend_bench(a);
  if (!a.airframe.empty()) return run_solver_bench(a);
  throw std::runtime_error("choose a bench mode: --frontend --map PATH.pcd, or --airframe F");
}

}  // namespace

void register_bench(CLI::App& app, CommandList& commands) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench", "timings (thread CPU: median and p99)");
  sub->add_flag("--frontend", a->frontend, "planning front end along the map's mission");
  sub->add_option("--airframe", a->airframe,
                  "generated SQP-RTI solver of this airframe: one RTI step on a closed loop");
  sub->add_option("--repeats", a->repeats,
                  "closed-loop runs for --airframe; collected mission passes for --frontend (after "
                  "one warm-up pass)")
      ->capture_default_str();
  sub->add_flag("--native", a->native,
                "--airframe: compile the solver with -march=native (this machine's ISA)");
  sub->add_option("--record", a->record,
                  "--airframe: write the QPs of the first closed-loop run (the untimed warm-up) to "
                  "this folder, one .lqp file each (runtime/solver/qp_record.hpp)");
  sub->add_option("--map", a->map, "point-cloud map (PCD) for --frontend");
  sub->add_option("--json", a->json, "write the medians / p99 as JSON");
  sub->add_option("--weights", a->weights, "time-allocation MLP weights")->capture_default_str();
  sub->add_flag("--heuristic", a->heuristic, "heuristic time allocation instead of the MLP");
  commands.emplace_back(sub, [a] { return run_bench(*a); });
}

}  // namespace loong::cli
