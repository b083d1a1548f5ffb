// Ipopt through IpoptNlp on problems with known solutions: HS071, Rosenbrock and an
// equality-constrained QP checked against its KKT system solved by Eigen.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "reference/ipopt_nlp.hpp"
#include "test_nlp_problems.hpp"

namespace loong::reference {
namespace {

// Stationarity of Ipopt's Lagrangian f + g^T lambda - z_L^T x + z_U^T x, built from the
// problem's own callbacks, so the multipliers the wrapper returns are checked too.
Eigen::VectorXd lagrangianGradient(const NlpProblem& p, const IpoptResult& r) {
  Eigen::VectorXd grad(p.n);
  p.gradient(r.x, grad);
  std::vector<double> jac(p.jacobian_structure.nonZeros());
  if (!jac.empty()) p.jacobian_values(r.x, jac.data());
  for (size_t k = 0; k < jac.size(); ++k) {
    grad(p.jacobian_structure.cols[k]) +=
        jac[k] * r.constraint_multipliers(p.jacobian_structure.rows[k]);
  }
  return grad - r.lower_bound_multipliers + r.upper_bound_multipliers;
}

TEST(IpoptNlp, Hs071ReachesTheKnownOptimum) {
  const NlpProblem p = test::hs071(true);
  const IpoptResult r = solveWithIpopt(p);
  ASSERT_TRUE(r.success) << r.status_text;
  EXPECT_EQ(r.status, IpoptStatus::kSolveSucceeded);
  EXPECT_EQ(r.status_text, "Optimal Solution Found.");
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  // Published solution of HS071.
  const Eigen::Vector4d x_star(1.0, 4.74299963, 3.82114998, 1.37940829);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x(i), x_star(i), 1e-6) << i;
  EXPECT_NEAR(r.constraint_values(0), 25.0, 1e-6);
  EXPECT_NEAR(r.constraint_values(1), 40.0, 1e-6);
  EXPECT_LT(lagrangianGradient(p, r).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.iterations, 50);
}

TEST(IpoptNlp, Hs071WithQuasiNewtonHessianAgrees) {
  const NlpProblem p = test::hs071(false);
  const IpoptResult r = solveWithIpopt(p);
  ASSERT_TRUE(r.success) << r.status_text;
  EXPECT_NEAR(r.objective, 17.0140173, 1e-6);
  EXPECT_LT(lagrangianGradient(p, r).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST(IpoptNlp, RosenbrockConvergesToOneOne) {
  const IpoptResult r = solveWithIpopt(test::rosenbrock());
  ASSERT_TRUE(r.success) << r.status_text;
  EXPECT_NEAR(r.x(0), 1.0, 1e-7);
  EXPECT_NEAR(r.x(1), 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 0.0, 1e-12);
  EXPECT_EQ(r.constraint_multipliers.size(), 0);
}

TEST(IpoptNlp, EqualityQpMatchesClosedFormKkt) {
  // min 1/2 x'Qx + c'x  s.t.  A x = b:  [Q A'; A 0] [x; lambda] = [-c; b]  (Ipopt's sign).
  const int n = 6, m = 2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  auto random = [&](int r, int c) {
    return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(r, c, [&]() { return dist(rng); }));
  };
  const Eigen::MatrixXd mq = random(n, n);
  const Eigen::MatrixXd q = mq * mq.transpose() + Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd c = random(n, 1);
  const Eigen::MatrixXd a = random(m, n);
  const Eigen::VectorXd b = random(m, 1);

  NlpProblem p;
  p.n = n;
  p.m = m;
  p.x_lower = Eigen::VectorXd::Constant(n, -kNlpInfinity);
  p.x_upper = Eigen::VectorXd::Constant(n, kNlpInfinity);
  p.g_lower = b;
  p.g_upper = b;
  p.x0 = Eigen::VectorXd::Zero(n);
  p.objective = [&](const Eigen::VectorXd& x) { return 0.5 * x.dot(q * x) + c.dot(x); };
  p.gradient = [&](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) { g = q * x + c; };
  p.constraints = [&](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) { g = a * x; };
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      p.jacobian_structure.rows.push_back(i);
      p.jacobian_structure.cols.push_back(j);
    }
  }
  p.jacobian_values = [&](const Eigen::VectorXd&, double* v) {
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) v[i * n + j] = a(i, j);
    }
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      p.hessian_structure.rows.push_back(i);
      p.hessian_structure.cols.push_back(j);
    }
  }
  p.hessian_values = [&](const Eigen::VectorXd&, double sigma, const Eigen::VectorXd&, double* v) {
    int k = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) v[k++] = sigma * q(i, j);
    }
  };

  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = q;
  kkt.topRightCorner(n, m) = a.transpose();
  kkt.bottomLeftCorner(m, n) = a;
  Eigen::VectorXd rhs(n + m);
  rhs << -c, b;
  const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);

  IpoptOptions options;
  options.tolerance = 1e-10;
  const IpoptResult r = solveWithIpopt(p, options);
  ASSERT_TRUE(r.success) << r.status_text;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(r.x(i), sol(i), 1e-8) << "x" << i;
  for (int i = 0; i < m; ++i) EXPECT_NEAR(r.constraint_multipliers(i), sol(n + i), 1e-8) << i;
  EXPECT_NEAR(r.objective, p.objective(sol.head(n)), 1e-10);
  EXPECT_LE(r.iterations, 5);  // a convex QP with exact Hessian: a handful of Newton steps
}

TEST(IpoptNlp, ActiveBoundGivesPositiveBoundMultiplier) {
  // min (x - 3)^2 with x <= 1: solution x = 1, z_U = -f'(1) = 4.
  NlpProblem p;
  p.n = 1;
  p.x_lower = Eigen::VectorXd::Constant(1, -kNlpInfinity);
  p.x_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.g_lower.resize(0);
  p.g_upper.resize(0);
  p.x0 = Eigen::VectorXd::Zero(1);
  p.objective = [](const Eigen::VectorXd& x) { return (x(0) - 3.0) * (x(0) - 3.0); };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = 2.0 * (x(0) - 3.0);
  };
  p.hessian_structure = {{0}, {0}};
  p.hessian_values = [](const Eigen::VectorXd&, double sigma, const Eigen::VectorXd&, double* v) {
    v[0] = 2.0 * sigma;
  };
  const IpoptResult r = solveWithIpopt(p);
  ASSERT_TRUE(r.success) << r.status_text;
  EXPECT_NEAR(r.x(0), 1.0, 1e-7);
  EXPECT_NEAR(r.upper_bound_multipliers(0), 4.0, 1e-6);
  EXPECT_NEAR(r.lower_bound_multipliers(0), 0.0, 1e-12);
}

}  // namespace
}  // namespace loong::reference
