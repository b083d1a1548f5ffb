// General rows lg <= Cg x + Dg u <= ug (hard or soft) of the structured QP (cfg_gen.h):
//  * random QPs with rows on every stage: the solution is checked against the KKT conditions
//    evaluated here from the problem data (stationarity with the rows' multipliers, dynamics,
//    feasibility with slacks, slack stationarity, complementarity, signs). For a convex QP a KKT
//    point is its minimum, so this is an oracle independent of the solver's algebra;
//  * a hard row Cg = e_i equals the box on x[i] (the long-tested box path) and a row Dg = e_0
//    equals the box on u[0]: the same QP written both ways has the same solution;
//  * a soft row whose bounds no point can meet: the slacks carry the violation at the L1 cost;
//  * an entry outside LQP_GEN_ZCOLS is rejected (LQP_STATUS_INVALID_DATA), NaN in a disabled
//    row is never read;
//  * a QP recorded with its rows (runtime/solver/qp_record.hpp, format version 2) replays to the
//    same status, iterations and solution, and the rows it carries are ones that bind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "cfg_gen.h"
#include "ocp_qp.h"
#include "solver/qp_record.hpp"

namespace {

using Qp = qp_gen_solver;
constexpr int NX = LQP_NX, NU = LQP_NU, N = LQP_N, NGEN = LQP_NGEN;
constexpr int kSkippedCol = 1;  // z column (u[1]) outside LQP_GEN_ZCOLS

std::unique_ptr<Qp> make_qp() {
  auto qp = std::make_unique<Qp>();
  qp_gen_init(qp.get());
  return qp;
}

// Random convex stage costs, dynamics, wide input boxes and general rows built around a random
// feasible trajectory (hard rows are then feasible); linear costs push some rows active.
void random_qp(Qp& qp, std::mt19937& rng, bool with_soft) {
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  auto& d = qp.data;
  double xs[N + 1][NX], us[N][NU];
  for (int i = 0; i < NX; ++i) d.x0[i] = xs[0][i] = U(rng);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j < NX; ++j) d.A[k][i][j] = (i == j ? 1.0 : 0.0) + 0.2 * U(rng);
      for (int j = 0; j < NU; ++j) d.B[k][i][j] = 0.5 * U(rng);
      d.c[k][i] = 0.1 * U(rng);
    }
    for (int j = 0; j < NU; ++j) {
      us[k][j] = U(rng);
      d.lbu[k][j] = -3.0;
      d.ubu[k][j] = 3.0;
      d.mask_lbu[k][j] = d.mask_ubu[k][j] = 1;
      d.r[k][j] = 3.0 * U(rng);
    }
    for (int i = 0; i < NX; ++i) {
      xs[k + 1][i] = d.c[k][i];
      for (int j = 0; j < NX; ++j) xs[k + 1][i] += d.A[k][i][j] * xs[k][j];
      for (int j = 0; j < NU; ++j) xs[k + 1][i] += d.B[k][i][j] * us[k][j];
    }
    for (int i = 0; i < NU; ++i)
      for (int j = 0; j <= i; ++j) d.R[k][i][j] = (i == j ? 1.0 : 0.1 * U(rng));
    for (int i = 0; i < NU; ++i)
      for (int j = 0; j < NX; ++j) d.S[k][i][j] = 0.1 * U(rng);
  }
  for (int k = 1; k <= N; ++k) {
    for (int i = 0; i < NX; ++i) {
      for (int j = 0; j <= i; ++j) d.Q[k][i][j] = (i == j ? 1.0 : 0.1 * U(rng));
      d.q[k][i] = 5.0 * U(rng);
    }
  }
  for (int k = 0; k <= N; ++k)
    for (int r = 0; r < NGEN; ++r) {
      double v = 0.0;
      for (int j = 0; j < NX; ++j) {
        d.Cg[k][r][j] = U(rng);
        v += d.Cg[k][r][j] * xs[k][j];
      }
      for (int j = 0; j < NU; ++j) {
        d.Dg[k][r][j] = (k < N && j != kSkippedCol) ? U(rng) : 0.0;
        if (k < N) v += d.Dg[k][r][j] * us[k][j];
      }
      d.lg[k][r] = v - 0.3 * P(rng);
      d.ug[k][r] = v + 0.3 * P(rng);
      // Stage 0 rows only through u (x_0 is fixed): the C part is then a constant of the row.
      d.mask_lg[k][r] = P(rng) < 0.8;
      d.mask_ug[k][r] = P(rng) < 0.8;
      d.soft_gen[k][r] = with_soft && r == 1;
      d.zl_gen[k][r] = d.soft_gen[k][r] ? 50.0 : 0.0;
      d.Zl_gen[k][r] = d.soft_gen[k][r] ? 2.0 : 0.0;
      if (d.soft_gen[k][r] && P(rng) < 0.5) {  // a soft row its bounds cannot hold everywhere
        d.lg[k][r] += 0.8;
        d.ug[k][r] += 0.8;
      }
    }
}

