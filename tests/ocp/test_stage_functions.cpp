// Emitted stage functions of the quadrotor MPCC: compiled as strict C99 and compared with the
// interpreter (1e-13), with finite differences of the interpreted dynamics/cost/residuals (1e-6)
// and with an independent Eigen evaluation of DESIGN.md's cost.
#include "ocp/stage_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../support/c_build.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "ocp_test_util.hpp"

namespace loong::ocp {
namespace {

using test::bind;
using test::eval;
using test::operator+;
using CFn = int(const double* const*, double* const*, double*);
using Bindings = std::vector<std::pair<sym::Expr, double>>;

double rel_err(double got, double want, double scale) {
  return std::abs(got - want) / std::max(1.0, std::max(std::abs(want), scale));
}

// Central differences of g (a vector function of one vector) at v.
template <class G>
Eigen::MatrixXd fd_jacobian(const G& g, const Eigen::VectorXd& v) {
  Eigen::VectorXd g0 = g(v);
  Eigen::MatrixXd j(g0.size(), v.size());
  for (int c = 0; c < v.size(); ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(v[c]));
    Eigen::VectorXd vp = v, vm = v;
    vp[c] += h;
    vm[c] -= h;
    j.col(c) = (g(vp) - g(vm)) / (2 * h);
  }
  return j;
}

// Row-major n x m output as an Eigen matrix.
Eigen::MatrixXd row_major(const std::vector<double>& v, int n, int m) {
  Eigen::MatrixXd a(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) a(i, j) = v[static_cast<std::size_t>(i * m + j)];
  return a;
}

void expect_matrix_near(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double tol,
                        const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  const double scale = want.cwiseAbs().maxCoeff();
  for (int i = 0; i < got.rows(); ++i)
    for (int j = 0; j < got.cols(); ++j)
      EXPECT_LE(rel_err(got(i, j), want(i, j), 1e-3 * scale), tol)
          << what << "(" << i << "," << j << ") got " << got(i, j) << " want " << want(i, j);
}

struct Compiled {
  std::unique_ptr<loong::test::SharedObject> so;
  CFn* stage = nullptr;
  CFn* terminal = nullptr;
  int stage_work = 0, terminal_work = 0;
};

Compiled compile(const OcpProblem& pb, const std::string& tag) {
  codegen::CModule module("ocp_" + tag);
  emit_ocp_stage_functions(pb, module);
  auto dir = loong::test::scratch_dir("ocp_stage_" + tag);
  module.write(dir);
  Compiled c;
  c.so = std::make_unique<loong::test::SharedObject>(dir / ("ocp_" + tag + ".c"),
                                                     dir / ("ocp_" + tag + ".so"));
  c.stage = c.so->get<CFn>(pb.name + "_stage");
  c.terminal = c.so->get<CFn>(pb.name + "_terminal");
  for (const auto& f : module.functions()) {
    if (f.name == pb.name + "_stage") c.stage_work = f.work_size;
    if (f.name == pb.name + "_terminal") c.terminal_work = f.work_size;
  }
  return c;
}

std::vector<std::vector<double>> call(CFn* fn, const std::vector<Eigen::VectorXd>& in,
                                      const std::vector<int>& out_sizes, int work_size) {
  std::vector<const double*> ip;
  for (const auto& v : in) ip.push_back(v.data());
  std::vector<std::vector<double>> out;
  std::vector<double*> op;
  for (int n : out_sizes) out.emplace_back(static_cast<std::size_t>(n), std::nan(""));
  for (auto& o : out) op.push_back(o.data());
  std::vector<double> work(static_cast<std::size_t>(std::max(work_size, 1)));
  EXPECT_EQ(fn(ip.data(), op.data(), work.data()), 0);
  return out;
}

std::vector<double> to_std(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

class StageFunctions : public ::testing::TestWithParam<airframe::Integrator> {};

TEST_P(StageFunctions, MatchInterpreterFiniteDifferencesAndCostOracle) {
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.mpcc.integrator = GetParam();
  QuadrotorMpcc mpcc = build_quadrotor_mpcc(af);
  const OcpProblem& pb = mpcc.problem;
  const int nx = pb.nx(), nu = pb.nu();
  const models::StateLayout L(af.params.n_rotors());
  Compiled c = compile(pb, GetParam() == airframe::Integrator::RK4 ? "rk4" : "euler");

  Eigen::VectorXd x = test::flying_state(af.params), u = test::some_input(af.params);
  Eigen::VectorXd p(QuadrotorMpcc::kNumParams);
  const Eigen::Vector3d tangent = Eigen::Vector3d(0.6, 0.7, -0.2).normalized();
  p << 1.5, 0.1, -1.0, 2.3, tangent;

  auto out = call(c.stage, {x, u, p}, {nx, nx * nx, nx * nu, nx * nx, nu * nx, nu * nu, nx, nu, 1},
                  c.stage_work);

  // 1. Against the interpreter, output by output.
  auto ref = sym::Interpreter(stage_function(pb))({to_std(x), to_std(u), to_std(p)});
  ASSERT_EQ(ref.size(), out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    ASSERT_EQ(ref[k].size(), out[k].size());
    for (std::size_t i = 0; i < out[k].size(); ++i)
      EXPECT_LE(rel_err(out[k][i], ref[k][i], 0.0), 1e-13) << "output " << k << " entry " << i;
  }

  // 2. Dynamics Jacobians against finite differences of the interpreted F.
  const sym::Mat f_sym = pb.discrete_dynamics();
  auto f_of_x = [&](const Eigen::VectorXd& xv) {
    return eval(f_sym, bind(pb.x, xv) + bind(pb.u, u));
  };
  auto f_of_u = [&](const Eigen::VectorXd& uv) {
    return eval(f_sym, bind(pb.x, x) + bind(pb.u, uv));
  };
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(out[kF].data(), nx), f_of_x(x), 1e-13, "F");
  expect_matrix_near(row_major(out[kA], nx, nx), fd_jacobian(f_of_x, x), 1e-6, "A");
  expect_matrix_near(row_major(out[kB], nx, nu), fd_jacobian(f_of_u, u), 1e-6, "B");

  // 3. Gradient against finite differences of the interpreted cost; Gauss-Newton blocks against
  //    J'WJ with J from finite differences of the interpreted residuals.
  const sym::Mat cost_sym{sym::Function(stage_function(pb)).outputs()[kStageCost].value[0]};
  auto cost_at = [&](const Eigen::VectorXd& z) {
    Bindings b = bind(pb.x, z.head(nx)) + bind(pb.u, z.tail(nu)) + bind(pb.p, p);
    return eval(cost_sym, b);
  };
  auto res_at = [&](const Eigen::VectorXd& z) {
    return eval(pb.stage_residual, bind(pb.x, z.head(nx)) + bind(pb.u, z.tail(nu)) + bind(pb.p, p));
  };
  Eigen::VectorXd z(nx + nu);
  z << x, u;
  Eigen::MatrixXd grad = fd_jacobian(cost_at, z).transpose();
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(out[kQVec].data(), nx), grad.topRows(nx), 1e-6,
                     "q");
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(out[kRVec].data(), nu), grad.bottomRows(nu), 1e-6,
                     "r");
  Eigen::MatrixXd jr = fd_jacobian(res_at, z);
  Eigen::MatrixXd h = 2.0 * jr.transpose() * jr;  // W = 2 I
  expect_matrix_near(row_major(out[kQ], nx, nx), h.topLeftCorner(nx, nx), 1e-6, "Q");
  expect_matrix_near(row_major(out[kS], nu, nx), h.bottomLeftCorner(nu, nx), 1e-6, "S");
  expect_matrix_near(row_major(out[kR], nu, nu), h.bottomRightCorner(nu, nu), 1e-6, "R");

  // 4. The cost value against DESIGN.md's formula evaluated here with Eigen.
  const airframe::Weights& w = af.mpcc.weights;
  const Eigen::Vector3d d = x.segment(L.p, 3) - (p.segment(1, 3) + (x[L.theta] - p[0]) * tangent);
  const double el = tangent.dot(d);
  const Eigen::Vector3d ec = d - el * tangent;
  const Eigen::Vector3d wv = x.segment(L.w, 3);
  const double state_cost = w.lag * el * el + w.contour * ec.squaredNorm() +
                            wv.dot(w.body_rate.cwiseProduct(wv)) - w.progress * x[L.v_theta];
  const double stage_cost =
      state_cost + w.thrust_rate * u.head(4).squaredNorm() + w.progress_accel * u[4] * u[4];
  EXPECT_LE(rel_err(out[kStageCost][0], stage_cost, 0.0), 1e-12);

  // 5. Terminal function: interpreter, FD gradient and the state part of the cost.
  auto tout = call(c.terminal, {x, p}, {nx * nx, nx, 1}, c.terminal_work);
  auto tref = sym::Interpreter(terminal_function(pb))({to_std(x), to_std(p)});
  for (std::size_t k = 0; k < tout.size(); ++k)
    for (std::size_t i = 0; i < tout[k].size(); ++i)
      EXPECT_LE(rel_err(tout[k][i], tref[k][i], 0.0), 1e-13) << "terminal " << k << "," << i;
  EXPECT_LE(rel_err(tout[kTermCost][0], state_cost, 0.0), 1e-12);
  auto tres_at = [&](const Eigen::VectorXd& xv) {
    return eval(pb.terminal_residual, bind(pb.x, xv) + bind(pb.p, p));
  };
  Eigen::MatrixXd jt = fd_jacobian(tres_at, x);
  expect_matrix_near(row_major(tout[kTermQ], nx, nx), 2.0 * jt.transpose() * jt, 1e-6, "Q_N");
  Eigen::VectorXd tgrad = 2.0 * jt.transpose() * tres_at(x);
  tgrad[L.v_theta] -= w.progress;
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(tout[kTermQVec].data(), nx), tgrad, 1e-6, "q_N");
}

