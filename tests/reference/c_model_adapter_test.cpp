// Generated-code calling convention through the adapters: a hand-written C-style forced
// oscillator x'' = -p0 x - p1 x' + u, integrated with its CSC Jacobian through KLU.

#include <gtest/gtest.h>

#include <cmath>

#include "reference/c_model_adapter.hpp"

namespace loong::reference {
namespace {

// in[0] = x (2), in[1] = u (1), in[2] = p (2); work[0] used as scratch like generated code does.
int oscillatorRhs(const double* const* in, double* const* out, double* work) {
  const double* x = in[0];
  work[0] = -in[2][0] * x[0] - in[2][1] * x[1];
  if (std::abs(x[0]) > 100.0) return 7;  // "domain error" of the generated function
  out[0][0] = x[1];
  out[0][1] = work[0] + in[1][0];
  return 0;
}

// CSC pattern: column 0 -> row 1; column 1 -> rows 0, 1.
int oscillatorJacobian(const double* const* in, double* const* out, double*) {
  out[0][0] = -in[2][0];
  out[0][1] = 1.0;
  out[0][2] = -in[2][1];
  return 0;
}

const SparsityCsc kPattern{2, 2, {0, 1, 3}, {1, 0, 1}};

TEST(GeneratedModelAdapter, ForcedOscillatorMatchesClosedForm) {
  const double omega = 3.0, force = 0.8;
  GeneratedModel model{2, 1, {omega * omega, 0.0}, 1};
  CvodeIntegrator integrator(2, 1, makeGeneratedRhs(oscillatorRhs, model));
  integrator.setSparseJacobian(kPattern, makeGeneratedSparseJacobian(oscillatorJacobian, model));
  const Eigen::Vector2d x0(0.5, -1.0);
  const double t = 1.7;
  const auto r = integrator.integrate(x0, Eigen::VectorXd::Constant(1, force), 0.0, t);
  ASSERT_TRUE(r.success) << r.message;
  const double shift = force / (omega * omega);
  const double pos =
      shift + (x0(0) - shift) * std::cos(omega * t) + x0(1) / omega * std::sin(omega * t);
  const double vel = -(x0(0) - shift) * omega * std::sin(omega * t) + x0(1) * std::cos(omega * t);
  EXPECT_NEAR(r.state(0), pos, 1e-9);
  EXPECT_NEAR(r.state(1), vel, 1e-9);
  EXPECT_GT(r.stats.jacobian_evaluations, 0);
}

TEST(GeneratedModelAdapter, ErrorCodeOfGeneratedFunctionIsReported) {
  GeneratedModel model{2, 1, {1.0, 0.0}, 1};
  CvodeIntegrator integrator(2, 1, makeGeneratedRhs(oscillatorRhs, model));
  const auto r =
      integrator.integrate(Eigen::Vector2d(500.0, 0.0), Eigen::VectorXd::Zero(1), 0.0, 1.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.flag_name, "CV_RHSFUNC_FAIL");
  EXPECT_NE(r.message.find("error code 7"), std::string::npos) << r.message;
}

TEST(GeneratedModelAdapter, RejectsNullFunctionAndBadSizes) {
  EXPECT_THROW(makeGeneratedRhs(nullptr, GeneratedModel{2, 1, {}, 0}), std::invalid_argument);
  EXPECT_THROW(makeGeneratedRhs(oscillatorRhs, GeneratedModel{0, 1, {}, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace loong::reference
