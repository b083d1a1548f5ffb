// Arc-length table against analytic lengths (straight rest-to-rest line, parabola), a circle
// flown by MINCO (2 pi R, and a brute-force polyline), inverse consistency, unit tangents that
// equal the finite-difference derivative dp/ds, curvature, and bad input.
#include "trajectory/arc_length_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "trajectory/minco_s3.hpp"

namespace loong::trajectory {
namespace {

double polyline_length(const PiecewiseQuintic& c, int n) {
  double len = 0.0;
  Eigen::Vector3d prev = c.position(0.0);
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3d p = c.position(c.total_duration() * k / n);
    len += (p - prev).norm();
    prev = p;
  }
  return len;
}

// p(t) = (t, t^2 / 2, 0) on [0, 2] as two segments in local time (tau = t - 1 on the second).
PiecewiseQuintic parabola() {
  PiecewiseQuintic c(4);
  PiecewiseQuintic::Coeffs c0 = PiecewiseQuintic::Coeffs::Zero(), c1 = c0;
  c0(0, 1) = 1.0;
  c0(1, 2) = 0.5;
  c1(0, 0) = 1.0;
  c1(0, 1) = 1.0;
  c1(1, 0) = 0.5;
  c1(1, 1) = 1.0;
  c1(1, 2) = 0.5;
  const double d[2] = {1.0, 1.0};
  const PiecewiseQuintic::Coeffs cs[2] = {c0, c1};
  EXPECT_EQ(c.set(2, d, cs), Status::kOk);
  return c;
}

double parabola_length(double t) {
  return 0.5 * (t * std::sqrt(1 + t * t) + std::asinh(t));
}

TEST(ArcLengthTable, StraightRestToRestLine) {
  Eigen::Matrix3Xd wp(3, 2);
  wp << 0.0, 3.0, 1.0, 5.0, -1.0, 1.0;
  Eigen::VectorXd d(1);
  d << 2.0;
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  MincoS3 minco(4);
  ASSERT_EQ(minco.solve(wp, d, z, z, z, z), Status::kOk);
  ArcLengthTable table(4);
  ASSERT_EQ(table.build(minco.trajectory()), Status::kOk);
  const double len = (wp.col(1) - wp.col(0)).norm();
  EXPECT_NEAR(table.total_length(), len, 1e-12 * len);
  // The quintic 10s^3 - 15s^4 + 6s^5 is symmetric: half the length at half the time.
  double t = 0.0;
  ASSERT_EQ(table.time_at(0.5 * len, &t), Status::kOk);
  EXPECT_NEAR(t, 1.0, 1e-10);
  // Tangent is the line direction everywhere, including the rest points at both ends.
  const Eigen::Vector3d dir = (wp.col(1) - wp.col(0)).normalized();
  for (double theta : {0.0, 0.1, 2.0, len}) {
    PathSample s;
    ASSERT_EQ(table.sample(theta, &s), Status::kOk);
    EXPECT_LT((s.tangent - dir).norm(), 1e-9) << theta;
    EXPECT_LT(s.curvature, 1e-6);
    EXPECT_LT((s.position - (wp.col(0) + theta * dir)).norm(), 1e-9);
  }
}

TEST(ArcLengthTable, ParabolaMatchesAnalyticLengthAndCurvature) {
  const PiecewiseQuintic c = parabola();
  ArcLengthTable table(4, 16);
  ASSERT_EQ(table.build(c), Status::kOk);
  EXPECT_NEAR(table.total_length(), parabola_length(2.0), 1e-12);
  for (int k = 0; k <= 20; ++k) {
    const double t = 2.0 * k / 20.0;
    double s = 0.0, t_back = 0.0;
    ASSERT_EQ(table.length_at(t, &s), Status::kOk);
    EXPECT_NEAR(s, parabola_length(t), 1e-12);
    ASSERT_EQ(table.time_at(parabola_length(t), &t_back), Status::kOk);
    EXPECT_NEAR(t_back, t, 1e-11);
    PathSample ps;
    ASSERT_EQ(table.sample(parabola_length(t), &ps), Status::kOk);
    EXPECT_NEAR(ps.curvature, std::pow(1 + t * t, -1.5), 1e-9);
    EXPECT_LT((ps.tangent - Eigen::Vector3d(1, t, 0).normalized()).norm(), 1e-9);
  }
}

TEST(ArcLengthTable, CircleFlownByMinco) {
  const int m = 16;
  const double r = 2.0, speed = 3.0, omega = speed / r;
  const double seg = 2 * std::numbers::pi / m;
  Eigen::Matrix3Xd wp(3, m + 1);
  for (int i = 0; i <= m; ++i)
    wp.col(i) = Eigen::Vector3d(r * std::cos(i * seg), r * std::sin(i * seg), 1.0);
  Eigen::VectorXd d = Eigen::VectorXd::Constant(m, seg / omega);
  const Eigen::Vector3d v(0, speed, 0), a(-speed * omega, 0, 0);
  MincoS3 minco(m);
  ASSERT_EQ(minco.solve(wp, d, v, a, v, a), Status::kOk);
  const PiecewiseQuintic& c = minco.trajectory();
  ArcLengthTable table(m, 16);
  ASSERT_EQ(table.build(c), Status::kOk);
  // The curve stays within this radial band; the length of any curve in it is 2 pi R to within
  // about the same relative amount.
  double max_radial = 0.0;
  for (int k = 0; k <= 4000; ++k) {
    const Eigen::Vector3d p = c.position(c.total_duration() * k / 4000);
    max_radial = std::max(max_radial, std::abs(p.head<2>().norm() - r) / r);
  }
  EXPECT_LT(max_radial, 1e-4);
  EXPECT_NEAR(table.total_length(), 2 * std::numbers::pi * r, 5e-4 * 2 * std::numbers::pi * r);
  // Independent oracle: a 200k-point polyline (error ~ L / n^2 * curvature scale).
  EXPECT_NEAR(table.total_length(), polyline_length(c, 200000), 1e-8);

  // Stage sampling: unit tangents equal dp/ds by central differences; curvature ~ 1/R.
  double thetas[20];
  PathSample out[20];
  for (int k = 0; k < 20; ++k) thetas[k] = 0.3 + 0.6 * k;
  ASSERT_EQ(table.sample_stages(thetas, 20, out), Status::kOk);
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR(out[k].tangent.norm(), 1.0, 1e-14);
    EXPECT_NEAR(out[k].theta, thetas[k], 0.0);
    PathSample lo, hi;
    const double h = 1e-5;
    ASSERT_EQ(table.sample(thetas[k] - h, &lo), Status::kOk);
    ASSERT_EQ(table.sample(thetas[k] + h, &hi), Status::kOk);
    EXPECT_LT(((hi.position - lo.position) / (2 * h) - out[k].tangent).norm(), 1e-7);
    EXPECT_NEAR(out[k].curvature, 1.0 / r, 0.01 / r);
  }
}