// The exact-Hessian SQP's blocks: <name>_stage_hess(x, u, p, lambda) is the Hessian of
// l + lambda'F, i.e. the finite-difference Jacobian of the stage function's gradient
// [q + A'lambda; r + B'lambda]; it differs from Gauss-Newton by the dynamics' curvature.
TEST_P(StageFunctions, ExactHessianIsTheJacobianOfTheLagrangianGradient) {
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.mpcc.integrator = GetParam();
  QuadrotorMpcc mpcc = build_quadrotor_mpcc(af);
  const OcpProblem& pb = mpcc.problem;
  const int nx = pb.nx(), nu = pb.nu();
  Eigen::VectorXd x = test::flying_state(af.params), u = test::some_input(af.params);
  Eigen::VectorXd p(QuadrotorMpcc::kNumParams);
  const Eigen::Vector3d tangent = Eigen::Vector3d(0.6, 0.7, -0.2).normalized();
  p << 1.5, 0.1, -1.0, 2.3, tangent;
  Eigen::VectorXd lambda(nx);
  for (int i = 0; i < nx; ++i) lambda[i] = 30.0 * std::sin(1.0 + 0.7 * i);

  sym::Interpreter stage(stage_function(pb));
  auto lagrangian_gradient = [&](const Eigen::VectorXd& z) {
    const auto o = stage({to_std(z.head(nx)), to_std(z.tail(nu)), to_std(p)});
    const Eigen::MatrixXd a = row_major(o[kA], nx, nx), b = row_major(o[kB], nx, nu);
    Eigen::VectorXd g(nx + nu);
    g.head(nx) = Eigen::Map<const Eigen::VectorXd>(o[kQVec].data(), nx) + a.transpose() * lambda;
    g.tail(nu) = Eigen::Map<const Eigen::VectorXd>(o[kRVec].data(), nu) + b.transpose() * lambda;
    return g;
  };
  Eigen::VectorXd z(nx + nu);
  z << x, u;
  const Eigen::MatrixXd h = fd_jacobian(lagrangian_gradient, z);
  const auto exact = sym::Interpreter(stage_hessian_function(pb))(
      {to_std(x), to_std(u), to_std(p), to_std(lambda)});
  expect_matrix_near(row_major(exact[0], nx, nx), h.topLeftCorner(nx, nx), 1e-5, "Q exact");
  expect_matrix_near(row_major(exact[1], nu, nx), h.bottomLeftCorner(nu, nx), 1e-5, "S exact");
  expect_matrix_near(row_major(exact[2], nu, nu), h.bottomRightCorner(nu, nu), 1e-5, "R exact");
  const auto gn = stage({to_std(x), to_std(u), to_std(p)});
  EXPECT_GT((row_major(exact[0], nx, nx) - row_major(gn[kQ], nx, nx)).cwiseAbs().maxCoeff(), 1e-2)
      << "the dynamics' curvature is missing";
  // Terminal: the cost's own Hessian.
  sym::Interpreter terminal(terminal_function(pb));
  auto terminal_gradient = [&](const Eigen::VectorXd& xv) {
    const auto o = terminal({to_std(xv), to_std(p)});
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(o[kTermQVec].data(), nx));
  };
  const auto qn = sym::Interpreter(terminal_hessian_function(pb))({to_std(x), to_std(p)});
  expect_matrix_near(row_major(qn[0], nx, nx), fd_jacobian(terminal_gradient, x), 1e-5, "Q_N");
}

