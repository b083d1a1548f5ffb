// Failure paths of the generated SQP-RTI solver that no closed loop reaches (issue 16, item 5):
// a QP that fails (NaN data, an indefinite Hessian, an iteration cap it cannot meet), huge
// finite inputs that overflow inside the stage functions or the QP, and invalid options (NaN
// tolerances, zero or negative iteration limits). Each must give a status and the kept plan:
// never a NaN in s.x / s.u, and after a failure the plan of before, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "loong_default_solver.h"
#include "solver/circle_scenario.hpp"
#include "solver/mpcc_solver.hpp"

namespace {

using Solver = loong_default_solver;
using loong::solver::MpccSolver;
using loong::solver::SolverStatus;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> plan(const Solver& s) {
  std::vector<double> v;
  for (int k = 0; k <= LRTI_N; ++k) v.insert(v.end(), s.x[k], s.x[k] + LRTI_NX);
  for (int k = 0; k < LRTI_N; ++k) v.insert(v.end(), s.u[k], s.u[k] + LRTI_NU);
  return v;
}
bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The default solver hovering at (8, 0, 1.5) on an 8 m circle, after a few solved cycles (so
// the plan is not the init trajectory and the QP warm-starts).
struct Loop {
  std::unique_ptr<Solver> s{new Solver};
  std::vector<double> x0;

  Loop() {
    loong_default_init(s.get());
    const double xi[] = LRTI_X_INIT;
    x0.assign(std::begin(xi), std::end(xi));
    x0[LRTI_IDX_P + 0] = 8.0;
    x0[LRTI_IDX_P + 2] = 1.5;
    loong_default_reset(s.get(), x0.data());
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(cycle(), LRTI_STATUS_SOLVED);
      x0.assign(s->x[1], s->x[1] + LRTI_NX);
    }
  }
  void params() {
    for (int k = 0; k <= LRTI_N; ++k) {
      double p[LRTI_NP] = {0};
      p[LRTI_PAR_THETA_HAT] = s->x[k][LRTI_IDX_THETA];
      loong::solver::circle_point(8.0, 1.5, p[LRTI_PAR_THETA_HAT], p + LRTI_PAR_PATH_POINT,
                                  p + LRTI_PAR_TANGENT);
      ASSERT_EQ(loong_default_set_params(s.get(), k, p), LRTI_STATUS_SOLVED);
    }
  }
  // shift + params; returns the plan the solver must keep when the cycle fails.
  std::vector<double> begin() {
    loong_default_shift(s.get());
    params();
    return plan(*s);
  }
  int cycle() {
    begin();
    EXPECT_EQ(loong_default_preparation(s.get()), LRTI_STATUS_SOLVED);
    loong_default_set_x0(s.get(), x0.data());
    return loong_default_feedback(s.get());
  }
  // After a failure the next clean cycles solve again (the solver did not stay poisoned). Up to
  // five: a 1e300 path point is a finite target the QP solves (it is scaled for its cost), and
  // the plan that flew towards it is far from the clean one, so the first clean cycles may end
  // at the QP's iteration cap (measured: three of them at most).
  void expect_recovers() {
    int st = -1;
    for (int i = 0; i < 5 && st != LRTI_STATUS_SOLVED; ++i) st = cycle();
    EXPECT_EQ(st, LRTI_STATUS_SOLVED);
    EXPECT_TRUE(finite(plan(*s)));
  }
};

// --- Forced QP failures -------------------------------------------------------------------------

TEST(SqpFailurePaths, NanInTheQpDataIsQpFailedWithTheKeptPlan) {
  Loop l;
  const std::vector<double> before = l.begin();
  ASSERT_EQ(loong_default_preparation(l.s.get()), LRTI_STATUS_SOLVED);
  l.s->qp.data.Q[7][2][2] = kNaN;  // what an overflowing stage function leaves
  loong_default_set_x0(l.s.get(), l.x0.data());
  EXPECT_EQ(loong_default_feedback(l.s.get()), LRTI_STATUS_QP_FAILED);
  EXPECT_EQ(l.s->stats.qp_status, LQP_STATUS_NAN_DATA);
  EXPECT_TRUE(same_bits(plan(*l.s), before));
  l.expect_recovers();
}

TEST(SqpFailurePaths, IndefiniteInputHessianIsQpFailedWithTheKeptPlan) {
  Loop l;
  const std::vector<double> before = l.begin();
  ASSERT_EQ(loong_default_preparation(l.s.get()), LRTI_STATUS_SOLVED);
  l.s->qp.data.R[4][1][1] = -1e8;  // no Riccati factorisation exists
  loong_default_set_x0(l.s.get(), l.x0.data());
  EXPECT_EQ(loong_default_feedback(l.s.get()), LRTI_STATUS_QP_FAILED);
  EXPECT_EQ(l.s->stats.qp_status, LQP_STATUS_FACTORIZATION_FAILED);
  EXPECT_TRUE(same_bits(plan(*l.s), before));
  l.expect_recovers();
}

TEST(SqpFailurePaths, IterationCapThatCannotBeAcceptedIsQpFailedWithTheKeptPlan) {
  Loop l;
  // A state 3 m off the path: one IPM iteration cannot reach feasibility, and an acceptance
  // tolerance of 0 takes no unconverged iterate.
  l.x0[LRTI_IDX_P + 1] += 3.0;
  l.s->opts.qp_max_iter = 1;
  l.s->opts.accept_tol = 0.0;
  const std::vector<double> before = l.begin();
  ASSERT_EQ(loong_default_preparation(l.s.get()), LRTI_STATUS_SOLVED);
  loong_default_set_x0(l.s.get(), l.x0.data());
  EXPECT_EQ(loong_default_feedback(l.s.get()), LRTI_STATUS_QP_FAILED);
  EXPECT_EQ(l.s->stats.qp_status, LQP_STATUS_MAX_ITER);
  EXPECT_EQ(l.s->stats.qp_iter, 1);
  EXPECT_TRUE(same_bits(plan(*l.s), before));
  loong_default_init(l.s.get());  // default options again
  l.x0[LRTI_IDX_P + 1] -= 3.0;
  loong_default_reset(l.s.get(), l.x0.data());
  l.expect_recovers();
}

// --- Huge finite inputs -------------------------------------------------------------------------

// Each value is finite, so set_x0 / set_params / set_corridor accept it; inside, products
// overflow to Inf and differences to NaN. The result is a status and a finite plan; a failure
// keeps the plan of before.
void expect_status_and_finite_plan(Loop& l, const std::vector<double>& before, int st) {
  ASSERT_GE(st, LRTI_STATUS_SOLVED);
  ASSERT_LE(st, LRTI_STATUS_INVALID_ARGUMENT);
  EXPECT_TRUE(finite(plan(*l.s)));
  if (st == LRTI_STATUS_NAN_INPUT || st == LRTI_STATUS_QP_FAILED ||
      st == LRTI_STATUS_INVALID_ARGUMENT) {
    EXPECT_TRUE(same_bits(plan(*l.s), before)) << "status " << st;
  }
}

TEST(SqpFailurePaths, HugeFiniteStateFailsWithTheKeptPlan) {
  for (double v : {1e154, 1e200, 1e300, std::numeric_limits<double>::max()}) {
    for (int i : {LRTI_IDX_P + 0, LRTI_IDX_Q + 0, LRTI_IDX_V + 2, LRTI_IDX_W + 1, LRTI_IDX_F}) {
      SCOPED_TRACE(testing::Message() << "x0[" << i << "] = " << v);
      Loop l;
      const std::vector<double> before = l.begin();
      ASSERT_EQ(loong_default_preparation(l.s.get()), LRTI_STATUS_SOLVED);
      std::vector<double> x = l.x0;
      x[i] = v;
      ASSERT_EQ(loong_default_set_x0(l.s.get(), x.data()), LRTI_STATUS_SOLVED) << "finite";
      const int st = loong_default_feedback(l.s.get());
      // A state 1e154 m away cannot be planned for: no finite step of the QP reaches it.
      EXPECT_EQ(st, LRTI_STATUS_QP_FAILED);
      expect_status_and_finite_plan(l, before, st);
      l.expect_recovers();
    }
  }
}

TEST(SqpFailurePaths, HugeFiniteParameterOrCorridorGivesAStatusAndAFinitePlan) {
  int failed = 0;
  for (double v : {1e154, -1e200, 1e300, std::numeric_limits<double>::max()}) {
    for (int which = 0; which < 4; ++which) {
      SCOPED_TRACE(testing::Message() << "value " << v << ", case " << which);
      Loop l;
      const std::vector<double> before = l.begin();
      if (which < 2) {  // path point, progress estimate
        double p[LRTI_NP];
        std::memcpy(p, l.s->p[6], sizeof p);
        p[which == 0 ? LRTI_PAR_PATH_POINT + 1 : LRTI_PAR_THETA_HAT] = v;
        ASSERT_EQ(loong_default_set_params(l.s.get(), 6, p), LRTI_STATUS_SOLVED);
      } else {  // a corridor row with a huge normal or offset
        double D[LRTI_NG_COLS] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, d[1] = {9.0};
        (which == 2 ? D[1] : d[0]) = v;
        ASSERT_EQ(loong_default_set_corridor(l.s.get(), 3, 1, D, d), LRTI_STATUS_SOLVED);
      }
      const int prep = loong_default_preparation(l.s.get());
      loong_default_set_x0(l.s.get(), l.x0.data());
      const int st = prep == LRTI_STATUS_SOLVED ? loong_default_feedback(l.s.get()) : prep;
      expect_status_and_finite_plan(l, before, st);
      failed += st == LRTI_STATUS_QP_FAILED;
      l.s->rows[2] = 0;  // the corridor stage back to off (stage 3 after one shift: index 2)
      l.expect_recovers();
    }
  }
  EXPECT_GT(failed, 0) << "at least the 1e300 path point overflows the cost";
}

// --- Invalid options ----------------------------------------------------------------------------

// The C solver with a NaN, zero or negative tolerance or iteration limit: a status, a finite
// plan, the kept plan on failure, never a hang (each call is bounded by the iteration cap).
TEST(SqpFailurePaths, InvalidOptionsInTheCSolverGiveAStatusAndAFinitePlan) {
  struct Case {
    const char* what;
    void (*set)(loong_default_options&);
  };
  const Case cases[] = {
      {"qp_tol NaN", [](loong_default_options& o) { o.qp_tol = kNaN; }},
      {"qp_tol 0", [](loong_default_options& o) { o.qp_tol = 0.0; }},
      {"qp_tol -1", [](loong_default_options& o) { o.qp_tol = -1.0; }},
      {"qp_tol Inf", [](loong_default_options& o) { o.qp_tol = kInf; }},
      {"accept_tol NaN", [](loong_default_options& o) { o.accept_tol = kNaN; }},
      {"slack_tol NaN", [](loong_default_options& o) { o.slack_tol = kNaN; }},
      {"qp_max_iter 0", [](loong_default_options& o) { o.qp_max_iter = 0; }},
      {"qp_max_iter -7", [](loong_default_options& o) { o.qp_max_iter = -7; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Loop l;
    l.x0[LRTI_IDX_P + 1] += 0.5;  // something to do
    c.set(l.s->opts);
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> before = l.begin();
      ASSERT_EQ(loong_default_preparation(l.s.get()), LRTI_STATUS_SOLVED);
      loong_default_set_x0(l.s.get(), l.x0.data());
      expect_status_and_finite_plan(l, before, loong_default_feedback(l.s.get()));
    }
    // solve() with the same options, and with NaN / zero iteration limits of its own.
    l.s->opts.kkt_tol = kNaN;
    for (int iters : {0, -1, 3}) {
      const std::vector<double> before = plan(*l.s);
      expect_status_and_finite_plan(l, before, loong_default_solve(l.s.get(), iters));
    }
  }
}

// Through MpccSolver (what the runtime and the simulator call): an option that cannot mean
// anything is invalid-argument before any work, and the plan is kept.
TEST(SqpFailurePaths, MpccSolverRejectsInvalidOptionsWithTheKeptPlan) {
  MpccSolver s(loong_default_interface());
  std::vector<double> x(s.x(0).begin(), s.x(0).end());
  x[s.iface().idx_p + 2] = 1.5;
  s.reset(x);
  s.set_x0(x);
  ASSERT_EQ(s.rti_step(), SolverStatus::kSolved);
  auto snapshot = [&] {
    std::vector<double> v;
    for (int k = 0; k <= s.horizon(); ++k) v.insert(v.end(), s.x(k).begin(), s.x(k).end());
    for (int k = 0; k < s.horizon(); ++k) v.insert(v.end(), s.u(k).begin(), s.u(k).end());
    return v;
  };
  const lrti_options good = s.options();
  struct Case {
    const char* what;
    void (*set)(lrti_options&);
  };
  const Case cases[] = {
      {"qp_tol NaN", [](lrti_options& o) { o.qp_tol = kNaN; }},
      {"qp_tol 0", [](lrti_options& o) { o.qp_tol = 0.0; }},
      {"qp_tol -1", [](lrti_options& o) { o.qp_tol = -1.0; }},
      {"qp_tol Inf", [](lrti_options& o) { o.qp_tol = kInf; }},
      {"accept_tol NaN", [](lrti_options& o) { o.accept_tol = kNaN; }},
      {"accept_tol -1", [](lrti_options& o) { o.accept_tol = -1.0; }},
      {"slack_tol NaN", [](lrti_options& o) { o.slack_tol = kNaN; }},
      {"kkt_tol NaN", [](lrti_options& o) { o.kkt_tol = kNaN; }},
      {"qp_max_iter 0", [](lrti_options& o) { o.qp_max_iter = 0; }},
      {"qp_max_iter -7", [](lrti_options& o) { o.qp_max_iter = -7; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    s.options() = good;
    c.set(s.options());
    s.shift();
    const std::vector<double> before = snapshot();
    EXPECT_EQ(s.rti_step(), SolverStatus::kInvalidArgument);
    EXPECT_EQ(s.preparation(), SolverStatus::kInvalidArgument);
    EXPECT_EQ(s.feedback(), SolverStatus::kInvalidArgument);
    EXPECT_EQ(s.solve(5), SolverStatus::kInvalidArgument);
    EXPECT_TRUE(same_bits(snapshot(), before));
  }
  s.options() = good;
  EXPECT_EQ(s.solve(0), SolverStatus::kMaxIter) << "zero SQP iterations: nothing done, a status";
  EXPECT_EQ(s.solve(-1), SolverStatus::kInvalidArgument);
  s.set_x0(x);
  EXPECT_EQ(s.rti_step(), SolverStatus::kSolved) << "valid options again";
}

}  // namespace