struct Kkt {
  double stat = 0, dyn = 0, primal = 0, dual = 0, comp = 0;
  double max() const { return std::max({stat, dyn, primal, dual, comp}); }
};

// KKT conditions of the QP of ocp_qp.h with boxes on u and general rows (no state boxes or
// corridor rows enabled), from the data and the solution only.
Kkt kkt(const Qp& qp) {
  const auto& d = qp.data;
  const auto& s = qp.sol;
  Kkt e;
  auto sym = [](const double* m, int n, int i, int j) {
    return i >= j ? m[i * n + j] : m[j * n + i];
  };
  for (int k = 0; k <= N; ++k) {
    double gu[NU] = {0}, gx[NX] = {0};
    if (k < N) {
      for (int i = 0; i < NU; ++i) {
        gu[i] = d.r[k][i] - s.lam_lbu[k][i] + s.lam_ubu[k][i];
        for (int j = 0; j < NU; ++j) gu[i] += sym(&d.R[k][0][0], NU, i, j) * s.u[k][j];
        for (int j = 0; j < NX; ++j) gu[i] += d.S[k][i][j] * s.x[k][j];
        for (int j = 0; j < NX; ++j) gu[i] += d.B[k][j][i] * s.pi[k][j];
      }
      for (int i = 0; i < NX; ++i) {
        double xn = d.c[k][i];
        for (int j = 0; j < NX; ++j) xn += d.A[k][i][j] * s.x[k][j];
        for (int j = 0; j < NU; ++j) xn += d.B[k][i][j] * s.u[k][j];
        e.dyn = std::max(e.dyn, std::fabs(xn - s.x[k + 1][i]));
      }
    }
    if (k >= 1) {
      for (int i = 0; i < NX; ++i) {
        gx[i] = d.q[k][i] - s.pi[k - 1][i];
        for (int j = 0; j < NX; ++j) gx[i] += sym(&d.Q[k][0][0], NX, i, j) * s.x[k][j];
        if (k < N) {
          for (int j = 0; j < NU; ++j) gx[i] += d.S[k][j][i] * s.u[k][j];
          for (int j = 0; j < NX; ++j) gx[i] += d.A[k][j][i] * s.pi[k][j];
        }
      }
    }
    if (k < N)
      for (int i = 0; i < NU; ++i) {
        const double lo = s.u[k][i] - d.lbu[k][i], hi = d.ubu[k][i] - s.u[k][i];
        e.primal = std::max({e.primal, -lo, -hi});
        e.comp =
            std::max({e.comp, std::fabs(s.lam_lbu[k][i] * lo), std::fabs(s.lam_ubu[k][i] * hi)});
        e.dual = std::max({e.dual, -s.lam_lbu[k][i], -s.lam_ubu[k][i]});
      }
    for (int r = 0; r < NGEN; ++r) {
      const double ml = d.mask_lg[k][r], mu = d.mask_ug[k][r];
      double v = 0.0;
      for (int j = 0; j < NX; ++j) v += d.Cg[k][r][j] * s.x[k][j];
      if (k < N)
        for (int j = 0; j < NU; ++j) v += d.Dg[k][r][j] * s.u[k][j];
      const double coef = s.lam_ug[k][r] - s.lam_lg[k][r];
      for (int j = 0; j < NX; ++j) gx[j] += coef * d.Cg[k][r][j];
      if (k < N)
        for (int j = 0; j < NU; ++j) gu[j] += coef * d.Dg[k][r][j];
      const bool soft = d.soft_gen[k][r];
      const double sl = soft ? s.sl[k][r] : 0.0, su = soft ? s.su[k][r] : 0.0;
      if (!ml) {
        EXPECT_EQ(s.lam_lg[k][r], 0.0);
      }
      if (!mu) {
        EXPECT_EQ(s.lam_ug[k][r], 0.0);
      }
      if (ml) {
        e.primal = std::max({e.primal, d.lg[k][r] - sl - v, -sl});
        e.comp = std::max(e.comp, std::fabs(s.lam_lg[k][r] * (v - d.lg[k][r] + sl)));
        e.dual = std::max(e.dual, -s.lam_lg[k][r]);
        if (soft) {
          e.stat = std::max(e.stat, std::fabs(d.zl_gen[k][r] + d.Zl_gen[k][r] * sl -
                                              s.lam_lg[k][r] - s.lam_sl[k][r]));
          e.comp = std::max(e.comp, std::fabs(s.lam_sl[k][r] * sl));
          e.dual = std::max(e.dual, -s.lam_sl[k][r]);
        }
      }
      if (mu) {
        e.primal = std::max({e.primal, v - d.ug[k][r] - su, -su});
        e.comp = std::max(e.comp, std::fabs(s.lam_ug[k][r] * (d.ug[k][r] + su - v)));
        e.dual = std::max(e.dual, -s.lam_ug[k][r]);
        if (soft) {
          e.stat = std::max(e.stat, std::fabs(d.zl_gen[k][r] + d.Zl_gen[k][r] * su -
                                              s.lam_ug[k][r] - s.lam_su[k][r]));
          e.comp = std::max(e.comp, std::fabs(s.lam_su[k][r] * su));
          e.dual = std::max(e.dual, -s.lam_su[k][r]);
        }
      }
    }
    if (k < N)
      for (int i = 0; i < NU; ++i) e.stat = std::max(e.stat, std::fabs(gu[i]));
    if (k >= 1)
      for (int i = 0; i < NX; ++i) e.stat = std::max(e.stat, std::fabs(gx[i]));
  }
  return e;
}

