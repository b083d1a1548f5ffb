// Seidel LP against brute force: the optimum of a bounded feasible LP is attained at a vertex,
// and every vertex is the solution of d linearly independent active constraints. Enumerating all
// d-subsets gives an independent oracle for the optimal value and for feasibility.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "corridor/seidel_lp.hpp"

namespace loong::corridor {
namespace {

struct BruteForce {
  bool feasible = false;
  double value = std::numeric_limits<double>::infinity();
};

// Enumerates all vertices of {A x <= b} (A is bounded by construction below).
BruteForce brute_force(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& c) {
  const int n = static_cast<int>(A.rows()), d = static_cast<int>(A.cols());
  BruteForce out;
  std::vector<int> idx(d);
  for (int i = 0; i < d; ++i) idx[i] = i;
  while (true) {
    Eigen::MatrixXd M(d, d);
    Eigen::VectorXd r(d);
    for (int i = 0; i < d; ++i) {
      M.row(i) = A.row(idx[i]);
      r(i) = b(idx[i]);
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    if (lu.rank() == d) {
      const Eigen::VectorXd x = lu.solve(r);
      if (((A * x - b).array() <= 1e-9).all()) {
        out.feasible = true;
        out.value = std::min(out.value, c.dot(x));
      }
    }
    int k = d - 1;
    while (k >= 0 && idx[k] == n - d + k) --k;
    if (k < 0) break;
    ++idx[k];
    for (int j = k + 1; j < d; ++j) idx[j] = idx[j - 1] + 1;
  }
  return out;
}

// Random LP: a bounding box (so the LP is bounded) plus random half-spaces that may cut away
// everything (so both feasible and infeasible cases occur).
void random_lp(std::mt19937& rng, int d, int n, Eigen::MatrixXd& A, Eigen::VectorXd& b,
               Eigen::VectorXd& c) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-0.6, 1.0);
  A.resize(2 * d + n, d);
  b.resize(2 * d + n);
  for (int j = 0; j < d; ++j) {
    A.row(2 * j).setZero();
    A(2 * j, j) = 1.0;
    b(2 * j) = 3.0;
    A.row(2 * j + 1).setZero();
    A(2 * j + 1, j) = -1.0;
    b(2 * j + 1) = 3.0;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) A(2 * d + i, j) = N(rng);
    b(2 * d + i) = U(rng) * A.row(2 * d + i).norm();
  }
  c.resize(d);
  for (int j = 0; j < d; ++j) c(j) = N(rng);
}

void compare_with_brute_force(int d, int trials) {
  std::mt19937 rng(1234 + d);
  SeidelLp lp;
  int feasible = 0, infeasible = 0;
  for (int t = 0; t < trials; ++t) {
    Eigen::MatrixXd A;
    Eigen::VectorXd b, c, x;
    random_lp(rng, d, 4 + t % (d == 4 ? 8 : 12), A, b, c);
    const BruteForce ref = brute_force(A, b, c);
    const LpStatus st = lp.minimize(A, b, c, x);
    if (ref.feasible) {
      ++feasible;
      ASSERT_EQ(st, LpStatus::kOptimal) << "trial " << t;
      EXPECT_NEAR(c.dot(x), ref.value, 1e-7) << "trial " << t;
      EXPECT_LE((A * x - b).maxCoeff(), 1e-8) << "trial " << t;
    } else {
      ++infeasible;
      EXPECT_EQ(st, LpStatus::kInfeasible) << "trial " << t;
    }
  }
  // The generator must exercise both branches for the comparison to mean anything.
  EXPECT_GT(feasible, trials / 10);
  EXPECT_GT(infeasible, trials / 20);
}

TEST(SeidelLp, MatchesVertexEnumeration2D) {
  compare_with_brute_force(2, 300);
}
TEST(SeidelLp, MatchesVertexEnumeration3D) {
  compare_with_brute_force(3, 250);
}
TEST(SeidelLp, MatchesVertexEnumeration4D) {
  compare_with_brute_force(4, 100);
}

TEST(SeidelLp, DeterministicForFixedSeed) {
  std::mt19937 rng(7);
  Eigen::MatrixXd A;
  Eigen::VectorXd b, c, x1, x2;
  random_lp(rng, 3, 30, A, b, c);
  c.setZero();  // degenerate objective: many optima, the answer must still repeat exactly
  c(0) = 1.0;
  SeidelLp lp1, lp2;
  const LpStatus s1 = lp1.minimize(A, b, c, x1);
  const LpStatus s2 = lp2.minimize(A, b, c, x2);
  ASSERT_EQ(s1, s2);
  if (s1 == LpStatus::kOptimal) {
    EXPECT_EQ(x1, x2);
    lp1.minimize(A, b, c, x2);
    EXPECT_EQ(x1, x2);
  }
}

TEST(SeidelLp, ReportsUnbounded) {
  // minimise -x - y subject to x <= y + 1 (and nothing else bounding x + y).
  Eigen::MatrixXd A(1, 2);
  A << 1, -1;
  Eigen::VectorXd b(1), c(2), x;
  b << 1;
  c << -1, -1;
  SeidelLp lp;
  EXPECT_EQ(lp.minimize(A, b, c, x), LpStatus::kUnbounded);
  // With a flat objective along the free direction the optimum value is finite.
  c << -1, 1;
  EXPECT_EQ(lp.minimize(A, b, c, x), LpStatus::kOptimal);
  EXPECT_NEAR(c.dot(x), -1.0, 1e-9);
}

TEST(SeidelLp, ReportsInfeasibleParallelRows) {
  Eigen::MatrixXd A(2, 3);
  A << 1, 0, 0, -1, 0, 0;
  Eigen::VectorXd b(2), c(3), x;
  b << -1, -1;  // x <= -1 and x >= 1
  c << 0, 0, 1;
  SeidelLp lp;
  EXPECT_EQ(lp.minimize(A, b, c, x), LpStatus::kInfeasible);
}

TEST(SeidelLp, RejectsBadInput) {
  Eigen::MatrixXd A(1, 3);
  A << 1, std::nan(""), 0;
  Eigen::VectorXd b(1), c(3), x;
  b << 1;
  c << 1, 0, 0;
  SeidelLp lp;
  EXPECT_EQ(lp.minimize(A, b, c, x), LpStatus::kInvalidInput);
  Eigen::MatrixXd A5 = Eigen::MatrixXd::Identity(5, 5);
  Eigen::VectorXd b5 = Eigen::VectorXd::Ones(5), c5 = Eigen::VectorXd::Ones(5);
  EXPECT_EQ(lp.minimize(A5, b5, c5, x), LpStatus::kInvalidInput);
  double dummy = 0.0;
  EXPECT_EQ(lp.minimize(0, 0, nullptr, nullptr, &dummy, &dummy), LpStatus::kInvalidInput);
}

}  // namespace
}  // namespace loong::corridor
