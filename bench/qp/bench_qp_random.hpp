// Random QP instance at the real dimensions, shared by the QP benchmarks: PD Gauss-Newton-like
// Hessians, near-identity dynamics (restricted to LQP_A/B_PATTERN when defined), boxes and
// corridor rows around a feasible trajectory so that a share of them is active.
// Include after the solver header; defines bench_fill_random(LQP_FN(solver)&, rng).
#pragma once
#include <random>

namespace {

void bench_fill_random(LQP_FN(solver) & qp, std::mt19937& rng) {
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
#if defined(LQP_A_PATTERN) && defined(LQP_B_PATTERN)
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

}  // namespace