TEST(ArcLengthTable, ClampsAndRejectsBadInput) {
  ArcLengthTable table(2);
  double t = 0.0;
  EXPECT_EQ(table.time_at(0.0, &t), Status::kNotReady);
  PathSample s;
  EXPECT_EQ(table.sample(0.0, &s), Status::kNotReady);
  PiecewiseQuintic empty(2);
  EXPECT_EQ(table.build(empty), Status::kNotReady);
  const PiecewiseQuintic c = parabola();
  ASSERT_EQ(table.build(c), Status::kOk);
  EXPECT_EQ(table.time_at(std::numeric_limits<double>::quiet_NaN(), &t), Status::kNonFiniteInput);
  EXPECT_EQ(table.sample(std::numeric_limits<double>::infinity(), &s), Status::kNonFiniteInput);
  ASSERT_EQ(table.sample(100.0, &s), Status::kOk);  // beyond the end: clamped to the end point
  EXPECT_NEAR(s.theta, table.total_length(), 0.0);
  EXPECT_LT((s.position - Eigen::Vector3d(2.0, 2.0, 0.0)).norm(), 1e-10);
  ASSERT_EQ(table.sample(-1.0, &s), Status::kOk);
  EXPECT_LT(s.position.norm(), 1e-12);
  ArcLengthTable small(1);
  EXPECT_EQ(small.build(c), Status::kTooManySegments);
  EXPECT_THROW(ArcLengthTable(0), std::invalid_argument);
  // PiecewiseQuintic::set validates too.
  PiecewiseQuintic q(2);
  const double bad[1] = {0.0};
  const PiecewiseQuintic::Coeffs z = PiecewiseQuintic::Coeffs::Zero();
  EXPECT_EQ(q.set(1, bad, &z), Status::kNonPositiveDuration);
}

}  // namespace
}  // namespace loong::trajectory
