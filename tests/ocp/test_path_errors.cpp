// Lag and contour errors of the linearised path against the true path (analytic line, circle).
#include <gtest/gtest.h>

#include <cmath>

#include "ocp/quadrotor_mpcc.hpp"
#include "ocp_test_util.hpp"

namespace loong::ocp {
namespace {

using test::bind;
using test::eval;
using test::operator+;

struct Errors {
  double lag;
  Eigen::Vector3d contour;
};

class PathErrors : public ::testing::Test {
 protected:
  QuadrotorMpcc mpcc = build_quadrotor_mpcc(airframe::Airframe::paper_default());
  models::StateLayout L{mpcc.problem.x.size() - 15};

  // Errors at position `pos` and progress `theta` with the path linearised at theta_hat.
  Errors errors(const Eigen::Vector3d& pos, double theta, double theta_hat,
                const Eigen::Vector3d& point, const Eigen::Vector3d& tangent) {
    Eigen::VectorXd x = test::flying_state(models::QuadrotorParams::paper_default());
    x.segment(L.p, 3) = pos;
    x[L.theta] = theta;
    Eigen::VectorXd p(QuadrotorMpcc::kNumParams);
    p << theta_hat, point, tangent;
    auto b = bind(mpcc.problem.x, x) + bind(mpcc.problem.p, p);
    Eigen::VectorXd c = eval(mpcc.contour_error, b);
    return {sym::evaluate(mpcc.lag_error, b), c};
  }
};

TEST_F(PathErrors, StraightLineIsExactForEveryTheta) {
  const Eigen::Vector3d a(1.0, -2.0, 0.5), b = Eigen::Vector3d(2.0, 1.0, -0.5).normalized();
  const Eigen::Vector3d pos(0.3, 0.9, 1.4);
  const double theta_hat = 0.8;
  for (double theta : {0.8, 0.3, 2.5}) {
    Errors e = errors(pos, theta, theta_hat, a + b * theta_hat, b);
    const Eigen::Vector3d diff = pos - (a + b * theta);
    const double lag = b.dot(diff);
    const Eigen::Vector3d contour = diff - lag * b;
    EXPECT_NEAR(e.lag, lag, 1e-13);
    EXPECT_LT((e.contour - contour).norm(), 1e-13);
    EXPECT_NEAR(e.contour.dot(b), 0.0, 1e-13);  // contour error is orthogonal to the path
  }
}

TEST_F(PathErrors, CircleAtThetaHatMatchesTrueErrors) {
  const Eigen::Vector3d c(0.5, -1.0, 2.0);
  const double radius = 3.0, theta_hat = 2.2;
  const double phi = theta_hat / radius;  // arc-length parametrisation
  const Eigen::Vector3d pd = c + radius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  const Eigen::Vector3d t(-std::sin(phi), std::cos(phi), 0.0);
  const Eigen::Vector3d pos(1.0, 2.0, 2.7);
  Errors e = errors(pos, theta_hat, theta_hat, pd, t);
  EXPECT_NEAR(e.lag, t.dot(pos - pd), 1e-13);
  EXPECT_LT((e.contour - (pos - pd - t.dot(pos - pd) * t)).norm(), 1e-13);
}

TEST_F(PathErrors, CircleErrorGrowsQuadraticallyAwayFromThetaHat) {
  // A point ON the circle at progress theta has true errors 0. The linearised path misses it by
  // the chord sagitta: e_c = R (1 - cos(delta/R)) towards the centre, e_l = R sin(delta/R) - delta.
  const Eigen::Vector3d c(0.5, -1.0, 2.0);
  const double radius = 3.0, theta_hat = 2.2;
  auto circle = [&](double th) {
    return Eigen::Vector3d(
        c + radius * Eigen::Vector3d(std::cos(th / radius), std::sin(th / radius), 0.0));
  };
  const Eigen::Vector3d t(-std::sin(theta_hat / radius), std::cos(theta_hat / radius), 0.0);
  double previous = 0.0;
  for (double delta : {0.4, 0.2, 0.1, 0.05}) {
    Errors e =
        errors(circle(theta_hat + delta), theta_hat + delta, theta_hat, circle(theta_hat), t);
    const double sagitta = radius * (1.0 - std::cos(delta / radius));
    EXPECT_NEAR(e.contour.norm(), sagitta, 1e-13);
    EXPECT_NEAR(e.lag, radius * std::sin(delta / radius) - delta, 1e-13);
    // Leading order delta^2 / (2R): within 1 % for these delta.
    EXPECT_NEAR(e.contour.norm() / (delta * delta), 1.0 / (2.0 * radius), 0.01 / (2.0 * radius));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / e.contour.norm(), 4.0, 0.02);  // halving delta
    }
    previous = e.contour.norm();
  }
}

}  // namespace
}  // namespace loong::ocp