INSTANTIATE_TEST_SUITE_P(Integrators, StageFunctions,
                         ::testing::Values(airframe::Integrator::Euler, airframe::Integrator::RK4));

// A small generic problem whose residuals couple x and u, so S is non-zero and the weights and
// linear terms are not the quadrotor's: checks layout and the Gauss-Newton blocks generically.
TEST(GenericOcp, CoupledResidualsGiveCorrectBlocks) {
  OcpProblem pb;
  pb.name = "toy";
  pb.horizon = 3;
  pb.x = sym::Mat::symbols("tx", 2);
  pb.u = sym::Mat::symbols("tu", 2);
  pb.p = sym::Mat::symbols("tp", 1);
  const sym::Mat &x = pb.x, &u = pb.u, &p = pb.p;
  pb.xdot = sym::Mat{x[1], -sym::sin(x[0]) + u[0] * u[1]};
  pb.integrator = Integrator::RK4;
  pb.dt = 0.1;
  pb.stage_residual =
      sym::Mat{x[1] * u[0] - p[0] + x[0], x[1] + u[1] * u[1], u[0], sym::cos(x[1]) * u[1]};
  pb.stage_weight = sym::Mat{1.5, 0.5, 2.0, p[0] * p[0]};
  pb.stage_linear_x = sym::Mat{0.3, p[0]};
  pb.stage_linear_u = sym::Mat{-1.0, 0.0};
  pb.terminal_residual = sym::Mat{x[0] * x[1] - p[0]};
  pb.terminal_weight = sym::Mat{3.0};
  pb.terminal_linear_x = sym::Mat{0.0, -2.0};
  Compiled c = compile(pb, "toy");

  Eigen::VectorXd xv(2), uv(2), pv(1);
  xv << 0.7, -0.4;
  uv << 1.3, 0.6;
  pv << 0.9;
  auto out = call(c.stage, {xv, uv, pv}, {2, 4, 4, 4, 4, 4, 2, 2, 1}, c.stage_work);
  Eigen::VectorXd z(4);
  z << xv, uv;
  auto res_at = [&](const Eigen::VectorXd& zz) {
    return eval(pb.stage_residual, bind(x, zz.head(2)) + bind(u, zz.tail(2)) + bind(p, pv));
  };
  Eigen::VectorXd w(4);
  w << 1.5, 0.5, 2.0, 0.81;
  Eigen::MatrixXd j = fd_jacobian(res_at, z);
  Eigen::MatrixXd h = j.transpose() * w.asDiagonal() * j;
  Eigen::VectorXd g = j.transpose() * w.asDiagonal() * res_at(z);
  g.head(2) += Eigen::Vector2d(0.3, 0.9);
  g[2] -= 1.0;
  // S is non-zero and not symmetric, so a transposed layout would be caught.
  ASSERT_GT((h.bottomLeftCorner(2, 2) - h.bottomLeftCorner(2, 2).transpose()).norm(), 0.1);
  expect_matrix_near(row_major(out[kQ], 2, 2), h.topLeftCorner(2, 2), 1e-6, "Q");
  expect_matrix_near(row_major(out[kS], 2, 2), h.bottomLeftCorner(2, 2), 1e-6, "S");
  expect_matrix_near(row_major(out[kR], 2, 2), h.bottomRightCorner(2, 2), 1e-6, "R");
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(out[kQVec].data(), 2), g.head(2), 1e-6, "q");
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(out[kRVec].data(), 2), g.tail(2), 1e-6, "r");
  const Eigen::VectorXd r0 = res_at(z);
  const double cost = 0.5 * r0.dot(w.asDiagonal() * r0) + 0.3 * xv[0] + 0.9 * xv[1] - uv[0];
  EXPECT_LE(rel_err(out[kStageCost][0], cost, 0.0), 1e-13);
  // Dynamics Jacobians of the RK4 step, row-major, against finite differences.
  const sym::Mat f = pb.discrete_dynamics();
  auto f_of_z = [&](const Eigen::VectorXd& zz) {
    return eval(f, bind(x, zz.head(2)) + bind(u, zz.tail(2)));
  };
  Eigen::MatrixXd jf = fd_jacobian(f_of_z, z);
  expect_matrix_near(row_major(out[kA], 2, 2), jf.leftCols(2), 1e-6, "A");
  expect_matrix_near(row_major(out[kB], 2, 2), jf.rightCols(2), 1e-6, "B");

  auto tout = call(c.terminal, {xv, pv}, {4, 2, 1}, c.terminal_work);
  const double tr = xv[0] * xv[1] - pv[0];
  Eigen::Vector2d jt(xv[1], xv[0]);  // analytic gradient of the terminal residual
  expect_matrix_near(row_major(tout[kTermQ], 2, 2), 3.0 * jt * jt.transpose(), 1e-13, "Q_N");
  expect_matrix_near(Eigen::Map<Eigen::VectorXd>(tout[kTermQVec].data(), 2),
                     3.0 * tr * jt + Eigen::Vector2d(0.0, -2.0), 1e-13, "q_N");
  EXPECT_NEAR(tout[kTermCost][0], 1.5 * tr * tr - 2.0 * xv[1], 1e-14);
}

