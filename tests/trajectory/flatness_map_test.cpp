// The flatness map checked against (a) the model equation itself, (b) finite differences of the
// attitude and thrust along a trajectory, (c) a forward RK4 simulation of
//   p' = v,  v' = g + R e3 c - R D R^T v,  q' = 1/2 q (x) [0, w]
// driven by the map's thrust and body rates, which must reproduce the polynomial.
#include "trajectory/flatness_map.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "test_problems.hpp"
#include "trajectory/minco_s3.hpp"

namespace loong::trajectory {
namespace {

constexpr double kG = 9.81;

FlatOutput flat_at(const PiecewiseQuintic& traj, double t, double yaw0, double yaw_rate) {
  FlatOutput f;
  f.velocity = traj.velocity(t);
  f.acceleration = traj.acceleration(t);
  f.jerk = traj.jerk(t);
  f.yaw = yaw0 + yaw_rate * t;
  f.yaw_rate = yaw_rate;
  return f;
}

// A 4-segment flight with speeds of several m/s, non-zero boundary velocity and tilts up to ~40°.
PiecewiseQuintic make_flight(MincoS3* minco) {
  Eigen::Matrix3Xd wp(3, 5);
  wp << 0.0, 3.0, 6.0, 7.0, 10.0,  //
      0.0, 1.0, -1.0, 2.0, 2.5,    //
      1.0, 1.5, 1.0, 2.0, 1.0;
  Eigen::VectorXd d(4);
  d << 1.2, 1.0, 0.9, 1.3;
  EXPECT_EQ(minco->solve(wp, d, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(2.0, 0.5, 0.0), Eigen::Vector3d::Zero()),
            Status::kOk);
  return minco->trajectory();
}

Eigen::Vector3d model_acceleration(const Eigen::Matrix3d& r, double c, const Eigen::Vector3d& v,
                                   const Eigen::Vector3d& drag) {
  return Eigen::Vector3d(0, 0, -kG) + r.col(2) * c - r * drag.asDiagonal() * r.transpose() * v;
}

TEST(FlatnessMap, HoverIsLevelWithThrustG) {
  FlatnessMap map(Eigen::Vector3d(0.3, 0.3, 0.5), kG);
  FlatOutput f;
  f.yaw = 0.7;
  FlatState s;
  ASSERT_EQ(map.compute(f, &s), Status::kOk);
  EXPECT_NEAR(s.thrust, kG, 1e-12);
  EXPECT_NEAR(s.body_rates.norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.attitude.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
  // Steady climb at 2 m/s against z drag 0.5: thrust g + 0.5 * 2.
  f.velocity = Eigen::Vector3d(0, 0, 2.0);
  ASSERT_EQ(map.compute(f, &s), Status::kOk);
  EXPECT_NEAR(s.thrust, kG + 1.0, 1e-12);
}

TEST(FlatnessMap, SatisfiesModelAndFiniteDifferences) {
  for (const Eigen::Vector3d& drag :
       {Eigen::Vector3d(0.3, 0.3, 0.5), Eigen::Vector3d(0.1, 0.6, 0.2), Eigen::Vector3d(0, 0, 0)}) {
    FlatnessMap map(drag, kG);
    MincoS3 minco(8);
    const PiecewiseQuintic traj = make_flight(&minco);
    const double yaw0 = 0.3, yaw_rate = 0.25;
    for (int k = 1; k < 40; ++k) {
      const double t = traj.total_duration() * k / 40.0, h = 1e-5;
      FlatState s, sp, sm;
      ASSERT_EQ(map.compute(flat_at(traj, t, yaw0, yaw_rate), &s), Status::kOk);
      ASSERT_EQ(map.compute(flat_at(traj, t + h, yaw0, yaw_rate), &sp), Status::kOk);
      ASSERT_EQ(map.compute(flat_at(traj, t - h, yaw0, yaw_rate), &sm), Status::kOk);
      // Model equation holds exactly, the rotation is orthonormal, the quaternion matches it.
      EXPECT_LT(
          (model_acceleration(s.rotation, s.thrust, traj.velocity(t), drag) - traj.acceleration(t))
              .norm(),
          1e-10);
      EXPECT_LT((s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_LT((s.attitude.toRotationMatrix() - s.rotation).norm(), 1e-12);
      // Heading: x_B projected on the horizontal plane points along the yaw angle.
      const Eigen::Vector3d xb = s.rotation.col(0);
      EXPECT_NEAR(std::atan2(xb.y(), xb.x()), yaw0 + yaw_rate * t, 1e-10);
      // Body rates from R^T R' by central differences.
      const Eigen::Matrix3d omega_hat =
          s.rotation.transpose() * (sp.rotation - sm.rotation) / (2 * h);
      const Eigen::Vector3d w_fd(omega_hat(2, 1), omega_hat(0, 2), omega_hat(1, 0));
      EXPECT_LT((s.body_rates - w_fd).norm(), 1e-6 * (1.0 + w_fd.norm())) << "t=" << t;
      EXPECT_NEAR(s.thrust_rate, (sp.thrust - sm.thrust) / (2 * h), 1e-5);
    }
  }
}

struct SimState {
  Eigen::Vector3d p, v;
  Eigen::Quaterniond q;
};

struct SimDerivative {
  Eigen::Vector3d dp, dv;
  Eigen::Vector4d dq;  // (w, x, y, z)
};

SimDerivative rhs(const SimState& x, double c, const Eigen::Vector3d& w,
                  const Eigen::Vector3d& drag) {
  SimDerivative d;
  d.dp = x.v;
  const Eigen::Matrix3d r = x.q.normalized().toRotationMatrix();
  d.dv = model_acceleration(r, c, x.v, drag);
  const Eigen::Quaterniond qw = x.q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  d.dq = 0.5 * Eigen::Vector4d(qw.w(), qw.x(), qw.y(), qw.z());
  return d;
}

SimState advance(const SimState& x, const SimDerivative& d, double h) {
  SimState y;
  y.p = x.p + h * d.dp;
  y.v = x.v + h * d.dv;
  y.q = Eigen::Quaterniond(x.q.w() + h * d.dq[0], x.q.x() + h * d.dq[1], x.q.y() + h * d.dq[2],
                           x.q.z() + h * d.dq[3]);
  return y;
}

TEST(FlatnessMap, ForwardSimulationReproducesThePolynomial) {
  const Eigen::Vector3d drag(0.3, 0.3, 0.5);
  FlatnessMap map(drag, kG);
  MincoS3 minco(8);
  const PiecewiseQuintic traj = make_flight(&minco);
  const double yaw0 = 0.1, yaw_rate = 0.2;
  auto inputs = [&](double t, double* c, Eigen::Vector3d* w) {
    FlatState s;
    EXPECT_EQ(map.compute(flat_at(traj, t, yaw0, yaw_rate), &s), Status::kOk);
    *c = s.thrust;
    *w = s.body_rates;
  };
  FlatState s0;
  ASSERT_EQ(map.compute(flat_at(traj, 0.0, yaw0, yaw_rate), &s0), Status::kOk);
  SimState x{traj.position(0.0), traj.velocity(0.0), s0.attitude};
  const double total = traj.total_duration();
  const int steps = 4400;  // h = 1 ms
  const double h = total / steps;
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    double c1, c2, c3;
    Eigen::Vector3d w1, w2, w3;
    inputs(t, &c1, &w1);
    inputs(t + 0.5 * h, &c2, &w2);
    inputs(t + h, &c3, &w3);
    const SimDerivative k1 = rhs(x, c1, w1, drag);
    const SimDerivative k2 = rhs(advance(x, k1, 0.5 * h), c2, w2, drag);
    const SimDerivative k3 = rhs(advance(x, k2, 0.5 * h), c2, w2, drag);
    const SimDerivative k4 = rhs(advance(x, k3, h), c3, w3, drag);
    SimDerivative sum;
    sum.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6.0;
    sum.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6.0;
    sum.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6.0;
    x = advance(x, sum, h);
    worst = std::max(worst, (x.p - traj.position(t + h)).norm());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT((x.v - traj.velocity(total)).norm(), 1e-6);
  FlatState s_end;
  ASSERT_EQ(map.compute(flat_at(traj, total, yaw0, yaw_rate), &s_end), Status::kOk);
  EXPECT_LT(x.q.normalized().angularDistance(s_end.attitude), 1e-6);
  // The trajectory is not trivial: it moves ~10 m and tilts.
  EXPECT_GT((traj.position(total) - traj.position(0.0)).norm(), 9.0);
}

TEST(FlatnessMap, ReportsSingularAndBadInput) {
  FlatnessMap map(Eigen::Vector3d::Zero(), kG);
  FlatOutput f;
  f.acceleration = Eigen::Vector3d(0, 0, -kG);  // free fall without drag: thrust axis undefined
  FlatState s;
  EXPECT_EQ(map.compute(f, &s), Status::kFlatnessSingular);
  f.acceleration = Eigen::Vector3d(0, 5.0, -kG);  // a - g = (0, 5, 0) parallel to y_C at yaw 0
  EXPECT_EQ(map.compute(f, &s), Status::kFlatnessSingular);
  f.acceleration.setZero();
  f.jerk.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(map.compute(f, &s), Status::kNonFiniteInput);
  EXPECT_THROW(FlatnessMap(Eigen::Vector3d(-0.1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(FlatnessMap(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace loong::trajectory
