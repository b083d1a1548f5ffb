// The generated <name>_stage and <name>_stage_hess compose one integrator sub-step at run time
// (ocp/substep_composition.hpp). Compiled as strict C99, they must equal the symbolic
// composition (stage_function / stage_hessian_function, the sub-steps substituted into one
// expression graph, evaluated by the interpreter) for 1, 2 and 3 sub-steps of both schemes on the
// default model: with one sub-step that is the solver's previous code, to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "../support/c_build.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "ocp/stage_functions.hpp"
#include "ocp/substep_composition.hpp"
#include "ocp_test_util.hpp"
#include "symbolic/ad.hpp"

namespace loong::ocp {
namespace {

using CFn = int(const double* const*, double* const*, double*);

struct Emitted {
  std::unique_ptr<loong::test::SharedObject> so;
  CFn* stage = nullptr;
  CFn* hess = nullptr;
  int stage_work = 0, hess_work = 0;
};

Emitted emit_and_compile(const OcpProblem& pb, const std::string& tag) {
  codegen::CModule module("compose_" + tag);
  emit_ocp_stage_functions(pb, module);
  emit_ocp_hessian_functions(pb, module);
  const auto dir = loong::test::scratch_dir("compose_" + tag);
  module.write(dir);
  Emitted e;
  // -O0: an RK4 Hessian takes ~30 s to optimise; the strict warning flags still apply.
  e.so = std::make_unique<loong::test::SharedObject>(dir / ("compose_" + tag + ".c"),
                                                     dir / ("compose_" + tag + ".so"), "-O0");
  e.stage = e.so->get<CFn>(pb.name + "_stage");
  e.hess = e.so->get<CFn>(pb.name + "_stage_hess");
  for (const auto& f : module.functions()) {
    if (f.name == pb.name + "_stage") e.stage_work = f.work_size;
    if (f.name == pb.name + "_stage_hess") e.hess_work = f.work_size;
  }
  return e;
}

// Calls fn with the outputs whose size is > 0 (size 0: NULL, the output is skipped).
std::vector<std::vector<double>> call(CFn* fn, const std::vector<const double*>& in,
                                      const std::vector<int>& out_sizes, int work_size) {
  std::vector<std::vector<double>> out;
  std::vector<double*> op;
  for (int n : out_sizes) out.emplace_back(static_cast<std::size_t>(n), std::nan(""));
  for (auto& o : out) op.push_back(o.empty() ? nullptr : o.data());
  std::vector<double> work(static_cast<std::size_t>(std::max(work_size, 1)), std::nan(""));
  EXPECT_EQ(fn(in.data(), op.data(), work.data()), 0);
  return out;
}

// Max |got - want| relative to max(1, max |want|) of the output: rounding of the different
// evaluation orders, not of each tiny entry.
double block_err(const std::vector<double>& got, const std::vector<double>& want) {
  double scale = 1.0, err = 0.0;
  for (double w : want) scale = std::max(scale, std::abs(w));
  for (std::size_t i = 0; i < got.size(); ++i) {
    err = std::max(err, std::abs(got[i] - want[i]));
    if (std::isnan(got[i])) err = INFINITY;
  }
  return err / scale;
}

class SubstepComposition : public ::testing::TestWithParam<std::tuple<airframe::Integrator, int>> {
};

TEST_P(SubstepComposition, EqualsTheSymbolicComposition) {
  const auto [integrator, steps] = GetParam();
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.mpcc.integrator = integrator;
  af.mpcc.integrator_steps = steps;
  const OcpProblem pb = build_quadrotor_mpcc(af).problem;
  const int nx = pb.nx(), nu = pb.nu(), np = pb.np();
  const std::string tag = std::string(integrator == airframe::Integrator::RK4 ? "rk4_" : "euler_") +
                          std::to_string(steps);
  const Emitted e = emit_and_compile(pb, tag);

  // An agile state (fast rotation) so that sub-steps change the answer measurably.
  Eigen::VectorXd x = test::flying_state(af.params), u = test::some_input(af.params);
  const models::StateLayout L(af.params.n_rotors());
  x.segment(L.w, 3) << 6.0, -4.5, 0.25;
  Eigen::VectorXd p(QuadrotorMpcc::kNumParams);
  const Eigen::Vector3d tangent = Eigen::Vector3d(0.6, 0.7, -0.2).normalized();
  p << 1.5, 0.1, -1.0, 2.3, tangent;
  Eigen::VectorXd lambda(nx);
  for (int i = 0; i < nx; ++i) lambda[i] = 30.0 * std::sin(1.0 + 0.7 * i);
  const std::vector<double> xs(x.data(), x.data() + nx), us(u.data(), u.data() + nu),
      ps(p.data(), p.data() + np), ls(lambda.data(), lambda.data() + nx);

  const std::vector<int> sizes{nx, nx * nx, nx * nu, nx * nx, nu * nx, nu * nu, nx, nu, 1};
  const auto out = call(e.stage, {xs.data(), us.data(), ps.data()}, sizes, e.stage_work);
  const auto ref = sym::Interpreter(stage_function(pb))({xs, us, ps});
  const char* names[] = {"F", "A", "B", "Q", "S", "R", "q", "r", "cost"};
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_LE(block_err(out[k], ref[k]), 1e-13) << names[k] << ", " << steps << " sub-steps";
  }
  // The sub-steps matter at this state: one step of dt differs from the composed ones.
  if (steps > 1) {
    airframe::Airframe one = af;
    one.mpcc.integrator_steps = 1;
    const auto f1 =
        sym::Interpreter(stage_function(build_quadrotor_mpcc(one).problem))({xs, us, ps})[kF];
    EXPECT_GT(block_err(f1, ref[kF]), 1e-9) << "sub-steps do not change F";
  }