TEST(QuadrotorMpccProblem, BoundsAndCorridorFollowTheAirframe) {
  airframe::Airframe af = airframe::Airframe::paper_default();
  const OcpProblem pb = build_quadrotor_mpcc(af).problem;
  const models::StateLayout L(4);
  ASSERT_EQ(pb.state_bounds.size(), 8u);  // w (3), f (4), v_theta
  EXPECT_EQ(pb.state_bounds[0].index, L.w);
  EXPECT_EQ(pb.state_bounds[2].upper, af.limits.body_rate_max[2]);
  EXPECT_EQ(pb.state_bounds[3].index, L.f);
  EXPECT_EQ(pb.state_bounds[3].upper, af.params.rotors[0].thrust_max);
  EXPECT_EQ(pb.state_bounds[7].index, L.v_theta);
  EXPECT_EQ(pb.state_bounds[7].lower, 0.0);
  EXPECT_EQ(pb.state_bounds[7].upper, af.limits.progress_speed_max);
  ASSERT_EQ(pb.input_bounds.size(), 5u);
  EXPECT_EQ(pb.input_bounds[4].upper, af.limits.progress_accel_max);
  EXPECT_EQ(pb.soft_rows.first_stage, 1);
  EXPECT_EQ(pb.soft_rows.last_stage, pb.horizon - 1);  // corridor on 1..G, state rows on all
  EXPECT_EQ(pb.soft_rows.rows, af.mpcc.corridor_rows);
  EXPECT_EQ(pb.soft_rows.cols, 7);  // p and q: the corridor and the tilt bound
}

TEST(QuadrotorMpccProblem, InvalidProblemsAreRejected) {
  OcpProblem pb = build_quadrotor_mpcc(airframe::Airframe::paper_default()).problem;
  OcpProblem bad = pb;
  bad.state_bounds[1].lower = 5.0;  // lower > upper
  bad.state_bounds[1].upper = 1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = pb;
  bad.soft_rows.last_stage = pb.horizon + 1;
  EXPECT_THROW(validate(bad), std::invalid_argument);
  bad = pb;
  bad.stage_weight = bad.stage_weight.segment(0, 2);
  EXPECT_THROW(stage_function(bad), std::invalid_argument);
  bad = pb;
  bad.p[0] = bad.x[0];  // a symbol shared by p and x
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

}  // namespace
}  // namespace loong::ocp
