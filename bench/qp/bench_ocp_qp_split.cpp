// Where one interior-point iteration of the OCP QP solver spends its time, phase by phase, at
// the real dimensions with the quadrotor A/B pattern (cfg_bench_sparse.h). The solver source is
// compiled into this file so that its internal phases can be timed one by one on a realistic
// iterate (a random QP after a few iterations). Prints the median thread CPU time per call.
//
//   bench_ocp_qp_split [problems=50] [repeats=200]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "cfg_bench_sparse.h"
#include "ocp_qp.c"

// After the solver (it uses LQP_FN); a separate include block so that sorting keeps the order.
#include "bench_qp_random.hpp"

namespace {

using Solver = LQP_FN(solver);
volatile double g_sink = 0.0;  // keeps pure phases from being optimised away

double now_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

// Median over problems of the per-call CPU time of `phase` (repeated `repeats` times per problem).
struct Phase {
  const char* name;
  std::function<void(Solver&)> run;
  std::vector<double> us;
};

}  // namespace

int main(int argc, char** argv) {
  const int problems = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 200;
  auto qp = std::make_unique<Solver>();
  std::mt19937 rng(11);
  std::vector<Phase> phases = {
      {"residuals", [](Solver& s) { (void)lqp_compute_residuals(&s); }, {}},
      {"factorisation", [](Solver& s) { (void)lqp_factorize(&s); }, {}},
      {"riccati solve (one pass pair)",
       [](Solver& s) {
         LQP_FN(workspace)* w = &s.ws;
         lqp_riccati_solve(w, w->grad, w->e, w->Pe, w->dz, w->pi_new);
       },
       {}},
      {"newton solve (no refinement)", [](Solver& s) { lqp_newton_solve(&s, 0, 0.0); }, {}},
      {"refinement residual",
       [](Solver& s) {
         LQP_FN(workspace)* w = &s.ws;
         (void)lqp_reduced_residual(&s, w->grad, w->e, w->dz, w->pi_new);
       },
       {}},
      {"max step", [](Solver& s) { g_sink = g_sink + lqp_max_step(&s.ws); }, {}},
      {"data checks (per solve)", [](Solver& s) { g_sink = g_sink + lqp_check_data(&s.data); }, {}},
      {"setup (per solve)", [](Solver& s) { lqp_setup(&s); }, {}},
  };
  for (int p = 0; p < problems; ++p) {
    LQP_FN(init)(qp.get());
    bench_fill_random(*qp, rng);
    qp->opts.max_iter = 4;  // an iterate in the middle of a typical solve
    (void)LQP_FN(solve)(qp.get());
    lqp_setup(qp.get());
    lqp_initial_point(qp.get(), 1);
    (void)lqp_compute_residuals(qp.get());
    (void)lqp_factorize(qp.get());
    for (int i = 0; i <= LQP_N; ++i)
      for (int j = 0; j < LQP_NI; ++j)
        qp->ws.rc[i][j] = -qp->ws.m[i][j] * qp->ws.lam[i][j] * qp->ws.t[i][j];
    lqp_newton_solve(qp.get(), 0, 0.0);
    for (Phase& ph : phases) {
      const double t0 = now_us();
      for (int r = 0; r < repeats; ++r) ph.run(*qp);
      ph.us.push_back((now_us() - t0) / repeats);
    }
  }
  for (Phase& ph : phases) {
    std::sort(ph.us.begin(), ph.us.end());
    std::printf("%-34s median %7.2f us per call\n", ph.name, ph.us[ph.us.size() / 2]);
  }
  return 0;
}
