// Median / p99 of one RTI step (preparation + feedback) of the checked-in default solver on the
// closed-loop circle with the corridor active on 10 stages x 16 rows. Thread CPU time. The
// solver's target ISA (LOONG_BENCH_SOLVER_ISA) is set by bench/solver/CMakeLists.txt.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "airframe/airframe.hpp"
#include "loong_default_solver.h"
#include "solver/airframe_bounds.hpp"
#include "solver/rti_benchmark.hpp"

int main(int argc, char** argv) {
  int repeats = 5;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) {
      json = argv[++i];
    } else {
      repeats = std::atoi(argv[i]);
    }
  }
  const auto af = loong::airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  const auto box = loong::solver::mpcc_boxes(af);
  loong::solver::MpccSolver solver(loong_default_interface());
  loong::solver::CircleScenario scenario;  // 8 m circle, 0.6 m tube: rows active in the turns
  const auto b = loong::solver::benchmark_rti(solver, scenario, repeats, box.x_lo, box.x_hi,
                                              box.u_lo, box.u_hi);
  nlohmann::json j = b.to_json();
  j["solver_isa"] = LOONG_BENCH_SOLVER_ISA;
  std::printf("%s\n", j.dump(2).c_str());
  if (json != nullptr) std::ofstream(json) << j.dump(2) << "\n";
  return b.failures == 0 ? 0 : 1;
}
