// Euler and RK4 steps against independent Eigen integrators on the interpreter-evaluated rhs.
#include "ocp/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ocp_test_util.hpp"

namespace loong::ocp {
namespace {

using test::bind;
using test::eval;
using test::operator+;

struct Rhs {
  models::QuadrotorModel model = models::build_quadrotor(models::QuadrotorParams::paper_default());
  Eigen::VectorXd operator()(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    return eval(model.xdot, bind(model.x, x) + bind(model.u, u));
  }
};

void expect_close(const Eigen::VectorXd& got, const Eigen::VectorXd& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (int i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], tol * std::max(1.0, std::abs(want[i]))) << "entry " << i;
  }
}

TEST(Integrator, EulerMatchesEigenEuler) {
  Rhs f;
  const double dt = 0.03;
  Eigen::VectorXd x = test::flying_state(f.model.params), u = test::some_input(f.model.params);
  sym::Mat step = discretise(f.model.xdot, f.model.x, f.model.u, dt, Integrator::Euler);
  expect_close(eval(step, bind(f.model.x, x) + bind(f.model.u, u)), x + dt * f(x, u), 1e-12);
}

TEST(Integrator, Rk4MatchesEigenRk4) {
  Rhs f;
  Eigen::VectorXd x = test::flying_state(f.model.params), u = test::some_input(f.model.params);
  for (double dt : {0.03, 0.2}) {
    sym::Mat step = discretise(f.model.xdot, f.model.x, f.model.u, dt, Integrator::RK4);
    Eigen::VectorXd k1 = f(x, u), k2 = f(x + 0.5 * dt * k1, u), k3 = f(x + 0.5 * dt * k2, u),
                    k4 = f(x + dt * k3, u);
    Eigen::VectorXd want = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    Eigen::VectorXd got = eval(step, bind(f.model.x, x) + bind(f.model.u, u));
    expect_close(got, want, 1e-12);
    // RK4 differs from Euler at O(dt^2): the test would catch an Euler in disguise.
    EXPECT_GT((got - (x + dt * k1)).norm(), 1e-6);
  }
}

TEST(Integrator, Rk4IsFourthOrderOnLinearDecay) {
  // x' = -x: one RK4 step is the degree-4 Taylor polynomial of exp(-dt).
  sym::Mat x = sym::Mat::symbols("x", 1), u = sym::Mat::symbols("u", 1);
  const double dt = 0.1;
  sym::Mat step = discretise(-x, x, u, dt, Integrator::RK4);
  double want = 1 - dt + dt * dt / 2 - dt * dt * dt / 6 + dt * dt * dt * dt / 24;
  EXPECT_NEAR(sym::evaluate(step[0], {{x[0], 1.0}}), want, 1e-15);
}

TEST(Integrator, SubStepsComposeTheSchemeWithHalfTheStep) {
  Rhs f;
  const double dt = 0.2;
  Eigen::VectorXd x = test::flying_state(f.model.params), u = test::some_input(f.model.params);
  auto rk4 = [&](const Eigen::VectorXd& x0, double h) {
    Eigen::VectorXd k1 = f(x0, u), k2 = f(x0 + 0.5 * h * k1, u), k3 = f(x0 + 0.5 * h * k2, u),
                    k4 = f(x0 + h * k3, u);
    return Eigen::VectorXd(x0 + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4));
  };
  const auto env = bind(f.model.x, x) + bind(f.model.u, u);
  const Eigen::VectorXd two =
      eval(discretise(f.model.xdot, f.model.x, f.model.u, dt, Integrator::RK4, 2), env);
  expect_close(two, rk4(rk4(x, dt / 2), dt / 2), 1e-12);
  const Eigen::VectorXd euler3 =
      eval(discretise(f.model.xdot, f.model.x, f.model.u, dt, Integrator::Euler, 3), env);
  Eigen::VectorXd e = x;
  for (int i = 0; i < 3; ++i) e = e + dt / 3 * f(e, u);
  expect_close(euler3, e, 1e-12);
  // Not the single step: the composition is really there.
  EXPECT_GT((two - rk4(x, dt)).norm(), 1e-9);
}

TEST(Integrator, SubStepsShrinkRk4ErrorOnLinearDecay) {
  // x' = -x from 1 over dt = 0.5: the error of m RK4 sub-steps falls like m^-4.
  sym::Mat x = sym::Mat::symbols("x", 1), u = sym::Mat::symbols("u", 1);
  const double dt = 0.5, exact = std::exp(-dt);
  const double e1 = std::abs(
      sym::evaluate(discretise(-x, x, u, dt, Integrator::RK4, 1)[0], {{x[0], 1.0}}) - exact);
  const double e2 = std::abs(
      sym::evaluate(discretise(-x, x, u, dt, Integrator::RK4, 2)[0], {{x[0], 1.0}}) - exact);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Integrator, RejectsBadArguments) {
  sym::Mat x = sym::Mat::symbols("x", 2), u = sym::Mat::symbols("u", 1);
  EXPECT_THROW(discretise(x.segment(0, 1), x, u, 0.1, Integrator::Euler), sym::SymbolicError);
  EXPECT_THROW(discretise(x, x, u, 0.0, Integrator::RK4), sym::SymbolicError);
  EXPECT_THROW(discretise(x, x, u, std::nan(""), Integrator::RK4), sym::SymbolicError);
  EXPECT_THROW(discretise(x, x, u, 0.1, Integrator::RK4, 0), sym::SymbolicError);
  EXPECT_THROW(discretise(x, x, u, 0.1, Integrator::Euler, 17), sym::SymbolicError);
}

}  // namespace
}  // namespace loong::ocp
