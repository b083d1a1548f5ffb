// CVODE at default tolerances (1e-10 / 1e-12) against closed-form solutions, with each of the
// three Newton linear-solver set-ups: difference-quotient dense, analytic dense, analytic KLU.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "reference/cvode_integrator.hpp"
#include "test_ode_problems.hpp"

namespace loong::reference {
namespace {

using test::LinearOde;

constexpr double kAccuracy = 1e-9;

enum class Setup { kFiniteDifference, kDense, kSparse };

const char* name(Setup s) {
  switch (s) {
    case Setup::kFiniteDifference:
      return "finite-difference";
    case Setup::kDense:
      return "dense";
    case Setup::kSparse:
      return "KLU";
  }
  return "?";
}

// Integrates the linear ODE with the chosen Jacobian set-up; counts user Jacobian calls so the
// test knows the analytic path really ran.
IntegrationResult integrateLinear(const LinearOde& ode, Setup setup, const Eigen::VectorXd& x0,
                                  const Eigen::VectorXd& u, double t1, int* jacobian_calls,
                                  CvodeOptions options = {}) {
  CvodeIntegrator integrator(static_cast<int>(ode.a.rows()), static_cast<int>(u.size()), ode.rhs(),
                             options);
  if (setup == Setup::kDense) {
    integrator.setDenseJacobian([jac = ode.denseJacobian(), jacobian_calls](
                                    double t, const Eigen::VectorXd& x, const Eigen::VectorXd& uu,
                                    Eigen::Ref<Eigen::MatrixXd> out) {
      ++*jacobian_calls;
      jac(t, x, uu, out);
    });
  } else if (setup == Setup::kSparse) {
    integrator.setSparseJacobian(ode.pattern(), [jac = ode.sparseJacobian(), jacobian_calls](
                                                    double t, const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& uu, double* values) {
      ++*jacobian_calls;
      jac(t, x, uu, values);
    });
  }
  return integrator.integrate(x0, u, 0.0, t1);
}

void expectNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected, double tol,
                const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual(i), expected(i), tol) << what << " component " << i;
  }
}

class LinearOdeSetups : public ::testing::TestWithParam<Setup> {};

TEST_P(LinearOdeSetups, HarmonicOscillatorMatchesCosineSine) {
  const double omega = 2.0;
  LinearOde ode{(Eigen::Matrix2d() << 0, 1, -omega * omega, 0).finished(), Eigen::MatrixXd(2, 0)};
  const Eigen::Vector2d x0(1.0, 0.5);
  const double t = 3.0;  // almost one period at omega = 2
  int calls = 0;
  const auto r = integrateLinear(ode, GetParam(), x0, Eigen::VectorXd(0), t, &calls);
  ASSERT_TRUE(r.success) << r.message;
  const Eigen::Vector2d exact(x0(0) * std::cos(omega * t) + x0(1) / omega * std::sin(omega * t),
                              -x0(0) * omega * std::sin(omega * t) + x0(1) * std::cos(omega * t));
  expectNear(r.state, exact, kAccuracy, name(GetParam()));
  EXPECT_DOUBLE_EQ(r.time_reached, t);
  if (GetParam() != Setup::kFiniteDifference) {
    EXPECT_GT(calls, 0);
  }
}

TEST_P(LinearOdeSetups, ExponentialDecayMatchesExp) {
  // Three decoupled rates including a fast (stiff-ish) one.
  LinearOde ode{Eigen::Vector3d(-0.5, -3.0, -40.0).asDiagonal().toDenseMatrix(),
                Eigen::MatrixXd(3, 0)};
  const Eigen::Vector3d x0(2.0, -1.0, 4.0);
  const double t = 1.5;
  int calls = 0;
  const auto r = integrateLinear(ode, GetParam(), x0, Eigen::VectorXd(0), t, &calls);
  ASSERT_TRUE(r.success) << r.message;
  const Eigen::Vector3d exact(2.0 * std::exp(-0.5 * t), -std::exp(-3.0 * t),
                              4.0 * std::exp(-40.0 * t));
  expectNear(r.state, exact, kAccuracy, name(GetParam()));
}

