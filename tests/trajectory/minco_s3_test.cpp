// MINCO s = 3 checked against (a) its interpolation/boundary conditions, (b) C^4 continuity at
// the junctions, (c) the closed-form rest-to-rest quintic, (d) an independent dense KKT solve of
// the minimum-jerk QP that only imposes C^2 continuity (C^3, C^4 must come out of optimality),
// (e) finite differences of the energy gradient, (f) bad input.
#include "trajectory/minco_s3.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "test_problems.hpp"

namespace loong::trajectory {
namespace {

using testing::random_problem;

// c^T Q c = int_0^T |d^3/dt^3 sum_j c_j t^j|^2 dt, built from the monomial integrals.
Eigen::Matrix<double, 6, 6> jerk_gram(double T) {
  Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();
  for (int j = 3; j < 6; ++j) {
    for (int k = 3; k < 6; ++k) {
      const double fj = j * (j - 1) * (j - 2), fk = k * (k - 1) * (k - 2);
      const int p = j + k - 5;
      q(j, k) = fj * fk * std::pow(T, p) / p;
    }
  }
  return q;
}

// Row vector r with r . c = d^order/dt^order sum_j c_j t^j at time t.
Eigen::Matrix<double, 1, 6> basis_row(double t, int order) {
  Eigen::Matrix<double, 1, 6> r = Eigen::Matrix<double, 1, 6>::Zero();
  for (int j = order; j < 6; ++j) {
    double f = 1.0;
    for (int m = 0; m < order; ++m) f *= j - m;
    r(j) = f * std::pow(t, j - order);
  }
  return r;
}

// Dense KKT solve of min sum_i c_i^T Q_i c_i s.t. boundary p,v,a, waypoints and C^2 continuity,
// one axis at a time. Returns 6M x 3 coefficients.
Eigen::MatrixXd dense_min_jerk(const testing::RandomProblem& p) {
  const int m = static_cast<int>(p.durations.size()), n = 6 * m;
  const int n_con = 6 + (m - 1) * 4;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + n_con, n + n_con);
  for (int i = 0; i < m; ++i) kkt.block(6 * i, 6 * i, 6, 6) = 2.0 * jerk_gram(p.durations[i]);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_con, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n_con, 3);
  int r = 0;
  const Eigen::Vector3d start[3] = {p.waypoints.col(0), p.v0, p.a0};
  const Eigen::Vector3d end[3] = {p.waypoints.col(m), p.vf, p.af};
  for (int k = 0; k < 3; ++k, ++r) {
    a.block(r, 0, 1, 6) = basis_row(0.0, k);
    b.row(r) = start[k].transpose();
  }
  for (int k = 0; k < 3; ++k, ++r) {
    a.block(r, 6 * (m - 1), 1, 6) = basis_row(p.durations[m - 1], k);
    b.row(r) = end[k].transpose();
  }
  for (int i = 0; i < m - 1; ++i) {
    a.block(r, 6 * i, 1, 6) = basis_row(p.durations[i], 0);
    b.row(r) = p.waypoints.col(i + 1).transpose();
    ++r;
    for (int k = 0; k < 3; ++k, ++r) {
      a.block(r, 6 * i, 1, 6) = basis_row(p.durations[i], k);
      a.block(r, 6 * (i + 1), 1, 6) = -basis_row(0.0, k);
    }
  }
  kkt.block(n, 0, n_con, n) = a;
  kkt.block(0, n, n, n_con) = a.transpose();
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + n_con, 3);
  rhs.bottomRows(n_con) = b;
  return kkt.fullPivLu().solve(rhs).topRows(n);
}

