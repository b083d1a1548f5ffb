#include "validation/reference_code.hpp"

#include <chrono>

#include "codegen/c_emitter.hpp"
#include "models/quadrotor.hpp"
#include "ocp/constraint_functions.hpp"
#include "ocp/nlp_functions.hpp"
#include "ocp/stage_functions.hpp"
#include "symbolic/ad.hpp"

namespace loong::validation {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The airframe's MPCC with the integrator forced, renamed so both variants link into one object.
ocp::OcpProblem forced(const airframe::Airframe& af, airframe::Integrator integrator,
                       const std::string& suffix) {
  airframe::Airframe copy = af;
  copy.mpcc.integrator = integrator;
  ocp::OcpProblem pb = ocp::build_quadrotor_mpcc(copy).problem;
  pb.name += suffix;
  return pb;
}

}  // namespace

reference::SparsityCsc to_csc(const sym::Sparsity& s) {
  reference::SparsityCsc c;
  c.rows = s.rows;
  c.cols = s.cols;
  c.col_ptr = s.colptr;
  c.row_idx = s.rowind;
  return c;
}

ReferenceCode build_reference(const airframe::Airframe& af, const std::filesystem::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  ReferenceCode ref;
  ref.mpcc = ocp::build_quadrotor_mpcc(af);
  const std::string name = af.params.name;
  const std::filesystem::path src = dir / "src";

  codegen::CModule model(name + "_ref_model");
  const models::QuadrotorModel quad = models::build_quadrotor(af.params);
  for (const sym::Function& f : models::model_functions(quad, name)) {
    if (f.name() == name + "_f" || f.name() == name + "_jac_x") model.add(f);
    if (f.name() == name + "_jac_x") ref.jac_x_pattern = to_csc(f.outputs()[0].sparsity);
  }
  model.write(src);

  codegen::CModule stages(name + "_ref_stages");
  ocp::emit_ocp_stage_functions(forced(af, airframe::Integrator::Euler, "_euler"), stages);
  ocp::emit_ocp_stage_functions(forced(af, airframe::Integrator::RK4, "_rk4"), stages);
  stages.write(src);

  codegen::CModule nlp(name + "_ref_nlp");
  ocp::emit_nlp_functions(ref.mpcc.problem, nlp);
  const ocp::NlpStagePatterns patterns = ocp::composed_nlp_stage_patterns(ref.mpcc.problem);
  ref.nlp_jac = patterns.jac;
  ref.nlp_hess = patterns.hess;
  for (const auto& f : nlp.functions()) {
    if (f.name == name + "_nlp_terminal") {
      ref.nlp_terminal_hess = f.output_sparsity[ocp::kNlpTermHess];
    }
  }
  const ocp::OcpProblem& problem = ref.mpcc.problem;
  if (!problem.constraints.empty()) {
    // The rows of the description itself (the generator's), emitted under the reference's own
    // names so that the two sides never share a symbol.
    ocp::OcpProblem renamed = problem;
    renamed.name = name + "_ref";
    ocp::emit_constraint_functions(renamed, nlp);
    std::vector<sym::Expr> hv, zv = problem.x.elements();
    for (const ocp::StageConstraint& c : problem.constraints) hv.push_back(c.h);
    zv.insert(zv.end(), problem.u.elements().begin(), problem.u.elements().end());
    const sym::Mat h = sym::Mat::column(hv), z = sym::Mat::column(zv);
    const sym::Mat cx = sym::jacobian(h, problem.x), du = sym::jacobian(h, problem.u);
    for (int i = 0; i < h.size(); ++i) {
      ref.constr_x_cols.emplace_back();
      ref.constr_u_cols.emplace_back();
      for (int j = 0; j < problem.nx(); ++j)
        if (!cx(i, j).is_const(0.0)) ref.constr_x_cols.back().push_back(j);
      for (int j = 0; j < problem.nu(); ++j)
        if (!du(i, j).is_const(0.0)) ref.constr_u_cols.back().push_back(j);
    }
    const sym::Mat mu = sym::Mat::symbols(name + "_ref_pattern_mu", h.size());
    ref.constr_hess_pattern =
        sym::Sparsity::of_lower(sym::hessian_lagrangian(sym::Expr(0.0), h, z, sym::Expr(0.0), mu));
  }
  nlp.write(src);
  ref.generation_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  // -O0: the reference's RK4 Hessians are large and run only a few hundred times.
  ref.code = CompiledCode::compile_folder(src, dir / "build", {}, "-O0");
  ref.compile_seconds = seconds_since(t1);
  ref.model_f = ref.code.function(name + "_f");
  ref.model_jac_x = ref.code.function(name + "_jac_x");
  ref.euler_stage = ref.code.function(name + "_euler_stage");
  ref.rk4_stage = ref.code.function(name + "_rk4_stage");
  const ocp::OcpProblem& pb = ref.mpcc.problem;
  ref.nlp_stage = {ref.code.function(name + "_nlp_substep"),
                   ref.code.function(name + "_nlp_stage_cost"), pb.nx(), pb.nu(),
                   pb.integrator_steps};
  ref.nlp_terminal = ref.code.function(name + "_nlp_terminal");
  if (!pb.constraints.empty()) {
    ref.constr = ref.code.function(name + "_ref_constr");
    ref.constr_hess = ref.code.function(name + "_ref_constr_hess");
  }
  return ref;
}

}  // namespace loong::validation
