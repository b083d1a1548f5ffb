#include "ocp/nlp_functions.hpp"

#include "symbolic/ad.hpp"

namespace loong::ocp {
namespace {

using sym::Expr;
using sym::Mat;

Mat stack(const Mat& a, const Mat& b) {
  std::vector<Expr> v = a.elements();
  v.insert(v.end(), b.elements().begin(), b.elements().end());
  return Mat::column(v);
}

// 1/2 r'Wr + c_x'x (+ c_u'u): the exact objective term (W diagonal).
Expr least_squares_cost(const Mat& r, const Mat& w, const Mat& cx, const Mat& x, const Mat& cu,
                        const Mat& u) {
  Expr weighted_sq = 0.0;
  for (int i = 0; i < r.size(); ++i) weighted_sq = weighted_sq + w[i] * r[i] * r[i];
  Expr cost = 0.5 * weighted_sq + dot(cx, x);
  if (u.size() > 0) cost = cost + dot(cu, u);
  return cost;
}

}  // namespace

sym::Function nlp_stage_function(const OcpProblem& pb) {
  validate(pb);
  const Mat z = stack(pb.x, pb.u);
  const Mat f = pb.discrete_dynamics();
  const Expr cost = least_squares_cost(pb.stage_residual, pb.stage_weight, pb.stage_linear_x, pb.x,
                                       pb.stage_linear_u, pb.u);
  const Mat sigma = Mat::symbols(pb.name + "_nlp_sigma", 1);
  const Mat lambda = Mat::symbols(pb.name + "_nlp_lambda", pb.nx());
  sym::Function fn(pb.name + "_nlp_stage");
  fn.input("x", pb.x)
      .input("u", pb.u)
      .input("p", pb.p)
      .input("sigma", sigma)
      .input("lambda", lambda);
  fn.output_dense("cost", Mat{cost})
      .output_dense("grad", sym::gradient(cost, z))
      .output_dense("F", f)
      .output("J", sym::jacobian(f, z))
      .output_lower("H", sym::hessian_lagrangian(cost, f, z, sigma[0], lambda));
  return fn;
}

sym::Function nlp_terminal_function(const OcpProblem& pb) {
  validate(pb);
  const Expr cost = least_squares_cost(pb.terminal_residual, pb.terminal_weight,
                                       pb.terminal_linear_x, pb.x, Mat(), Mat());
  const Mat sigma = Mat::symbols(pb.name + "_nlp_sigma", 1);
  sym::Function fn(pb.name + "_nlp_terminal");
  fn.input("x", pb.x).input("p", pb.p).input("sigma", sigma);
  fn.output_dense("cost", Mat{cost})
      .output_dense("grad", sym::gradient(cost, pb.x))
      .output_lower("H", sym::hessian(sigma[0] * cost, pb.x));
  return fn;
}

void emit_nlp_functions(const OcpProblem& pb, codegen::CModule& module) {
  codegen::CFunctionOptions options;
  options.work_array = true;
  module.add(nlp_stage_function(pb), options);
  module.add(nlp_terminal_function(pb), options);
}

}  // namespace loong::ocp
