// Timing of the OCP QP interior-point solver at the real dimensions (NX=19, NU=5, N=20, 5 state
// boxes, 16 soft corridor rows on stages 1..10): cold solves of random QPs and warm-started
// solves of the QP sequence an RTI loop sees (x0 and the linear costs drift a little between
// solves). Prints median and p99 (thread CPU time) over the solves, iterations and time per
// iteration.
//
//   bench_ocp_qp [solves=2000]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <random>
#include <vector>

// BENCH_QP_SPARSE selects the instance compiled with the quadrotor A/B sparsity pattern.
extern "C" {
#ifdef BENCH_QP_SPARSE
#include "cfg_bench_sparse.h"
#else
#include "cfg_bench_real.h"
#endif
#include "ocp_qp.h"
}
#include "bench_qp_random.hpp"

namespace {

using Solver = LQP_FN(solver);

struct Sample {
  double us;
  int iter;
};

void report(const char* name, std::vector<Sample> s) {
  std::vector<double> t, per;
  double iters = 0;
  int max_iter = 0;
  for (const Sample& x : s) {
    t.push_back(x.us);
    per.push_back(x.us / std::max(1, x.iter));
    iters += x.iter;
    max_iter = std::max(max_iter, x.iter);
  }
  std::sort(t.begin(), t.end());
  std::sort(per.begin(), per.end());
  auto pct = [](const std::vector<double>& v, double p) {
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
  };
  std::printf(
      "%-34s n=%zu  CPU median %8.1f us  p99 %8.1f us  | iterations mean %.2f max %d  |"
      "  per iteration median %.2f us  p99 %.2f us\n",
      name, s.size(), pct(t, 0.5), pct(t, 0.99), iters / static_cast<double>(s.size()), max_iter,
      pct(per, 0.5), pct(per, 0.99));
}

// Thread CPU time, not wall time: on a shared, overloaded machine the wall clock mostly measures
// the scheduler. (Both are printed; the CPU-time figures are the solver's cost.)
double now_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}
double wall_us() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  const int solves = argc > 1 ? std::max(10, std::atoi(argv[1])) : 2000;
  auto qp = std::make_unique<Solver>();
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  int failures = 0;
  const double tols[2] = {1e-10, 1e-6};
  const double wall0 = wall_us();
  for (double tol : tols) {
    std::vector<Sample> cold, warm;
    for (int trial = 0; trial < solves; ++trial) {
      LQP_FN(init)(qp.get());
      qp->opts.tol_stat = qp->opts.tol_eq = qp->opts.tol_ineq = qp->opts.tol_comp = tol;
      bench_fill_random(*qp, rng);
      double t0 = now_us();
      int st = LQP_FN(solve)(qp.get());
      double t1 = now_us();
      failures += st != LQP_STATUS_SOLVED;
      cold.push_back({t1 - t0, qp->stats.iter});
      // The next RTI step: slightly moved initial state and linear costs, warm start.
      for (int i = 0; i < LQP_NX; ++i) qp->data.x0[i] += 0.01 * n01(rng);
      for (int k = 0; k < LQP_N; ++k)
        for (int i = 0; i < LQP_NU; ++i) qp->data.r[k][i] += 0.01 * n01(rng);
      qp->opts.warm_start = 1;
      t0 = now_us();
      st = LQP_FN(solve)(qp.get());
      t1 = now_us();
      failures += st != LQP_STATUS_SOLVED;
      warm.push_back({t1 - t0, qp->stats.iter});
    }
    char name[64];
    std::snprintf(name, sizeof(name), "cold solve, tol %.0e", tol);
    report(name, cold);
    std::snprintf(name, sizeof(name), "warm solve (perturbed), tol %.0e", tol);
    report(name, warm);
  }
  std::printf("sizeof(solver) = %zu bytes, failed solves: %d, wall time %.2f s\n", sizeof(Solver),
              failures, 1e-6 * (wall_us() - wall0));
  return failures == 0 ? 0 : 1;
}