  // Skipped outputs (as the line search and shift() call it): the rest is unchanged.
  const auto partial =
      call(e.stage, {xs.data(), us.data(), ps.data()}, {nx, 0, 0, 0, 0, 0, 0, 0, 1}, e.stage_work);
  EXPECT_EQ(partial[kF], out[kF]);
  EXPECT_EQ(partial[kStageCost], out[kStageCost]);
  const auto jac_only = call(e.stage, {xs.data(), us.data(), ps.data()},
                             {0, nx * nx, nx * nu, 0, 0, 0, 0, 0, 0}, e.stage_work);
  EXPECT_EQ(jac_only[kA], out[kA]);
  EXPECT_EQ(jac_only[kB], out[kB]);

  // Exact Hessian of l + lambda'F by the adjoint recursion against the symbolic Hessian.
  const auto hess = call(e.hess, {xs.data(), us.data(), ps.data(), ls.data()},
                         {nx * nx, nu * nx, nu * nu}, e.hess_work);
  const auto href = sym::Interpreter(stage_hessian_function(pb))({xs, us, ps, ls});
  const char* hnames[] = {"Q", "S", "R"};
  for (std::size_t k = 0; k < hess.size(); ++k) {
    EXPECT_LE(block_err(hess[k], href[k]), 1e-12) << hnames[k] << " exact, " << steps;
  }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < i; ++j) ASSERT_EQ(hess[0][i * nx + j], hess[0][j * nx + i]) << "Q sym";
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < i; ++j) ASSERT_EQ(hess[2][i * nu + j], hess[2][j * nu + i]) << "R sym";

  // The config header's A/B patterns hold every nonzero of the composed Jacobians.
  const JacobianPatterns pat = composed_jacobian_patterns(pb);
  const sym::Mat fsym = pb.discrete_dynamics();
  const sym::Mat ja = sym::jacobian(fsym, pb.x), jb = sym::jacobian(fsym, pb.u);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nx; ++j) {
      if (out[kA][i * nx + j] != 0.0 || !ja(i, j).is_const(0.0)) {
        EXPECT_TRUE(pat.a[i][j]) << "A(" << i << "," << j << ")";
      }
    }
    for (int j = 0; j < nu; ++j) {
      if (out[kB][i * nu + j] != 0.0 || !jb(i, j).is_const(0.0)) {
        EXPECT_TRUE(pat.b[i][j]) << "B(" << i << "," << j << ")";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(StepsAndSchemes, SubstepComposition,
                         ::testing::Combine(::testing::Values(airframe::Integrator::Euler,
                                                              airframe::Integrator::RK4),
                                            ::testing::Values(1, 2, 3)));

// The point of the run-time composition: the emitted code is that of one sub-step whatever the
// step count (symbolically composed, the racer's stage file grew 0.6 -> 1.6 MB with 2 steps).
TEST(SubstepComposition, EmittedCodeSizeDoesNotGrowWithTheSteps) {
  auto source_size = [](int steps) {
    airframe::Airframe af = airframe::Airframe::paper_default();
    af.mpcc.integrator = airframe::Integrator::RK4;
    af.mpcc.integrator_steps = steps;
    const OcpProblem pb = build_quadrotor_mpcc(af).problem;
    codegen::CModule module("compose_size");
    emit_ocp_stage_functions(pb, module);
    emit_ocp_hessian_functions(pb, module);
    return static_cast<double>(module.source().size());
  };
  const double one = source_size(1), eight = source_size(8);
  EXPECT_GT(one, 1e4);
  EXPECT_LT(std::abs(eight - one), 0.01 * one) << one << " vs " << eight << " bytes";
}

// The composition asks for its pieces: without <name>_substep in the module it names it.
TEST(SubstepComposition, MissingPieceIsNamed) {
  const OcpProblem pb = build_quadrotor_mpcc(airframe::Airframe::paper_default()).problem;
  codegen::CModule module("compose_missing");
  try {
    add_composed_stage(pb, module);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(pb.name + "_substep"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace loong::ocp