TEST(MincoS3, MeetsWaypointsAndBoundaryConditions) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const int m = 1 + static_cast<int>(seed % 8);
    auto p = random_problem(m, seed);
    MincoS3 minco(8);
    ASSERT_EQ(minco.solve(p.waypoints, p.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
    const PiecewiseQuintic& traj = minco.trajectory();
    ASSERT_EQ(traj.num_segments(), m);
    EXPECT_NEAR(traj.total_duration(), p.durations.sum(), 1e-12);
    for (int i = 0; i <= m; ++i) {
      const double t = i < m ? traj.start_time(i) : traj.total_duration();
      EXPECT_LT((traj.position(t) - p.waypoints.col(i)).norm(), 1e-9) << "waypoint " << i;
    }
    EXPECT_LT((traj.velocity(0.0) - p.v0).norm(), 1e-9);
    EXPECT_LT((traj.acceleration(0.0) - p.a0).norm(), 1e-9);
    EXPECT_LT((traj.velocity(traj.total_duration()) - p.vf).norm(), 1e-9);
    EXPECT_LT((traj.acceleration(traj.total_duration()) - p.af).norm(), 1e-9);
  }
}

TEST(MincoS3, ContinuousUpToSnapAtJunctions) {
  auto p = random_problem(8, 42);
  MincoS3 minco(16);
  ASSERT_EQ(minco.solve(p.waypoints, p.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
  const PiecewiseQuintic& traj = minco.trajectory();
  for (int i = 0; i + 1 < traj.num_segments(); ++i) {
    for (int order = 0; order <= 4; ++order) {
      const Eigen::Vector3d left = traj.segment_derivative(i, traj.duration(i), order);
      const Eigen::Vector3d right = traj.segment_derivative(i + 1, 0.0, order);
      EXPECT_LT((left - right).norm(), 1e-8 * (1.0 + left.norm()))
          << "junction " << i << " derivative " << order;
    }
    // Numerically across the junction as well: one-sided evaluations 1e-7 s apart agree.
    const double tj = traj.start_time(i + 1), h = 1e-7;
    EXPECT_LT((traj.jerk(tj - h) - traj.jerk(tj + h)).norm(), 1e-4);
    // Crackle (5th derivative) is not continuous in general: MINCO's conditions stop at 2s-2.
  }
}

TEST(MincoS3, SingleSegmentIsClosedFormRestToRestQuintic) {
  const Eigen::Vector3d p0(1.0, -2.0, 0.5), p1(4.0, 2.0, 1.5);
  const double T = 1.7;
  Eigen::Matrix3Xd wp(3, 2);
  wp << p0, p1;
  Eigen::VectorXd d(1);
  d << T;
  MincoS3 minco(4);
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  ASSERT_EQ(minco.solve(wp, d, z, z, z, z), Status::kOk);
  for (int k = 0; k <= 20; ++k) {
    const double t = T * k / 20.0, s = t / T;
    const double shape = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    const double shape_d = (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4)) / T;
    EXPECT_LT((minco.trajectory().position(t) - (p0 + shape * (p1 - p0))).norm(), 1e-12);
    EXPECT_LT((minco.trajectory().velocity(t) - shape_d * (p1 - p0)).norm(), 1e-11);
  }
  // Jerk energy of the rest-to-rest quintic: 720 |dp|^2 / T^5.
  EXPECT_NEAR(minco.jerk_energy(), 720.0 * (p1 - p0).squaredNorm() / std::pow(T, 5), 1e-9);
}

TEST(MincoS3, MatchesDenseKktOfMinimumJerkQp) {
  for (unsigned seed = 100; seed < 110; ++seed) {
    const int m = 2 + static_cast<int>(seed % 7);
    auto p = random_problem(m, seed);
    MincoS3 minco(8);
    ASSERT_EQ(minco.solve(p.waypoints, p.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
    const Eigen::MatrixXd dense = dense_min_jerk(p);
    for (int i = 0; i < m; ++i) {
      const Eigen::MatrixXd ours = minco.trajectory().coefficients(i).transpose();
      const Eigen::MatrixXd ref = dense.middleRows(6 * i, 6);
      EXPECT_LT((ours - ref).norm(), 1e-7 * (1.0 + ref.norm())) << "seed " << seed << " seg " << i;
    }
    // Same optimum value: the QP energy of the dense solution.
    double e_dense = 0.0;
    for (int i = 0; i < m; ++i) {
      const Eigen::MatrixXd c = dense.middleRows(6 * i, 6);
      e_dense += (c.transpose() * jerk_gram(p.durations[i]) * c).trace();
    }
    EXPECT_NEAR(minco.jerk_energy(), e_dense, 1e-7 * (1.0 + e_dense));
  }
}

TEST(MincoS3, EnergyGradientMatchesFiniteDifferences) {
  auto p = random_problem(5, 77);
  MincoS3 minco(8);
  auto energy = [&](const Eigen::Matrix3Xd& wp, const Eigen::VectorXd& d) {
    EXPECT_EQ(minco.solve(wp, d, p.v0, p.a0, p.vf, p.af), Status::kOk);
    return minco.jerk_energy();
  };
  const double e0 = energy(p.waypoints, p.durations);
  (void)e0;
  Eigen::Matrix3Xd gq(3, 4);
  Eigen::VectorXd gt(5);
  ASSERT_EQ(minco.energy_gradient(gq, gt), Status::kOk);
  const double h = 1e-6;
  for (int i = 1; i < 5; ++i) {
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3Xd wp = p.waypoints;
      wp(k, i) += h;
      const double ep = energy(wp, p.durations);
      wp(k, i) -= 2 * h;
      const double em = energy(wp, p.durations);
      const double fd = (ep - em) / (2 * h);
      EXPECT_NEAR(gq(k, i - 1), fd, 1e-5 * (1.0 + std::abs(fd))) << "q" << i << " axis " << k;
    }
  }
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXd d = p.durations;
    d[i] += h;
    const double ep = energy(p.waypoints, d);
    d[i] -= 2 * h;
    const double em = energy(p.waypoints, d);
    const double fd = (ep - em) / (2 * h);
    EXPECT_NEAR(gt[i], fd, 1e-5 * (1.0 + std::abs(fd))) << "T" << i;
  }
}

TEST(MincoS3, RejectsBadInput) {
  auto p = random_problem(3, 5);
  MincoS3 minco(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3Xd wp = p.waypoints;
  wp(1, 2) = nan;
  EXPECT_EQ(minco.solve(wp, p.durations, p.v0, p.a0, p.vf, p.af), Status::kNonFiniteInput);
  Eigen::VectorXd d = p.durations;
  d[1] = 0.0;
  EXPECT_EQ(minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af), Status::kNonPositiveDuration);
  d[1] = -1.0;
  EXPECT_EQ(minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af), Status::kNonPositiveDuration);
  d[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(minco.solve(p.waypoints, d, p.v0, p.a0, p.vf, p.af), Status::kNonFiniteInput);
  EXPECT_EQ(minco.solve(p.waypoints, p.durations, Eigen::Vector3d(nan, 0, 0), p.a0, p.vf, p.af),
            Status::kNonFiniteInput);
  auto big = random_problem(4, 6);
  EXPECT_EQ(minco.solve(big.waypoints, big.durations, p.v0, p.a0, p.vf, p.af),
            Status::kTooManySegments);
  EXPECT_EQ(minco.solve(p.waypoints.leftCols(3), p.durations, p.v0, p.a0, p.vf, p.af),
            Status::kNoSegments);
  // A failed solve keeps the previous solution untouched.
  ASSERT_EQ(minco.solve(p.waypoints, p.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
  const Eigen::Vector3d mid = minco.trajectory().position(1.0);
  EXPECT_EQ(minco.solve(wp, p.durations, p.v0, p.a0, p.vf, p.af), Status::kNonFiniteInput);
  EXPECT_EQ(minco.trajectory().position(1.0), mid);
  EXPECT_THROW(MincoS3 bad(0), std::invalid_argument);
  // Coincident waypoints are legal for MINCO (the allocator rejects them) and give finite output.
  Eigen::Matrix3Xd same = p.waypoints;
  same.col(2) = same.col(1);
  ASSERT_EQ(minco.solve(same, p.durations, p.v0, p.a0, p.vf, p.af), Status::kOk);
  EXPECT_TRUE(minco.trajectory().position(1.0).allFinite());
}

}  // namespace
}  // namespace loong::trajectory