TEST(OcpQpGeneralRows, RandomHardAndSoftRowsMeetTheKktConditions) {
  int active = 0, softened = 0;
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(1000u + static_cast<unsigned>(trial));
    auto qp = make_qp();
    random_qp(*qp, rng, trial % 2 == 1);
    qp->opts.tol_comp = 1e-12;
    ASSERT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_SOLVED);
    const Kkt e = kkt(*qp);
    EXPECT_LE(e.stat, 1e-8);
    EXPECT_LE(e.dyn, 1e-9);
    EXPECT_LE(e.primal, 1e-9);
    EXPECT_LE(e.dual, 1e-12);
    EXPECT_LE(e.comp, 1e-9);
    for (int k = 0; k <= N; ++k)
      for (int r = 0; r < NGEN; ++r) {
        active += (qp->sol.lam_lg[k][r] > 1e-6) + (qp->sol.lam_ug[k][r] > 1e-6);
        softened += (qp->sol.sl[k][r] > 1e-6) + (qp->sol.su[k][r] > 1e-6);
      }
    // Warm start from the solution of a slightly changed QP converges to its KKT point too.
    qp->data.q[2][0] += 0.5;
    qp->opts.warm_start = 1;
    ASSERT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_SOLVED);
    EXPECT_LE(kkt(*qp).max(), 1e-8);
  }
  EXPECT_GT(active, 40);    // the rows are active in the tests, not only present
  EXPECT_GT(softened, 10);  // and the soft rows needed their slacks
}

