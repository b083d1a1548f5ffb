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

namespace {

using Solver = LQP_FN(solver);

// Random QP with the real structure: PD Gauss-Newton-like Hessians, near-identity dynamics,
// boxes and corridor rows around a feasible trajectory so that a share of them is active.
void fill_random(Solver& qp, std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  LQP_FN(data)& d = qp.data;
  const int nx = LQP_NX, nu = LQP_NU, n = LQP_N;
  for (int i = 0; i < nx; ++i) d.x0[i] = n01(rng);
  for (int k = 0; k <= n; ++k) {
    double g[LQP_NZ][LQP_NZ];
    for (auto& row : g)
      for (double& v : row) v = n01(rng);
    auto h = [&](int i, int j) {
      double s = 0.0;
      for (int l = 0; l < LQP_NZ; ++l) s += g[i][l] * g[j][l];
      return s / LQP_NZ;
    };
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j <= i; ++j) d.Q[k][i][j] = h(i, j) + (i == j ? 0.05 : 0.0);
      d.q[k][i] = 2.0 * n01(rng);
    }
    if (k == n) break;
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j <= i; ++j) d.R[k][i][j] = h(nx + i, nx + j) + (i == j ? 0.3 : 0.0);
      for (int j = 0; j < nx; ++j) d.S[k][i][j] = h(nx + i, j);
      d.r[k][i] = 2.0 * n01(rng);
    }
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < nx; ++j) d.A[k][i][j] = (i == j ? 0.85 : 0.0) + 0.06 * n01(rng);
      for (int j = 0; j < nu; ++j) d.B[k][i][j] = 0.5 * n01(rng);
      d.c[k][i] = 0.1 * n01(rng);
    }
#ifdef BENCH_QP_SPARSE
    // Only the declared nonzeros of A and B may be set (the solver rejects anything else).
    static const int a_pat[][2] = LQP_A_PATTERN;
    static const int b_pat[][2] = LQP_B_PATTERN;
    double a_keep[LQP_NX][LQP_NX] = {}, b_keep[LQP_NX][LQP_NU] = {};
    for (const auto& e : a_pat) a_keep[e[0]][e[1]] = d.A[k][e[0]][e[1]];
    for (const auto& e : b_pat) b_keep[e[0]][e[1]] = d.B[k][e[0]][e[1]];
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < nx; ++j) d.A[k][i][j] = a_keep[i][j];
      for (int j = 0; j < nu; ++j) d.B[k][i][j] = b_keep[i][j];
    }
#endif
  }
  static const int idx[LQP_NBX] = LQP_IDXBX;
  double xf[LQP_N + 1][LQP_NX];
  for (int i = 0; i < nx; ++i) xf[0][i] = d.x0[i];
  for (int k = 0; k < n; ++k) {
    double uf[LQP_NU];
    for (int i = 0; i < nu; ++i) {
      uf[i] = u01(rng) - 0.5;
      d.lbu[k][i] = uf[i] - 0.05 - u01(rng);
      d.ubu[k][i] = uf[i] + 0.05 + u01(rng);
      d.mask_lbu[k][i] = d.mask_ubu[k][i] = 1;
    }
    for (int i = 0; i < nx; ++i) {
      double v = d.c[k][i];
      for (int j = 0; j < nx; ++j) v += d.A[k][i][j] * xf[k][j];
      for (int j = 0; j < nu; ++j) v += d.B[k][i][j] * uf[j];
      xf[k + 1][i] = v;
    }
  }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < LQP_NBX; ++i) {
      d.lbx[k][i] = xf[k][idx[i]] - 0.05 - u01(rng);
      d.ubx[k][i] = xf[k][idx[i]] + 0.05 + u01(rng);
      d.mask_lbx[k][i] = d.mask_ubx[k][i] = 1;
    }
  for (int k = LQP_G_FIRST; k <= LQP_G_LAST; ++k)
    for (int i = 0; i < LQP_NG; ++i) {
      double dx = 0.0;
      for (int j = 0; j < LQP_NG_COLS; ++j) {
        d.D[k - LQP_G_FIRST][i][j] = n01(rng);
        dx += d.D[k - LQP_G_FIRST][i][j] * xf[k][j];
      }
      d.d[k - LQP_G_FIRST][i] = dx - 0.5 + 1.3 * u01(rng);
      d.zl[k - LQP_G_FIRST][i] = 2.0 * u01(rng);
      d.Zl[k - LQP_G_FIRST][i] = 0.1 + 3.0 * u01(rng);
      d.mask_g[k - LQP_G_FIRST][i] = u01(rng) < 0.85 ? 1 : 0;  // some corridor rows unused
    }
}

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
      fill_random(*qp, rng);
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