TEST_P(LinearOdeSetups, FreeFallWithLinearDragMatchesClosedForm) {
  // p' = v, v' = g - c v per axis; the input is the (constant) gravity/thrust vector.
  const double c = 0.7;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6, 6);
  a.topRightCorner(3, 3).setIdentity();
  a.bottomRightCorner(3, 3) = -c * Eigen::Matrix3d::Identity();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(6, 3);
  b.bottomRows(3).setIdentity();
  LinearOde ode{a, b};
  Eigen::VectorXd x0(6);
  x0 << 1.0, -2.0, 10.0, 3.0, 0.5, 1.0;
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const double t = 2.5;
  int calls = 0;
  const auto r = integrateLinear(ode, GetParam(), x0, g, t, &calls);
  ASSERT_TRUE(r.success) << r.message;
  Eigen::VectorXd exact(6);
  for (int i = 0; i < 3; ++i) {
    const double v_inf = g(i) / c;
    const double dv = x0(3 + i) - v_inf;
    exact(i) = x0(i) + v_inf * t + dv * (1.0 - std::exp(-c * t)) / c;
    exact(3 + i) = v_inf + dv * std::exp(-c * t);
  }
  expectNear(r.state, exact, kAccuracy, name(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(AllJacobians, LinearOdeSetups,
                         ::testing::Values(Setup::kFiniteDifference, Setup::kDense, Setup::kSparse),
                         [](const auto& info) {
                           switch (info.param) {
                             case Setup::kFiniteDifference:
                               return std::string("FiniteDifference");
                             case Setup::kDense:
                               return std::string("Dense");
                             case Setup::kSparse:
                               return std::string("Klu");
                           }
                           return std::string("Unknown");
                         });

// Constant body rate: q(t) = q0 (x) exp(w t / 2), here built with Eigen's angle-axis.
Eigen::Vector4d quaternionClosedForm(const Eigen::Vector4d& q0, const Eigen::Vector3d& w,
                                     double t) {
  const Eigen::Quaterniond start(q0(0), q0(1), q0(2), q0(3));
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
  const Eigen::Quaterniond q = start * rotation;
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

TEST(CvodeQuaternion, ConstantBodyRateMatchesClosedFormForAllJacobians) {
  const Eigen::Vector3d w(0.8, -1.3, 2.1);
  const Eigen::Vector4d q0 = Eigen::Vector4d(0.9, 0.1, -0.3, 0.2).normalized();
  const double t = 2.0;
  const Eigen::Vector4d exact = quaternionClosedForm(q0, w, t);

  auto rhs = [](double, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                Eigen::Ref<Eigen::VectorXd> qdot) { test::quaternionRhs(q, u, qdot); };
  CvodeIntegrator fd(4, 3, rhs);
  const auto r_fd = fd.integrate(q0, w, 0.0, t);

  CvodeIntegrator dense(4, 3, rhs);
  dense.setDenseJacobian(
      [](double, const Eigen::VectorXd&, const Eigen::VectorXd& u,
         Eigen::Ref<Eigen::MatrixXd> jac) { jac = test::quaternionJacobian(u); });
  const auto r_dense = dense.integrate(q0, w, 0.0, t);

  // The Jacobian's diagonal is structurally zero; KLU must cope with CVODE adding I to it.
  Eigen::Matrix4d structure = Eigen::Matrix4d::Ones() - Eigen::Matrix4d::Identity();
  const SparsityCsc pattern = test::patternOf(structure);
  CvodeIntegrator sparse(4, 3, rhs);
  sparse.setSparseJacobian(
      pattern, [pattern](double, const Eigen::VectorXd&, const Eigen::VectorXd& u, double* values) {
        test::packValues(test::quaternionJacobian(u), pattern, values);
      });
  const auto r_sparse = sparse.integrate(q0, w, 0.0, t);

  for (const auto* r : {&r_fd, &r_dense, &r_sparse}) {
    ASSERT_TRUE(r->success) << r->message;
    expectNear(r->state, exact, kAccuracy, "quaternion");
    EXPECT_NEAR(r->state.norm(), 1.0, kAccuracy);  // the flow preserves the unit norm
  }
  expectNear(r_dense.state, r_sparse.state, 1e-11, "dense vs KLU");
  EXPECT_GT(r_sparse.stats.jacobian_evaluations, 0);
}

TEST(CvodeMethods, BdfHandlesAStiffDecayInFarFewerStepsThanAdams) {
  // Rates -1 and -1e4: the fast mode is gone after ~1e-3 s, then Adams is held back by stability
  // while BDF is not. Checks the method option reaches CVODE and BDF meets the accuracy too.
  LinearOde ode{Eigen::Vector2d(-1.0, -1e4).asDiagonal().toDenseMatrix(), Eigen::MatrixXd(2, 0)};
  const Eigen::Vector2d x0(1.0, 1.0);
  const double t = 5.0;
  CvodeOptions bdf;
  bdf.method = MultistepMethod::kBdf;
  CvodeOptions adams;
  adams.method = MultistepMethod::kAdams;
  int calls = 0;
  const auto r_bdf = integrateLinear(ode, Setup::kDense, x0, Eigen::VectorXd(0), t, &calls, bdf);
  const auto r_adams =
      integrateLinear(ode, Setup::kDense, x0, Eigen::VectorXd(0), t, &calls, adams);
  ASSERT_TRUE(r_bdf.success && r_adams.success) << r_bdf.message << r_adams.message;
  const Eigen::Vector2d exact(std::exp(-t), 0.0);
  expectNear(r_bdf.state, exact, kAccuracy, "BDF");
  expectNear(r_adams.state, exact, kAccuracy, "Adams");
  EXPECT_LT(3 * r_bdf.stats.steps, r_adams.stats.steps)
      << "BDF " << r_bdf.stats.steps << " steps, Adams " << r_adams.stats.steps;
}

TEST(CvodeKlu, StiffHeatEquationEigenmodeDecaysExactly) {
  // Semi-discrete heat equation u_i' = (u_{i-1} - 2 u_i + u_{i+1}) / h^2 with zero boundaries:
  // the eigenvector sin(k pi i h) decays exactly like exp(-lambda_k t), lambda_k =
  // 4 / h^2 sin^2(k pi h / 2). Tridiagonal (sparse) and stiff (lambda_max / lambda_1 ~ 1e3),
  // so this is the case KLU with BDF is meant for.
  const int n = 40;
  const double h = 1.0 / (n + 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = -2.0 / (h * h);
    if (i > 0) a(i, i - 1) = 1.0 / (h * h);
    if (i + 1 < n) a(i, i + 1) = 1.0 / (h * h);
  }
  LinearOde ode{a, Eigen::MatrixXd(n, 0)};
  const int k = 3;
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = std::sin(k * std::numbers::pi * (i + 1) * h);
  const double lambda = 4.0 / (h * h) * std::pow(std::sin(k * std::numbers::pi * h / 2.0), 2);
  const double t = 0.02;  // decays by exp(-lambda t) ~ 0.17
  CvodeOptions bdf;
  bdf.method = MultistepMethod::kBdf;
  int sparse_calls = 0, dense_calls = 0;
  const auto r_sparse =
      integrateLinear(ode, Setup::kSparse, x0, Eigen::VectorXd(0), t, &sparse_calls, bdf);
  const auto r_dense =
      integrateLinear(ode, Setup::kDense, x0, Eigen::VectorXd(0), t, &dense_calls, bdf);
  ASSERT_TRUE(r_sparse.success) << r_sparse.message;
  ASSERT_TRUE(r_dense.success) << r_dense.message;
  expectNear(r_sparse.state, x0 * std::exp(-lambda * t), kAccuracy, "KLU heat");
  expectNear(r_sparse.state, r_dense.state, 1e-11, "KLU vs dense heat");
  EXPECT_EQ(ode.pattern().nonZeros(), 3 * n - 2);
  EXPECT_GT(sparse_calls, 0);
}

TEST(CvodeTolerances, LooserToleranceGivesLargerButBoundedError) {
  // Checks that the tolerance options reach CVODE: 1e-4 must be visibly less accurate.
  LinearOde ode{(Eigen::Matrix2d() << 0, 1, -4.0, 0).finished(), Eigen::MatrixXd(2, 0)};
  const Eigen::Vector2d x0(1.0, 0.0);
  const double t = 3.0;
  const Eigen::Vector2d exact(std::cos(2.0 * t), -2.0 * std::sin(2.0 * t));
  CvodeOptions loose;
  loose.relative_tolerance = 1e-4;
  loose.absolute_tolerance = 1e-6;
  int calls = 0;
  const auto tight = integrateLinear(ode, Setup::kDense, x0, Eigen::VectorXd(0), t, &calls);
  const auto coarse = integrateLinear(ode, Setup::kDense, x0, Eigen::VectorXd(0), t, &calls, loose);
  ASSERT_TRUE(tight.success && coarse.success);
  const double tight_err = (tight.state - exact).norm();
  const double coarse_err = (coarse.state - exact).norm();
  EXPECT_GT(coarse_err, 100.0 * tight_err);
  EXPECT_LT(coarse_err, 1e-2);
  EXPECT_LT(coarse.stats.steps, tight.stats.steps);
}

}  // namespace
}  // namespace loong::reference
