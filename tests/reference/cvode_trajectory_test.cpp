// Piecewise-constant (zero-order-hold) input trajectories against the interval-by-interval
// closed-form solution.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference/cvode_integrator.hpp"
#include "test_ode_problems.hpp"

namespace loong::reference {
namespace {

using test::LinearOde;

TEST(CvodeTrajectory, FirstOrderLagMatchesPiecewiseExponential) {
  // x' = -k x + u (component-wise), inputs switch at non-uniform grid times.
  const Eigen::Vector2d k(1.7, 6.0);
  LinearOde ode{(-k).asDiagonal().toDenseMatrix(), Eigen::Matrix2d::Identity()};
  const std::vector<double> grid = {0.0, 0.1, 0.35, 0.4, 1.0, 1.25};
  Eigen::MatrixXd inputs(2, 5);
  inputs << 1.0, -2.0, 0.5, 3.0, 0.0,  //
      -1.0, 4.0, 0.0, -0.5, 2.0;
  const Eigen::Vector2d x0(0.2, -0.4);

  CvodeIntegrator integrator(2, 2, ode.rhs());
  integrator.setSparseJacobian(ode.pattern(), ode.sparseJacobian());
  const TrajectoryResult r = integrator.integrateTrajectory(x0, grid, inputs);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_EQ(r.states.cols(), 6);
  EXPECT_EQ(r.completed_intervals, 5);

  Eigen::Vector2d x = x0;
  for (int j = 0; j < 5; ++j) {
    const double dt = grid[j + 1] - grid[j];
    for (int i = 0; i < 2; ++i) {
      const double steady = inputs(i, j) / k(i);
      x(i) = steady + (x(i) - steady) * std::exp(-k(i) * dt);
    }
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.states(i, j + 1), x(i), 1e-9) << "grid " << j + 1;
  }
  EXPECT_NEAR((r.last_state - x).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.time_reached, grid.back());
}

TEST(CvodeTrajectory, DoubleIntegratorMatchesPiecewiseParabola) {
  // p' = v, v' = a with a piecewise constant: exact polynomial pieces, and the kinks at the grid
  // points must not cost accuracy because the integrator restarts there.
  LinearOde ode{(Eigen::Matrix2d() << 0, 1, 0, 0).finished(), Eigen::Vector2d(0.0, 1.0)};
  const std::vector<double> grid = {0.0, 0.5, 1.0, 1.5, 2.0};
  Eigen::MatrixXd inputs(1, 4);
  inputs << 2.0, -4.0, 0.0, 1.0;
  CvodeIntegrator integrator(2, 1, ode.rhs());
  integrator.setDenseJacobian(ode.denseJacobian());
  const auto r = integrator.integrateTrajectory(Eigen::Vector2d(1.0, 0.0), grid, inputs);
  ASSERT_TRUE(r.success) << r.message;
  double p = 1.0, v = 0.0;
  for (int j = 0; j < 4; ++j) {
    const double dt = 0.5;
    p += v * dt + 0.5 * inputs(0, j) * dt * dt;
    v += inputs(0, j) * dt;
    EXPECT_NEAR(r.states(0, j + 1), p, 1e-9);
    EXPECT_NEAR(r.states(1, j + 1), v, 1e-9);
  }
}

TEST(CvodeTrajectory, NonAutonomousRhsSeesAbsoluteTime) {
  // x' = t u on a grid that does not start at 0: x_{k+1} = x_k + u_k (t_{k+1}^2 - t_k^2) / 2.
  auto rhs = [](double t, const Eigen::VectorXd&, const Eigen::VectorXd& u,
                Eigen::Ref<Eigen::VectorXd> xdot) { xdot(0) = t * u(0); };
  const std::vector<double> grid = {1.0, 1.5, 2.5, 4.0};
  Eigen::MatrixXd inputs(1, 3);
  inputs << 2.0, -1.0, 0.5;
  CvodeIntegrator integrator(1, 1, rhs);
  const auto r = integrator.integrateTrajectory(Eigen::VectorXd::Constant(1, 0.3), grid, inputs);
  ASSERT_TRUE(r.success) << r.message;
  double x = 0.3;
  for (int k = 0; k < 3; ++k) {
    x += inputs(0, k) * (grid[k + 1] * grid[k + 1] - grid[k] * grid[k]) / 2.0;
    EXPECT_NEAR(r.states(0, k + 1), x, 1e-9) << k;
  }
}

}  // namespace
}  // namespace loong::reference