// The same QP with x[2] bounded by a box and by a hard general row e_2, and u[0] by its box and
// by a general row e_0: equal solutions.
TEST(OcpQpGeneralRows, HardUnitRowsEqualBoxes) {
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    std::mt19937 rng(77u + static_cast<unsigned>(trial));
    auto box = make_qp();
    random_qp(*box, rng, false);
    auto& d = box->data;
    for (int k = 0; k <= N; ++k)
      for (int r = 0; r < NGEN; ++r) d.mask_lg[k][r] = d.mask_ug[k][r] = 0;
    for (int i = 0; i < NX; ++i) d.x0[i] *= 0.1;  // so that x[2] can meet the box at stage 1
    for (int k = 1; k <= N; ++k) {
      d.lbx[k][1] = -0.2;  // x[2] (IDXBX[1] = 2)
      d.ubx[k][1] = 0.2;
      d.mask_lbx[k][1] = d.mask_ubx[k][1] = 1;
    }
    for (int k = 0; k < N; ++k) {
      d.lbu[k][0] = -0.3;
      d.ubu[k][0] = 0.25;
    }
    auto gen = std::make_unique<Qp>(*box);
    auto& g = gen->data;
    for (int k = 0; k <= N; ++k) {
      std::memset(g.Cg[k], 0, sizeof(g.Cg[k]));
      std::memset(g.Dg[k], 0, sizeof(g.Dg[k]));
      if (k >= 1) {
        g.Cg[k][0][2] = 1.0;
        g.lg[k][0] = -0.2;
        g.ug[k][0] = 0.2;
        g.mask_lg[k][0] = g.mask_ug[k][0] = 1;
        g.mask_lbx[k][1] = g.mask_ubx[k][1] = 0;
      }
      if (k < N) {
        g.Dg[k][2][0] = 1.0;
        g.lg[k][2] = -0.3;
        g.ug[k][2] = 0.25;
        g.mask_lg[k][2] = g.mask_ug[k][2] = 1;
        g.mask_lbu[k][0] = g.mask_ubu[k][0] = 0;
      }
    }
    ASSERT_EQ(qp_gen_solve(box.get()), LQP_STATUS_SOLVED);
    ASSERT_EQ(qp_gen_solve(gen.get()), LQP_STATUS_SOLVED);
    double diff = 0.0;
    int active = 0;
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i)
        diff = std::max(diff, std::fabs(box->sol.x[k][i] - gen->sol.x[k][i]));
      if (k < N) {
        for (int i = 0; i < NU; ++i)
          diff = std::max(diff, std::fabs(box->sol.u[k][i] - gen->sol.u[k][i]));
        diff = std::max(diff, std::fabs(box->sol.lam_ubu[k][0] - gen->sol.lam_ug[k][2]));
        diff = std::max(diff, std::fabs(box->sol.lam_lbu[k][0] - gen->sol.lam_lg[k][2]));
      }
      if (k >= 1) {
        diff = std::max(diff, std::fabs(box->sol.lam_ubx[k][1] - gen->sol.lam_ug[k][0]));
        diff = std::max(diff, std::fabs(box->sol.lam_lbx[k][1] - gen->sol.lam_lg[k][0]));
        active += box->sol.lam_ubx[k][1] + box->sol.lam_lbx[k][1] > 1e-6;
      }
    }
    EXPECT_LE(diff, 1e-7);
    if (trial == 0) {
      EXPECT_GT(active, 0);
    }
  }
}

