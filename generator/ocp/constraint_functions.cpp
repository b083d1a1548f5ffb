#include "ocp/constraint_functions.hpp"

#include <stdexcept>

#include "symbolic/ad.hpp"

namespace loong::ocp {
namespace {

using sym::Expr;
using sym::Mat;

Mat constraint_rows(const OcpProblem& pb) {
  std::vector<Expr> h;
  for (const StageConstraint& c : pb.constraints) h.push_back(c.h);
  return Mat::column(h);
}

Mat symmetric_from_lower(const Mat& m) {
  Mat out = m;
  for (int j = 0; j < m.cols(); ++j)
    for (int i = 0; i < j; ++i) out(i, j) = m(j, i);
  return out;
}

codegen::CFunctionOptions work_array_options() {
  codegen::CFunctionOptions options;
  options.work_array = true;
  return options;
}

}  // namespace

sym::Function constraint_function(const OcpProblem& pb) {
  validate(pb);
  if (pb.constraints.empty()) throw std::invalid_argument("OCP '" + pb.name + "': no constraints");
  const Mat h = constraint_rows(pb);
  sym::Function fn(pb.name + "_constr");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p);
  // Row-major Jacobians: transposed for the column-major emitter.
  fn.output_dense("h", h)
      .output_dense("C", sym::jacobian(h, pb.x).transpose())
      .output_dense("D", sym::jacobian(h, pb.u).transpose());
  return fn;
}

sym::Function constraint_hessian_function(const OcpProblem& pb) {
  validate(pb);
  if (pb.constraints.empty()) throw std::invalid_argument("OCP '" + pb.name + "': no constraints");
  const int nx = pb.nx(), nu = pb.nu();
  const Mat h = constraint_rows(pb);
  const Mat mu = Mat::symbols(pb.name + "_constr_mu", h.size());
  std::vector<Expr> zv = pb.x.elements();
  zv.insert(zv.end(), pb.u.elements().begin(), pb.u.elements().end());
  const Mat z = Mat::column(zv);
  const Mat H = sym::hessian_lagrangian(Expr(0.0), h, z, Expr(0.0), mu);
  sym::Function fn(pb.name + "_constr_hess");
  fn.input("x", pb.x).input("u", pb.u).input("p", pb.p).input("mu", mu);
  fn.output_dense("Q", symmetric_from_lower(H.block(0, 0, nx, nx)).transpose())
      .output_dense("S", H.block(nx, 0, nu, nx).transpose())
      .output_dense("R", symmetric_from_lower(H.block(nx, nx, nu, nu)).transpose());
  return fn;
}

std::vector<std::vector<bool>> constraint_z_pattern(const OcpProblem& pb) {
  const int nx = pb.nx(), nu = pb.nu();
  std::vector<std::vector<bool>> pattern;
  if (pb.constraints.empty()) return pattern;
  const Mat h = constraint_rows(pb);
  const Mat cx = sym::jacobian(h, pb.x), du = sym::jacobian(h, pb.u);
  for (int i = 0; i < h.size(); ++i) {
    std::vector<bool> row(static_cast<std::size_t>(nu + nx), false);
    for (int j = 0; j < nu; ++j) row[static_cast<std::size_t>(j)] = !du(i, j).is_const(0.0);
    for (int j = 0; j < nx; ++j) row[static_cast<std::size_t>(nu + j)] = !cx(i, j).is_const(0.0);
    pattern.push_back(row);
  }
  return pattern;
}

void emit_constraint_functions(const OcpProblem& pb, codegen::CModule& module) {
  if (pb.constraints.empty()) return;
  module.add(constraint_function(pb), work_array_options());
  module.add(constraint_hessian_function(pb), work_array_options());
}

}  // namespace loong::ocp
