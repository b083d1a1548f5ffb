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

sym::Function nlp_substep_function(const OcpProblem& pb) {
  validate(pb);
  const Mat z = stack(pb.x, pb.u);
  const Mat phi = pb.substep_dynamics();
  const Mat mu = Mat::symbols(pb.name + "_nlp_mu", pb.nx());
  sym::Function fn(pb.name + "_nlp_substep");
  fn.input("x", pb.x).input("u", pb.u).input("mu", mu);
  fn.output_dense("phi", phi)
      .output_dense("Jphi", sym::jacobian(phi, z))
      .output_dense("Hphi", sym::hessian_lagrangian(Expr(0.0), phi, z, Expr(0.0), mu));
  return fn;
}

sym::Function nlp_stage_cost_function(const OcpProblem& pb) {
  validate(pb);
  const Mat z = stack(pb.x, pb.u);
  const Expr cost = least_squares_cost(pb.stage_residual, pb.stage_weight, pb.stage_linear_x, pb.x,
                                       pb.stage_linear_u, pb.u);
  const Mat sigma = Mat::symbols(pb.name + "_nlp_cost_sigma", 1);
  sym::Function fn(pb.name + "_nlp_stage_cost");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p).input("sigma", sigma);
  fn.output_dense("cost", Mat{cost})
      .output_dense("grad", sym::gradient(cost, z))
      .output_dense("Hl", sym::hessian(sigma[0] * cost, z));
  return fn;
}

NlpStagePatterns composed_nlp_stage_patterns(const OcpProblem& pb) {
  validate(pb);
  const int nx = pb.nx(), nz = pb.nx() + pb.nu();
  const Mat z = stack(pb.x, pb.u);
  const Mat phi = pb.substep_dynamics();
  const Mat mu = Mat::symbols(pb.name + "_nlp_pattern_mu", nx);
  const sym::Sparsity jphi = sym::Sparsity::of(sym::jacobian(phi, z));
  const sym::Sparsity hphi =
      sym::Sparsity::of(sym::hessian_lagrangian(Expr(0.0), phi, z, Expr(0.0), mu));
  const Expr cost = least_squares_cost(pb.stage_residual, pb.stage_weight, pb.stage_linear_x, pb.x,
                                       pb.stage_linear_u, pb.u);
  const sym::Sparsity hl = sym::Sparsity::of(sym::hessian(cost, z));
  // Dense boolean matrices: c = d(x_i, u)/d(x_0, u) (nz x nz), starting at the identity.
  using B = std::vector<std::vector<char>>;
  B c(nz, std::vector<char>(nz, 0)), h(nz, std::vector<char>(nz, 0));
  for (int i = 0; i < nz; ++i) c[i][i] = 1;
  for (int a = 0; a < nz; ++a)
    for (int b = 0; b < nz; ++b) h[a][b] = hl.has(a, b);
  for (int s = 0; s < pb.integrator_steps; ++s) {
    // h += c' Hphi c, then c <- [Jphi; 0 I] c.
    for (int a = 0; a < nz; ++a)
      for (int b = 0; b < nz; ++b) {
        if (h[a][b]) continue;
        for (int k = 0; k < nz && !h[a][b]; ++k) {
          if (!c[k][a]) continue;
          for (int l = 0; l < nz; ++l)
            if (c[l][b] && hphi.has(k, l)) {
              h[a][b] = 1;
              break;
            }
        }
      }
    B next = c;
    for (int i = 0; i < nx; ++i)
      for (int b = 0; b < nz; ++b) {
        next[i][b] = 0;
        for (int k = 0; k < nz; ++k)
          if (jphi.has(i, k) && c[k][b]) {
            next[i][b] = 1;
            break;
          }
      }
    c = std::move(next);
  }
  Mat jm(nx, nz), hm(nz, nz);
  for (int i = 0; i < nx; ++i)
    for (int b = 0; b < nz; ++b) jm(i, b) = c[i][b] ? Expr(1.0) : Expr(0.0);
  for (int a = 0; a < nz; ++a)
    for (int b = 0; b < nz; ++b) hm(a, b) = h[a][b] || h[b][a] ? Expr(1.0) : Expr(0.0);
  return {sym::Sparsity::of(jm), sym::Sparsity::of_lower(hm)};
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
  module.add(nlp_substep_function(pb), options);
  module.add(nlp_stage_cost_function(pb), options);
  module.add(nlp_terminal_function(pb), options);
}

}  // namespace loong::ocp
