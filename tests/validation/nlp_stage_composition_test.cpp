// The Ipopt reference's stage composed at run time in C++ (validation/nlp_stage_composition.hpp)
// from the compiled one-sub-step functions equals the symbolic composition of the sub-steps
// (nlp_stage_function, interpreted) for 1, 2 and 3 sub-steps of Euler and RK4 on the default
// model: cost, gradient, F, J and the Hessian of sigma l + lambda'F, and the declared patterns
// hold every structural nonzero (for one sub-step they are the symbolic function's exactly).
#include "validation/nlp_stage_composition.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "airframe/airframe.hpp"
#include "ocp/nlp_functions.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "symbolic/eval.hpp"
#include "validation/flight_states.hpp"

namespace loong::validation {
namespace {

Eigen::MatrixXd dense(const sym::Sparsity& s, const std::vector<double>& v) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(s.rows, s.cols);
  for (int c = 0; c < s.cols; ++c)
    for (int e = s.colptr[c]; e < s.colptr[c + 1]; ++e)
      m(s.rowind[e], c) = v[static_cast<std::size_t>(e)];
  return m;
}

double rel(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff());
}

// Every structural nonzero of `want` (and every nonzero value of `m`) is in `pattern`.
void expect_covers(const sym::Sparsity& pattern, const sym::Sparsity& want,
                   const Eigen::MatrixXd& m, bool lower, const char* what) {
  for (int c = 0; c < want.cols; ++c)
    for (int e = want.colptr[c]; e < want.colptr[c + 1]; ++e)
      EXPECT_TRUE(pattern.has(want.rowind[e], c))
          << what << " (" << want.rowind[e] << "," << c << ")";
  for (int c = 0; c < m.cols(); ++c)
    for (int r = lower ? c : 0; r < m.rows(); ++r)
      if (m(r, c) != 0.0) {
        EXPECT_TRUE(pattern.has(r, c)) << what << " value (" << r << "," << c << ")";
      }
}

class NlpStageComposition : public ::testing::TestWithParam<std::tuple<airframe::Integrator, int>> {
};

TEST_P(NlpStageComposition, EqualsTheSymbolicComposition) {
  const auto [integrator, steps] = GetParam();
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.mpcc.integrator = integrator;
  af.mpcc.integrator_steps = steps;
  const ocp::OcpProblem pb = ocp::build_quadrotor_mpcc(af).problem;
  const int nx = pb.nx(), nu = pb.nu(), nz = nx + nu;
  const std::string tag = std::string(integrator == airframe::Integrator::RK4 ? "rk4_" : "euler_") +
                          std::to_string(steps);
  const auto dir = std::filesystem::path(LOONG_BINARY_DIR) / "nlp_stage_composition" / tag;
  std::filesystem::remove_all(dir);
  codegen::CModule module(pb.name + "_nlp_" + tag);
  ocp::emit_nlp_functions(pb, module);
  module.write(dir / "src");
  const CompiledCode code = CompiledCode::compile_folder(dir / "src", dir / "build", {}, "-O0");
  const ComposedNlpStage stage{code.function(pb.name + "_nlp_substep"),
                               code.function(pb.name + "_nlp_stage_cost"), nx, nu, steps};

  const FlightState state = flight_states(af).back();  // "mix": everything non-zero
  Eigen::VectorXd p(pb.np());
  p << 11.0, -3.0, 4.0, 1.5, 0.6, 0.8, 0.0;
  const double sigma = 0.7;
  Eigen::VectorXd lambda(nx);
  for (int i = 0; i < nx; ++i) lambda[i] = 40.0 * std::sin(1.0 + i);
  const NlpStageValues v =
      stage(state.x.data(), state.u.data(), p.data(), sigma, lambda.data(), {});

  const sym::Function fn = ocp::nlp_stage_function(pb);
  const auto ref = sym::Interpreter(fn)({{state.x.data(), state.x.data() + nx},
                                         {state.u.data(), state.u.data() + nu},
                                         {p.data(), p.data() + pb.np()},
                                         {sigma},
                                         {lambda.data(), lambda.data() + nx}});
  EXPECT_LE(std::abs(v.cost - ref[ocp::kNlpCost][0]) / std::max(1.0, std::abs(v.cost)), 1e-14);
  const auto col = [](const std::vector<double>& r) {
    return Eigen::Map<const Eigen::VectorXd>(r.data(), static_cast<Eigen::Index>(r.size()));
  };
  EXPECT_LE(rel(v.grad, col(ref[ocp::kNlpGrad])), 1e-13) << "grad";
  EXPECT_LE(rel(v.F, col(ref[ocp::kNlpF])), 1e-14) << "F";
  const sym::Sparsity& js = fn.outputs()[ocp::kNlpJac].sparsity;
  const sym::Sparsity& hs = fn.outputs()[ocp::kNlpHess].sparsity;
  EXPECT_LE(rel(v.J, dense(js, ref[ocp::kNlpJac])), 1e-13) << "J";
  const Eigen::MatrixXd lower = dense(hs, ref[ocp::kNlpHess]);
  Eigen::MatrixXd h = lower + lower.transpose();
  h.diagonal() = lower.diagonal();
  EXPECT_LE(rel(v.H, h), 1e-12) << "H";
  // Skipped outputs leave the others as they were.
  const NlpStageValues f_only = stage(state.x.data(), state.u.data(), p.data(), sigma,
                                      lambda.data(), {false, false, true, false, false});
  EXPECT_EQ(f_only.F, v.F);

  const ocp::NlpStagePatterns pat = ocp::composed_nlp_stage_patterns(pb);
  ASSERT_EQ(pat.jac.rows, nx);
  ASSERT_EQ(pat.jac.cols, nz);
  ASSERT_EQ(pat.hess.rows, nz);
  expect_covers(pat.jac, js, v.J, false, "J");
  expect_covers(pat.hess, hs, v.H, true, "H");
  if (steps == 1) {
    EXPECT_EQ(pat.jac, js);
    EXPECT_EQ(pat.hess, hs);
  }
}

INSTANTIATE_TEST_SUITE_P(StepsAndSchemes, NlpStageComposition,
                         ::testing::Combine(::testing::Values(airframe::Integrator::Euler,
                                                              airframe::Integrator::RK4),
                                            ::testing::Values(1, 2, 3)));

}  // namespace
}  // namespace loong::validation