TEST(OcpQpGeneralRows, DataChecks) {
  std::mt19937 rng(5);
  auto qp = make_qp();
  random_qp(*qp, rng, true);
  // NaN in a disabled row is never read.
  qp->data.mask_lg[3][0] = qp->data.mask_ug[3][0] = 0;
  qp->data.Cg[3][0][1] = std::nan("");
  qp->data.lg[3][0] = std::nan("");
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_SOLVED);
  // ... but in an enabled one it is an error.
  qp->data.mask_ug[3][0] = 1;
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_NAN_DATA);
  qp->data.Cg[3][0][1] = 0.5;
  qp->data.lg[3][0] = 0.0;
  // lg > ug, a negative slack weight, an entry in a column outside LQP_GEN_ZCOLS.
  qp->data.mask_lg[3][0] = 1;
  qp->data.lg[3][0] = qp->data.ug[3][0] + 1.0;
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_INVALID_DATA);
  qp->data.lg[3][0] = qp->data.ug[3][0] - 1.0;
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_SOLVED);
  qp->data.soft_gen[3][0] = 1;
  qp->data.zl_gen[3][0] = -1.0;
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_INVALID_DATA);
  qp->data.zl_gen[3][0] = 1.0;
  qp->data.Dg[3][0][kSkippedCol] = 0.1;
  EXPECT_EQ(qp_gen_solve(qp.get()), LQP_STATUS_INVALID_DATA);
}

// The QP recorder's view of an instance (what lrti_qp_view gives for a generated solver).
lrti_qp_view view_of(const Qp& qp) {
  static const int idxbx[LQP_NBX_A] = LQP_IDXBX;
  const auto& d = qp.data;
  const auto& m = qp.sol;
  lrti_qp_view v{};
  v.nx = NX;
  v.nu = NU;
  v.n = N;
  v.nbx = LQP_NBX;
  v.nbx_a = LQP_NBX_A;
  v.ng = LQP_NG;
  v.ng_a = LQP_NG_A;
  v.ngc = LQP_NG_COLS;
  v.ngc_a = LQP_NGC_A;
  v.g_first = LQP_G_FIRST;
  v.g_last = LQP_G_LAST;
  v.idxbx = idxbx;
  v.x0 = d.x0;
  v.A = &d.A[0][0][0];
  v.B = &d.B[0][0][0];
  v.c = &d.c[0][0];
  v.Q = &d.Q[0][0][0];
  v.S = &d.S[0][0][0];
  v.R = &d.R[0][0][0];
  v.q = &d.q[0][0];
  v.r = &d.r[0][0];
  v.lbu = &d.lbu[0][0];
  v.ubu = &d.ubu[0][0];
  v.mask_lbu = &d.mask_lbu[0][0];
  v.mask_ubu = &d.mask_ubu[0][0];
  v.lbx = &d.lbx[0][0];
  v.ubx = &d.ubx[0][0];
  v.mask_lbx = &d.mask_lbx[0][0];
  v.mask_ubx = &d.mask_ubx[0][0];
  v.D = &d.D[0][0][0];
  v.d = &d.d[0][0];
  v.zl = &d.zl[0][0];
  v.Zl = &d.Zl[0][0];
  v.mask_g = &d.mask_g[0][0];
  v.x = &m.x[0][0];
  v.u = &m.u[0][0];
  v.pi = &m.pi[0][0];
  v.lam_lbu = &m.lam_lbu[0][0];
  v.lam_ubu = &m.lam_ubu[0][0];
  v.lam_lbx = &m.lam_lbx[0][0];
  v.lam_ubx = &m.lam_ubx[0][0];
  v.lam_g = &m.lam_g[0][0];
  v.s = &m.s[0][0];
  v.lam_s = &m.lam_s[0][0];
  v.ngen = NGEN;
  v.ngen_a = LQP_NGEN_A;
  v.Cg = &d.Cg[0][0][0];
  v.Dg = &d.Dg[0][0][0];
  v.lg = &d.lg[0][0];
  v.ug = &d.ug[0][0];
  v.mask_lg = &d.mask_lg[0][0];
  v.mask_ug = &d.mask_ug[0][0];
  v.soft_gen = &d.soft_gen[0][0];
  v.zl_gen = &d.zl_gen[0][0];
  v.Zl_gen = &d.Zl_gen[0][0];
  v.lam_lg = &m.lam_lg[0][0];
  v.lam_ug = &m.lam_ug[0][0];
  v.sl = &m.sl[0][0];
  v.su = &m.su[0][0];
  v.lam_sl = &m.lam_sl[0][0];
  v.lam_su = &m.lam_su[0][0];
  return v;
}

