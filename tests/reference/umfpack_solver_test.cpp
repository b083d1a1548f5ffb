// UMFPACK oracle against Eigen's dense LU on random sparse systems, plus its failure reports.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "reference/umfpack_solver.hpp"

namespace loong::reference {
namespace {

// Random sparse matrix with a dominant diagonal (so it is safely non-singular) and the given
// fill fraction off the diagonal, as triplets with some duplicates to exercise summation.
SparseMatrixCsc randomSystem(int n, double fill, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::vector<int> rows, cols;
  std::vector<double> vals;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j || coin(rng) < fill) {
        rows.push_back(i);
        cols.push_back(j);
        vals.push_back(value(rng) + (i == j ? 0.5 * n * fill + 2.0 : 0.0));
      }
    }
  }
  // Duplicates of a few entries.
  for (int k = 0; k < n / 3; ++k) {
    rows.push_back(rows[k]);
    cols.push_back(cols[k]);
    vals.push_back(value(rng));
  }
  return SparseMatrixCsc::fromTriplets(n, n, rows, cols, vals);
}

TEST(UmfpackSolver, MatchesEigenDenseLuOnRandomSystems) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int n : {1, 5, 30, 120}) {
    for (double fill : {0.05, 0.3}) {
      const SparseMatrixCsc a = randomSystem(n, fill, rng);
      const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&]() { return value(rng); });
      const SparseSolveResult r = solveSparseUmfpack(a, b);
      ASSERT_TRUE(r.success) << r.message;
      const Eigen::VectorXd dense = a.toDense().partialPivLu().solve(b);
      EXPECT_LT((r.solution - dense).lpNorm<Eigen::Infinity>(),
                1e-11 * (1.0 + dense.lpNorm<Eigen::Infinity>()))
          << "n = " << n << ", fill = " << fill;
      EXPECT_LT(r.relative_residual, 1e-14);
      EXPECT_NEAR(r.residual_inf, (b - a.toDense() * r.solution).lpNorm<Eigen::Infinity>(), 1e-15);
      EXPECT_GT(r.reciprocal_condition, 0.0);
    }
  }
}

TEST(UmfpackSolver, SolvesAnIndefiniteKktSystem) {
  // Saddle-point matrix [H A'; A 0] with a zero block: needs pivoting, like a QP KKT system.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const int n = 8, m = 3;
  Eigen::MatrixXd h = Eigen::MatrixXd::NullaryExpr(n, n, [&]() { return value(rng); });
  h = h * h.transpose() + Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(m, n, [&]() { return value(rng); });
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt << h, a.transpose(), a, Eigen::MatrixXd::Zero(m, m);
  const Eigen::VectorXd rhs = Eigen::VectorXd::NullaryExpr(n + m, [&]() { return value(rng); });
  const SparseSolveResult r = solveSparseUmfpack(SparseMatrixCsc::fromDense(kkt), rhs);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LT((kkt * r.solution - rhs).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(UmfpackSolver, SingularMatrixIsReportedNotSolved) {
  // Two identical rows.
  Eigen::Matrix3d a;
  a << 1, 2, 3, 1, 2, 3, 0, 1, 4;
  const SparseSolveResult r =
      solveSparseUmfpack(SparseMatrixCsc::fromDense(a), Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, 1);  // UMFPACK_WARNING_singular_matrix
  EXPECT_NE(r.message.find("singular"), std::string::npos) << r.message;
  EXPECT_EQ(r.solution.size(), 0);
}

TEST(UmfpackSolver, NonFiniteDataIsRejected) {
  SparseMatrixCsc a = SparseMatrixCsc::fromDense(Eigen::Matrix2d::Identity());
  a.values[1] = std::numeric_limits<double>::infinity();
  const SparseSolveResult r = solveSparseUmfpack(a, Eigen::Vector2d(1, 1));
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos);
  const SparseSolveResult r2 = solveSparseUmfpack(
      SparseMatrixCsc::fromDense(Eigen::Matrix2d::Identity()), Eigen::Vector2d(NAN, 1));
  EXPECT_FALSE(r2.success);
  EXPECT_NE(r2.message.find("right-hand side"), std::string::npos);
}

TEST(UmfpackSolver, ShapeErrorsThrow) {
  const SparseMatrixCsc rect = SparseMatrixCsc::fromDense(Eigen::MatrixXd::Ones(2, 3));
  EXPECT_THROW(solveSparseUmfpack(rect, Eigen::Vector2d(1, 1)), std::invalid_argument);
  const SparseMatrixCsc sq = SparseMatrixCsc::fromDense(Eigen::Matrix2d::Identity());
  EXPECT_THROW(solveSparseUmfpack(sq, Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace loong::reference
