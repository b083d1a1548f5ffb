// The banded LU against Eigen's dense partial-pivoting LU on random banded matrices, including
// ones that need row interchanges (tiny diagonal).
#include "trajectory/banded_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace loong::trajectory {
namespace {

Eigen::MatrixXd random_banded(int n, int kl, int ku, std::mt19937* rng, bool small_diagonal) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) a(i, j) = u(*rng);
    if (small_diagonal) a(i, i) *= 1e-8;
  }
  return a;
}

TEST(BandedLU, SolvesLikeDenseLU) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6 + trial * 3, kl = 6, ku = 6;
    const Eigen::MatrixXd a = random_banded(n, kl, ku, &rng, trial % 2 == 1);
    Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
    BandedLU lu(n + 5, kl, ku);  // capacity larger than used on purpose
    ASSERT_EQ(lu.reset(n), Status::kOk);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) lu.at(i, j) = a(i, j);
    }
    ASSERT_EQ(lu.factorize(), Status::kOk);
    Eigen::MatrixXd x = b;
    lu.solve(x);
    const Eigen::MatrixXd x_dense = a.partialPivLu().solve(b);
    EXPECT_LT((x - x_dense).norm(), 1e-8 * (1.0 + x_dense.norm())) << "trial " << trial;
    EXPECT_LT((a * x - b).norm(), 1e-9 * (1.0 + b.norm())) << "trial " << trial;

    Eigen::MatrixXd y = b;
    lu.solve_transposed(y);
    EXPECT_LT((a.transpose() * y - b).norm(), 1e-9 * (1.0 + b.norm())) << "trial " << trial;
  }
}

TEST(BandedLU, ReportsSingularMatrix) {
  BandedLU lu(4, 1, 1);
  ASSERT_EQ(lu.reset(4), Status::kOk);
  lu.at(0, 0) = 1.0;
  lu.at(1, 1) = 1.0;
  lu.at(3, 3) = 1.0;  // row/column 2 all zero
  EXPECT_EQ(lu.factorize(), Status::kSingularSystem);
  EXPECT_EQ(lu.reset(5), Status::kTooManySegments);
}

}  // namespace
}  // namespace loong::trajectory
