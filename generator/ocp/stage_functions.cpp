#include "ocp/stage_functions.hpp"

#include "ocp/substep_composition.hpp"
#include "symbolic/ad.hpp"

namespace loong::ocp {
namespace {

using sym::Expr;
using sym::Mat;

// Rows of J scaled by the diagonal weights w: diag(w) J.
Mat scale_rows(const Mat& w, const Mat& j) {
  Mat out = j;
  for (int r = 0; r < j.rows(); ++r) {
    for (int c = 0; c < j.cols(); ++c) out(r, c) = w[r] * j(r, c);
  }
  return out;
}

// Lower triangle of m mirrored into the upper one: exactly symmetric, one node per pair.
Mat symmetric_from_lower(const Mat& m) {
  Mat out = m;
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = 0; i < j; ++i) out(i, j) = m(j, i);
  }
  return out;
}

struct LeastSquares {
  Mat hxx, hux, huu, gx, gu;
  Expr cost;
};

// Gauss-Newton model of 1/2 r'Wr + cx'x + cu'u in (x, u); u may be empty (terminal).
LeastSquares gauss_newton_model(const Mat& r, const Mat& w, const Mat& x, const Mat& u,
                                const Mat& cx, const Mat& cu) {
  LeastSquares ls;
  Mat jx = sym::jacobian(r, x);
  Mat wr = scale_rows(w, r);
  Mat wjx = scale_rows(w, jx);
  ls.hxx = symmetric_from_lower(jx.transpose() * wjx);
  ls.gx = jx.transpose() * wr + cx;
  ls.cost = 0.5 * dot(r, wr) + dot(cx, x);
  if (u.size() > 0) {
    Mat ju = sym::jacobian(r, u);
    ls.hux = ju.transpose() * wjx;
    ls.huu = symmetric_from_lower(ju.transpose() * scale_rows(w, ju));
    ls.gu = ju.transpose() * wr + cu;
    ls.cost = ls.cost + dot(cu, u);
  }
  return ls;
}

Mat stacked(const Mat& a, const Mat& b) {
  std::vector<Expr> v = a.elements();
  v.insert(v.end(), b.elements().begin(), b.elements().end());
  return Mat::column(v);
}

LeastSquares stage_model(const OcpProblem& pb) {
  return gauss_newton_model(pb.stage_residual, pb.stage_weight, pb.x, pb.u, pb.stage_linear_x,
                            pb.stage_linear_u);
}

// The Gauss-Newton cost model's outputs Q, S, R (row-major: transposed for the column-major
// emitter), q, r and cost, shared by the one-step and the composed-stage cost functions.
void output_cost_model(sym::Function& fn, const LeastSquares& ls) {
  fn.output_dense("Q", ls.hxx.transpose())
      .output_dense("S", ls.hux.transpose())
      .output_dense("R", ls.huu.transpose())
      .output_dense("q", ls.gx)
      .output_dense("r", ls.gu)
      .output_dense("cost", Mat{ls.cost});
}

// The xx, ux and uu blocks of a Hessian h in z = (x, u), row-major, the diagonal blocks mirrored
// from their lower triangles so that the emitted blocks are exactly symmetric.
void output_hessian_blocks(sym::Function& fn, const Mat& h, int nx, int nu, const char* xx,
                           const char* ux, const char* uu) {
  fn.output_dense(xx, symmetric_from_lower(h.block(0, 0, nx, nx)).transpose())
      .output_dense(ux, h.block(nx, 0, nu, nx).transpose())
      .output_dense(uu, symmetric_from_lower(h.block(nx, nx, nu, nu)).transpose());
}

}  // namespace

sym::Function substep_function(const OcpProblem& pb) {
  validate(pb);
  const Mat phi = pb.substep_dynamics();
  sym::Function fn(pb.name + "_substep");
  fn.input("x", pb.x).input("u", pb.u);
  // Row-major Jacobians (transposed for the column-major emitter), as the stage function's.
  fn.output_dense("x_next", phi)
      .output_dense("A", sym::jacobian(phi, pb.x).transpose())
      .output_dense("B", sym::jacobian(phi, pb.u).transpose());
  return fn;
}

sym::Function substep_hessian_function(const OcpProblem& pb) {
  validate(pb);
  const int nx = pb.nx(), nu = pb.nu();
  const Mat mu = Mat::symbols(pb.name + "_substep_mu", nx);
  const Mat h =
      sym::hessian_lagrangian(Expr(0.0), pb.substep_dynamics(), stacked(pb.x, pb.u), Expr(0.0), mu);
  sym::Function fn(pb.name + "_substep_hess");
  fn.input("x", pb.x).input("u", pb.u).input("mu", mu);
  output_hessian_blocks(fn, h, nx, nu, "Hxx", "Hux", "Huu");
  return fn;
}