template <class A>
void put(A& dst, const std::vector<std::remove_all_extents_t<A>>& v) {
  ASSERT_EQ(v.size() * sizeof(v[0]), sizeof(dst));
  std::memcpy(&dst, v.data(), sizeof(dst));
}

// A recorded QP into an instance, as the replay bench loads it (general rows included).
void load(Qp& qp, const loong::solver::RecordedQp& r) {
  auto& d = qp.data;
  auto& m = qp.sol;
  put(d.x0, r.x0);
  put(d.A, r.A);
  put(d.B, r.B);
  put(d.c, r.c);
  put(d.Q, r.Q);
  put(d.S, r.S);
  put(d.R, r.R);
  put(d.q, r.q);
  put(d.r, r.r);
  put(d.lbu, r.lbu);
  put(d.ubu, r.ubu);
  put(d.lbx, r.lbx);
  put(d.ubx, r.ubx);
  put(d.D, r.D);
  put(d.d, r.d);
  put(d.zl, r.zl);
  put(d.Zl, r.Zl);
  put(d.mask_lbu, r.mask_lbu);
  put(d.mask_ubu, r.mask_ubu);
  put(d.mask_lbx, r.mask_lbx);
  put(d.mask_ubx, r.mask_ubx);
  put(d.mask_g, r.mask_g);
  put(d.Cg, r.Cg);
  put(d.Dg, r.Dg);
  put(d.lg, r.lg);
  put(d.ug, r.ug);
  put(d.zl_gen, r.zl_gen);
  put(d.Zl_gen, r.Zl_gen);
  put(d.mask_lg, r.mask_lg);
  put(d.mask_ug, r.mask_ug);
  put(d.soft_gen, r.soft_gen);
  put(m.x, r.x);
  put(m.u, r.u);
  put(m.pi, r.pi);
  put(m.lam_lbu, r.lam_lbu);
  put(m.lam_ubu, r.lam_ubu);
  put(m.lam_lbx, r.lam_lbx);
  put(m.lam_ubx, r.lam_ubx);
  put(m.lam_g, r.lam_g);
  put(m.s, r.s);
  put(m.lam_s, r.lam_s);
  put(m.lam_lg, r.lam_lg);
  put(m.lam_ug, r.lam_ug);
  put(m.sl, r.sl);
  put(m.su, r.su);
  put(m.lam_sl, r.lam_sl);
  put(m.lam_su, r.lam_su);
  qp_gen_default_options(&qp.opts);
  qp.opts.max_iter = r.max_iter;
  qp.opts.tol_stat = r.tol_stat;
  qp.opts.tol_eq = r.tol_eq;
  qp.opts.tol_ineq = r.tol_ineq;
  qp.opts.tol_comp = r.tol_comp;
  qp.opts.tol_scaled = 0;
  qp.opts.warm_start = r.warm;
}

