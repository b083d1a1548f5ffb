// General rows lg <= Cg x + Dg u <= ug (hard or soft) of the structured QP (cfg_gen.h):
//  * random QPs with rows on every stage: the solution is checked against the KKT conditions
//    evaluated here from the problem data (stationarity with the rows' multipliers, dynamics,
//    feasibility with slacks, slack stationarity, complementarity, signs). For a convex QP a KKT
//    point is its minimum, so this is an oracle independent of the solver's algebra;
//  * a hard row Cg = e_i equals the box on x[i] (the long-tested box path) and a row Dg = e_0
//    equals the box on u[0]: the same QP written both ways has the same solution;
//  * a soft row whose bounds no point can meet: the slacks carry the violation at the L1 cost;
//  * an entry outside LQP_GEN_ZCOLS is rejected (LQP_STATUS_INVALID_DATA), NaN in a disabled
//    row is never read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "cfg_gen.h"
#include "ocp_qp.h"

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

}  // namespace