sym::Function stage_cost_function(const OcpProblem& pb) {
  validate(pb);
  const LeastSquares ls = stage_model(pb);
  sym::Function fn(pb.name + "_stage_cost");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p);
  output_cost_model(fn, ls);
  return fn;
}

sym::Function stage_cost_hessian_function(const OcpProblem& pb) {
  validate(pb);
  const int nx = pb.nx(), nu = pb.nu();
  const Mat h = sym::hessian(stage_model(pb).cost, stacked(pb.x, pb.u));
  sym::Function fn(pb.name + "_stage_cost_hess");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p);
  output_hessian_blocks(fn, h, nx, nu, "Q", "S", "R");
  return fn;
}

sym::Function stage_function(const OcpProblem& pb) {
  validate(pb);
  Mat f = pb.discrete_dynamics();
  Mat a = sym::jacobian(f, pb.x);
  Mat b = sym::jacobian(f, pb.u);
  LeastSquares ls = gauss_newton_model(pb.stage_residual, pb.stage_weight, pb.x, pb.u,
                                       pb.stage_linear_x, pb.stage_linear_u);
  sym::Function fn(pb.name + "_stage");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p);
  // Transposes: the emitter writes column-major, the QP reads row-major.
  fn.output_dense("F", f).output_dense("A", a.transpose()).output_dense("B", b.transpose());
  output_cost_model(fn, ls);
  return fn;
}

sym::Function stage_hessian_function(const OcpProblem& pb) {
  validate(pb);
  const int nx = pb.nx(), nu = pb.nu();
  Mat z = pb.x;
  {
    std::vector<Expr> v = pb.x.elements();
    v.insert(v.end(), pb.u.elements().begin(), pb.u.elements().end());
    z = Mat::column(v);
  }
  const LeastSquares ls = gauss_newton_model(pb.stage_residual, pb.stage_weight, pb.x, pb.u,
                                             pb.stage_linear_x, pb.stage_linear_u);
  const Mat lambda = Mat::symbols(pb.name + "_hess_lambda", nx);
  // d2/dz2 (l + lambda'F): the cost's own curvature (exact, not J'WJ) plus the dynamics'.
  const Mat h = sym::hessian_lagrangian(ls.cost, pb.discrete_dynamics(), z, Expr(1.0), lambda);
  sym::Function fn(pb.name + "_stage_hess");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p).input("lambda", lambda);
  output_hessian_blocks(fn, h, nx, nu, "Q", "S", "R");
  return fn;
}

sym::Function terminal_hessian_function(const OcpProblem& pb) {
  validate(pb);
  const LeastSquares ls = gauss_newton_model(pb.terminal_residual, pb.terminal_weight, pb.x, Mat(),
                                             pb.terminal_linear_x, Mat());
  sym::Function fn(pb.name + "_terminal_hess");
  fn.input("x", pb.x).input("p", pb.p);
  fn.output_dense("Q", symmetric_from_lower(sym::hessian(ls.cost, pb.x)).transpose());
  return fn;
}

sym::Function terminal_function(const OcpProblem& pb) {
  validate(pb);
  LeastSquares ls = gauss_newton_model(pb.terminal_residual, pb.terminal_weight, pb.x, Mat(),
                                       pb.terminal_linear_x, Mat());
  sym::Function fn(pb.name + "_terminal");
  fn.input("x", pb.x).input("p", pb.p);
  fn.output_dense("Q", ls.hxx.transpose())
      .output_dense("q", ls.gx)
      .output_dense("cost", Mat{ls.cost});
  return fn;
}

namespace {
codegen::CFunctionOptions large_function_options() {
  codegen::CFunctionOptions options;
  options.work_array = true;  // RK4 Jacobians have thousands of temporaries: keep them off stack
  return options;
}
}  // namespace

void emit_ocp_stage_functions(const OcpProblem& pb, codegen::CModule& module) {
  module.add(substep_function(pb), large_function_options());
  module.add(stage_cost_function(pb), large_function_options());
  add_composed_stage(pb, module);
  module.add(terminal_function(pb), large_function_options());
}

void emit_ocp_hessian_functions(const OcpProblem& pb, codegen::CModule& module) {
  if (!module.has(pb.name + "_substep")) module.add(substep_function(pb), large_function_options());
  module.add(substep_hessian_function(pb), large_function_options());
  module.add(stage_cost_hessian_function(pb), large_function_options());
  add_composed_stage_hessian(pb, module);
  module.add(terminal_hessian_function(pb), large_function_options());
}

}  // namespace loong::ocp