// issue 14 (left open by item 6): the recorder wrote the QP without its general rows, so a
// constrained airframe's QP replayed as a different problem. Recorded now with the rows (and
// their warm-start multipliers and slacks), written and read back, the QP replays cold and warm
// to the loop's status and iterations and to its solution bit for bit; the rows bind (the same
// QP without them has another solution), so a replay that dropped them would be caught.
TEST(OcpQpGeneralRows, RecordedWithTheRowsReplaysExactly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(LOONG_BINARY_DIR) / "test-scratch" / "qp_gen_record";
  fs::create_directories(dir);
  std::mt19937 rng(11);
  for (int warm = 0; warm < 2; ++warm) {
    SCOPED_TRACE(warm ? "warm" : "cold");
    auto a = make_qp();
    random_qp(*a, rng, true);
    a->opts.tol_scaled = 0;
    if (warm) {  // a warm-start point: the solution of a perturbed copy of the QP
      for (int k = 1; k <= N; ++k)
        for (int i = 0; i < NX; ++i) a->data.q[k][i] += 0.2;
      ASSERT_EQ(qp_gen_solve(a.get()), LQP_STATUS_SOLVED);
      for (int k = 1; k <= N; ++k)
        for (int i = 0; i < NX; ++i) a->data.q[k][i] -= 0.2;
      a->opts.warm_start = 1;
    }
    const lrti_qp_view before = view_of(*a);
    loong::solver::RecordedQp rec = loong::solver::record_from_views(before, before);
    rec.warm = a->opts.warm_start;
    rec.max_iter = a->opts.max_iter;
    rec.tol_stat = a->opts.tol_stat;
    rec.tol_eq = a->opts.tol_eq;
    rec.tol_ineq = a->opts.tol_ineq;
    rec.tol_comp = a->opts.tol_comp;
    const int st = qp_gen_solve(a.get());
    ASSERT_EQ(st, LQP_STATUS_SOLVED);
    EXPECT_LE(kkt(*a).max(), 1e-8);
    rec.recorded_status = st;
    rec.recorded_iter = a->stats.iter;
    double lam_rows = 0.0;
    for (int k = 0; k <= N; ++k)
      for (int r = 0; r < NGEN; ++r)
        lam_rows = std::max({lam_rows, a->sol.lam_lg[k][r], a->sol.lam_ug[k][r]});
    EXPECT_GT(lam_rows, 1e-3) << "no general row binds: the test would not see them dropped";

    const fs::path file = dir / (warm ? "warm.lqp" : "cold.lqp");
    loong::solver::write_qp_record(file, rec);
    const loong::solver::RecordedQp back = loong::solver::read_qp_record(file);
    EXPECT_EQ(back.dims.ngen, NGEN);
    EXPECT_EQ(back.warm, warm);
    auto b = make_qp();
    load(*b, back);
    EXPECT_EQ(qp_gen_solve(b.get()), back.recorded_status);
    EXPECT_EQ(b->stats.iter, back.recorded_iter);
    EXPECT_EQ(std::memcmp(&b->sol.x, &a->sol.x, sizeof(a->sol.x)), 0);
    EXPECT_EQ(std::memcmp(&b->sol.u, &a->sol.u, sizeof(a->sol.u)), 0);
    EXPECT_EQ(std::memcmp(&b->sol.lam_lg, &a->sol.lam_lg, sizeof(a->sol.lam_lg)), 0);
    EXPECT_EQ(std::memcmp(&b->sol.su, &a->sol.su, sizeof(a->sol.su)), 0);

    // Without the rows (what a version-1 record replayed): another solution.
    auto c = make_qp();
    load(*c, back);
    std::memset(c->data.mask_lg, 0, sizeof(c->data.mask_lg));
    std::memset(c->data.mask_ug, 0, sizeof(c->data.mask_ug));
    c->opts.warm_start = 0;
    ASSERT_EQ(qp_gen_solve(c.get()), LQP_STATUS_SOLVED);
    double diff = 0.0;
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < NU; ++j)
        diff = std::max(diff, std::fabs(c->sol.u[k][j] - a->sol.u[k][j]));
    EXPECT_GT(diff, 1e-3);
  }
}

}  // namespace
