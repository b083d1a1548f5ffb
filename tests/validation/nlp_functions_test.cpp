// The exact NLP derivatives of ocp/nlp_functions.hpp (the Ipopt reference's only source of
// derivatives) against central finite differences of the same function's values, interpreted:
// gradient of the cost, Jacobian of F, and the Hessian of sigma*l + lambda'F as the difference
// quotient of its gradient sigma*grad + J'lambda. Euler and RK4.
#include "ocp/nlp_functions.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "airframe/airframe.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "symbolic/eval.hpp"
#include "validation/flight_states.hpp"

namespace loong::ocp {
namespace {

using Bindings = std::vector<std::pair<sym::Expr, double>>;

struct StageValues {
  double cost = 0.0;
  Eigen::VectorXd grad, F;
  Eigen::MatrixXd J, H;  // H full symmetric (from the lower triangle)
};

Eigen::MatrixXd dense(const sym::Sparsity& s, const std::vector<double>& v) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(s.rows, s.cols);
  for (int c = 0; c < s.cols; ++c)
    for (int e = s.colptr[c]; e < s.colptr[c + 1]; ++e)
      m(s.rowind[e], c) = v[static_cast<std::size_t>(e)];
  return m;
}

StageValues evaluate(const sym::Function& fn, const Eigen::VectorXd& z, const Eigen::VectorXd& p,
                     double sigma, const Eigen::VectorXd& lambda) {
  const auto& in = fn.inputs();
  const int nx = in[0].symbols.size();
  Bindings b;
  for (int i = 0; i < nx; ++i) b.emplace_back(in[0].symbols[i], z[i]);
  for (int i = 0; i < in[1].symbols.size(); ++i) b.emplace_back(in[1].symbols[i], z[nx + i]);
  for (int i = 0; i < in[2].symbols.size(); ++i) b.emplace_back(in[2].symbols[i], p[i]);
  b.emplace_back(in[3].symbols[0], sigma);
  for (int i = 0; i < nx; ++i) b.emplace_back(in[4].symbols[i], lambda[i]);
  auto out = [&](int k) { return sym::evaluate(fn.output_nonzeros(k), b); };
  StageValues v;
  v.cost = out(kNlpCost)[0];
  const auto g = out(kNlpGrad), f = out(kNlpF);
  v.grad = Eigen::Map<const Eigen::VectorXd>(g.data(), static_cast<Eigen::Index>(g.size()));
  v.F = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
  v.J = dense(fn.outputs()[kNlpJac].sparsity, out(kNlpJac));
  const Eigen::MatrixXd lower = dense(fn.outputs()[kNlpHess].sparsity, out(kNlpHess));
  v.H = lower + lower.transpose();
  v.H.diagonal() = lower.diagonal();
  return v;
}

double rel(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff());
}

void check(airframe::Integrator integrator) {
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.mpcc.integrator = integrator;
  const OcpProblem pb = build_quadrotor_mpcc(af).problem;
  const sym::Function fn = nlp_stage_function(pb);
  const auto state = validation::flight_states(af).back();  // "mix": everything non-zero
  Eigen::VectorXd z(pb.nx() + pb.nu());
  z << state.x, state.u;
  Eigen::VectorXd p(pb.np());
  p << 11.0, -3.0, 4.0, 1.5, 0.6, 0.8, 0.0;
  const double sigma = 0.7;
  Eigen::VectorXd lambda(pb.nx());
  for (int i = 0; i < pb.nx(); ++i) lambda[i] = std::sin(1.0 + i);
  const StageValues v = evaluate(fn, z, p, sigma, lambda);

  Eigen::VectorXd fd_grad(z.size());
  Eigen::MatrixXd fd_J(pb.nx(), z.size()), fd_H(z.size(), z.size());
  for (int c = 0; c < z.size(); ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(z[c]));
    Eigen::VectorXd zp = z, zm = z;
    zp[c] += h;
    zm[c] -= h;
    const StageValues a = evaluate(fn, zp, p, sigma, lambda);
    const StageValues b = evaluate(fn, zm, p, sigma, lambda);
    fd_grad[c] = (a.cost - b.cost) / (2 * h);
    fd_J.col(c) = (a.F - b.F) / (2 * h);
    fd_H.col(c) = ((sigma * a.grad + a.J.transpose() * lambda) -
                   (sigma * b.grad + b.J.transpose() * lambda)) /
                  (2 * h);
  }
  EXPECT_LE(rel(v.grad, fd_grad), 1e-7);
  EXPECT_LE(rel(v.J, fd_J), 1e-7);
  EXPECT_LE(rel(v.H, fd_H), 1e-6);
  // The dynamics' curvature is in H: without lambda it is the (constant) cost Hessian only.
  const StageValues no_lambda = evaluate(fn, z, p, sigma, Eigen::VectorXd::Zero(pb.nx()));
  EXPECT_GT((v.H - no_lambda.H).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(NlpFunctions, EulerDerivativesMatchFiniteDifferences) {
  check(airframe::Integrator::Euler);
}

TEST(NlpFunctions, Rk4DerivativesMatchFiniteDifferences) {
  check(airframe::Integrator::RK4);
}

}  // namespace
}  // namespace loong::ocp
