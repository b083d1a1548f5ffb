// Random stage-wise QPs: the interior-point solution must match the sparse KKT solution of the
// QP with its active set fixed (UMFPACK), and satisfy the KKT conditions checked independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include "qp_kkt_oracle.h"
#include "qp_problem.h"

namespace loong::qp_test {
namespace {

constexpr double kMatchTol = 1e-8;

void check_random_problems(const qp_instance* inst, int count, unsigned seed0) {
  Solver solver(inst);
  int total_active = 0, max_iter_seen = 0;
  for (int trial = 0; trial < count; ++trial) {
    SCOPED_TRACE(std::string(inst->name) + " trial " + std::to_string(trial));
    std::mt19937 rng(seed0 + static_cast<unsigned>(trial));
    RandomOptions opt;
    opt.psd_state_hessian = trial % 2 == 1;
    const Problem p = random_problem(inst, rng, opt);
    solver.load(p);
    *solver.view().warm_start = 0;
    // Near-degenerate constraints (both lam and t small) are resolved only to about
    // comp / lam, so the oracle comparison asks for a tighter complementarity than the default.
    *solver.view().tol_comp = 1e-12;
    ASSERT_EQ(solver.solve(), 0) << "status";
    const Solution s = solver.read();
    EXPECT_LE(s.res_stat, 1e-10);
    EXPECT_LE(s.res_comp, 1e-12);
    EXPECT_LE(s.res_eq, 1e-10);
    EXPECT_LE(s.res_ineq, 1e-10);
    max_iter_seen = std::max(max_iter_seen, s.iter);

    const KktResiduals r = kkt_residuals(p, s);
    EXPECT_LE(r.stat, kMatchTol);
    EXPECT_LE(r.dyn, kMatchTol);
    EXPECT_LE(r.primal, kMatchTol);
    EXPECT_LE(r.dual, kMatchTol);
    EXPECT_LE(r.comp, kMatchTol);
    EXPECT_EQ(r.disabled_multiplier, 0.0);

    const OracleResult o = solve_fixed_active_set(p, s);
    ASSERT_TRUE(o.ok) << o.message;
    total_active += o.n_active;
    // Matching to 1e-8 relative to the solution's magnitude (multipliers reach O(10) here).
    EXPECT_LE(max_difference(s, o.sol), kMatchTol * std::max(1.0, max_abs(o.sol)));
    // The oracle point is itself a KKT point (so the active set taken from the IPM is right).
    EXPECT_LE(kkt_residuals(p, o.sol).max(), kMatchTol);
  }
  // The random problems must actually exercise inequality constraints.
  EXPECT_GT(total_active, count);
  ::testing::Test::RecordProperty("max_iterations", max_iter_seen);
  std::printf("%s: %d problems, %d active constraints in total, max %d iterations\n", inst->name,
              count, total_active, max_iter_seen);
}

TEST(OcpQpOracle, SmallRandom) {
  check_random_problems(qp_small_instance(), 30, 1000);
}
TEST(OcpQpOracle, MediumRandomRowsOnTerminalStage) {
  check_random_problems(qp_mid_instance(), 25, 2000);
}
TEST(OcpQpOracle, NoGeneralRows) {
  check_random_problems(qp_nog_instance(), 10, 3000);
}
TEST(OcpQpOracle, RealDimensionsRandom) {
  check_random_problems(qp_real_instance(), 40, 4000);
}
TEST(OcpQpOracle, RealDimensionsWithSparsityPattern) {
  check_random_problems(qp_sparse_instance(), 20, 5000);
}
TEST(OcpQpOracle, RealDimensionsSparsityPatternPortableKernels) {
  check_random_problems(qp_sparse_portable_instance(), 10, 6000);
}

}  // namespace
}  // namespace loong::qp_test
