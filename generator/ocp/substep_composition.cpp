#include "ocp/substep_composition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "symbolic/ad.hpp"

namespace loong::ocp {
namespace {

using Pattern = std::vector<std::vector<bool>>;

Pattern pattern_of(const sym::Mat& m) {
  Pattern p(static_cast<std::size_t>(m.rows()), std::vector<bool>(m.cols(), false));
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) p[i][j] = !m(i, j).is_const(0.0);
  return p;
}

// Boolean product a * b (a: n x m, b: m x k).
Pattern product(const Pattern& a, const Pattern& b) {
  const std::size_t k = b.empty() ? 0 : b[0].size();
  Pattern c(a.size(), std::vector<bool>(k, false));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t l = 0; l < b.size(); ++l)
      if (a[i][l])
        for (std::size_t j = 0; j < k; ++j) c[i][j] = c[i][j] || b[l][j];
  return c;
}

// Replaces every @KEY@ of `text` by its value: the C below reads as C, not as format strings.
std::string fill(std::string text, const std::vector<std::pair<std::string, std::string>>& keys) {
  for (const auto& [key, value] : keys) {
    const std::string token = "@" + key + "@";
    for (std::size_t at = text.find(token); at != std::string::npos;
         at = text.find(token, at + value.size())) {
      text.replace(at, token.size(), value);
    }
  }
  return text;
}

const codegen::CFunctionInfo& required(const codegen::CModule& module, const std::string& name,
                                       const std::string& by) {
  for (const auto& f : module.functions())
    if (f.name == name) return f;
  throw std::invalid_argument(
      fmt::format("{}: the module must hold {} before the composition is added", by, name));
}

codegen::CFunctionInfo composed_info(const std::string& name, std::vector<std::string> inputs,
                                     std::vector<int> sizes) {
  codegen::CFunctionInfo info;
  info.name = name;
  info.input_names = std::move(inputs);
  info.input_sizes = std::move(sizes);
  return info;
}

// Ac <- A_i Ac, Bc <- A_i Bc + B_i (t, tb scratch; pointers swapped), skipping A_i's zeros.
constexpr const char* kChainStep = R"(      for (i = 0; i < @NX@ * @NX@; ++i) t[i] = 0.0;
      for (i = 0; i < @NX@ * @NU@; ++i) tb[i] = bi[i];
      for (i = 0; i < @NX@; ++i)
        for (l = 0; l < @NX@; ++l) {
          const double a = ai[i * @NX@ + l];
          if (a == 0.0) continue;
          for (j = 0; j < @NX@; ++j) t[i * @NX@ + j] += a * ac[l * @NX@ + j];
          for (j = 0; j < @NU@; ++j) tb[i * @NU@ + j] += a * bc[l * @NU@ + j];
        }
      swap = ac;
      ac = t;
      t = swap;
      swap = bc;
      bc = tb;
      tb = swap;
)";

constexpr const char* kStage =
    R"(int @NAME@_stage(const double* const* LOONG_RESTRICT in, double* const* LOONG_RESTRICT out, double* LOONG_RESTRICT work) {
  /* @S@ sub-step(s) of @NAME@_substep composed at run time (x_{i+1} = phi(x_i, u);
   * A = A_{S-1}...A_0, B = sum_i A_{S-1}...A_{i+1} B_i, accumulated forward), the cost terms
   * once at the stage start. Scratch: the called functions' work, then this function's. */
  double* const sub = work;
  double* xa = work + @W@;
  double* xb = xa + @NX@;
  double* const uu = xb + @NX@;
  double* const pp = uu + @NU@;
  double* const ai = pp + @NP1@;
  double* const bi = ai + @NX@ * @NX@;
  double* ac = bi + @NX@ * @NU@;
  double* bc = ac + @NX@ * @NX@;
  double* t = bc + @NX@ * @NU@;
  double* tb = t + @NX@ * @NX@;
  double* swap;
  const double* fin[3];
  double* fout[6];
  const int jac = out[1] != 0 || out[2] != 0;
  int s, i, j, l;
  /* Inputs copied first: outputs may alias inputs (the emitter's convention). */
  for (i = 0; i < @NX@; ++i) xa[i] = in[0][i];
  for (i = 0; i < @NU@; ++i) uu[i] = in[1][i];
  for (i = 0; i < @NP@; ++i) pp[i] = in[2][i];
  if (out[3] || out[4] || out[5] || out[6] || out[7] || out[8]) {
    fin[0] = xa;
    fin[1] = uu;
    fin[2] = pp;
    for (i = 0; i < 6; ++i) fout[i] = out[3 + i];
    if (@NAME@_stage_cost(fin, fout, sub) != 0) return 1;
  }
  if (!out[0] && !jac) return 0;
  if (@S@ == 1) { /* one sub-step: phi's outputs are the stage's, no copies */
    fin[0] = xa;
    fin[1] = uu;
    fout[0] = out[0];
    fout[1] = out[1];
    fout[2] = out[2];
    return @NAME@_substep(fin, fout, sub) != 0;
  }
  for (s = 0; s < @S@; ++s) {
    fin[0] = xa;
    fin[1] = uu;
    fout[0] = xb;
    fout[1] = jac ? (s == 0 ? ac : ai) : 0;
    fout[2] = jac ? (s == 0 ? bc : bi) : 0;
    if (@NAME@_substep(fin, fout, sub) != 0) return 1;
    if (jac && s > 0) {
@CHAIN@    }
    swap = xa;
    xa = xb;
    xb = swap;
  }
  if (out[0])
    for (i = 0; i < @NX@; ++i) out[0][i] = xa[i];
  if (out[1])
    for (i = 0; i < @NX@ * @NX@; ++i) out[1][i] = ac[i];
  if (out[2])
    for (i = 0; i < @NX@ * @NU@; ++i) out[2][i] = bc[i];
  return 0;
}
)";

constexpr const char* kStageHess =
    R"(int @NAME@_stage_hess(const double* const* LOONG_RESTRICT in, double* const* LOONG_RESTRICT out, double* LOONG_RESTRICT work) {
  /* Hessian of l + lambda'F over @S@ sub-step(s) (substep_composition.hpp): forward states
   * and Jacobians, backward adjoints mu_S = lambda, mu_i = A_i' mu_{i+1}, then
   * sum_i J_i' Hess(mu_{i+1}'phi)(x_i, u) J_i with J_i = [[Ac_i, Bc_i], [0, I]], plus the cost's
   * Hessian at the stage start. Row-major blocks; Q and R mirrored from their lower triangles. */
  double* const sub = work;
  double* const xs = work + @W@;           /* x_0..x_S */
  double* const as = xs + @S1@ * @NX@;     /* A_0..A_{S-1} */
  double* const bs = as + @S@ * @NX@ * @NX@; /* B_0..B_{S-1} */
  double* const mu = bs + @S@ * @NX@ * @NU@; /* mu_1..mu_S */
  double* const uu = mu + @S@ * @NX@;
  double* const pp = uu + @NU@;
  double* const hxx = pp + @NP1@;
  double* const hux = hxx + @NX@ * @NX@;
  double* const huu = hux + @NU@ * @NX@;
  double* const q = huu + @NU@ * @NU@;
  double* const sm = q + @NX@ * @NX@;
  double* const r = sm + @NU@ * @NX@;
  double* ac = r + @NU@ * @NU@;
  double* bc = ac + @NX@ * @NX@;
  double* t = bc + @NX@ * @NU@;
  double* tb = t + @NX@ * @NX@;
  const double* ai;
  const double* bi;
  double* swap;
  const double* fin[3];
  double* fout[3];
  int s, i, j, l;
  for (i = 0; i < @NX@; ++i) xs[i] = in[0][i];
  for (i = 0; i < @NU@; ++i) uu[i] = in[1][i];
  for (i = 0; i < @NP@; ++i) pp[i] = in[2][i];
  for (i = 0; i < @NX@; ++i) mu[(@S@ - 1) * @NX@ + i] = in[3][i];
  for (s = 0; s < @S@; ++s) {
    fin[0] = xs + s * @NX@;
    fin[1] = uu;
    fout[0] = xs + (s + 1) * @NX@;
    fout[1] = as + s * @NX@ * @NX@;
    fout[2] = bs + s * @NX@ * @NU@;
    if (@NAME@_substep(fin, fout, sub) != 0) return 1;
  }
  for (s = @S@ - 1; s > 0; --s) {
    const double* a = as + s * @NX@ * @NX@;
    const double* next = mu + s * @NX@;
    double* m = mu + (s - 1) * @NX@;
    for (j = 0; j < @NX@; ++j) m[j] = 0.0;
    for (i = 0; i < @NX@; ++i)
      for (j = 0; j < @NX@; ++j) m[j] += a[i * @NX@ + j] * next[i];
  }
  fin[0] = xs;
  fin[1] = uu;
  fin[2] = pp;
  fout[0] = q;
  fout[1] = sm;
  fout[2] = r;
  if (@NAME@_stage_cost_hess(fin, fout, sub) != 0) return 1;
  for (s = 0; s < @S@; ++s) {
    fin[0] = xs + s * @NX@;
    fin[1] = uu;
    fin[2] = mu + s * @NX@;
    fout[0] = hxx;
    fout[1] = hux;
    fout[2] = huu;
    if (@NAME@_substep_hess(fin, fout, sub) != 0) return 1;
    if (s == 0) {
      for (i = 0; i < @NX@ * @NX@; ++i) q[i] += hxx[i];
      for (i = 0; i < @NU@ * @NX@; ++i) sm[i] += hux[i];
      for (i = 0; i < @NU@ * @NU@; ++i) r[i] += huu[i];
    } else {
      /* t = Hxx Ac, tb = Hxx Bc; Q += Ac' t (lower), S += Bc' t + Hux Ac,
       * R += Bc' tb + Hux Bc + (Hux Bc)' + Huu (lower). */
      for (i = 0; i < @NX@; ++i) {
        for (j = 0; j < @NX@; ++j) t[i * @NX@ + j] = 0.0;
        for (j = 0; j < @NU@; ++j) tb[i * @NU@ + j] = 0.0;
        for (l = 0; l < @NX@; ++l) {
          const double h = hxx[i * @NX@ + l];
          if (h == 0.0) continue;
          for (j = 0; j < @NX@; ++j) t[i * @NX@ + j] += h * ac[l * @NX@ + j];
          for (j = 0; j < @NU@; ++j) tb[i * @NU@ + j] += h * bc[l * @NU@ + j];
        }
      }
      for (i = 0; i < @NX@; ++i)
        for (j = 0; j <= i; ++j) {
          double v = 0.0;
          for (l = 0; l < @NX@; ++l) v += ac[l * @NX@ + i] * t[l * @NX@ + j];
          q[i * @NX@ + j] += v;
        }
      for (i = 0; i < @NU@; ++i)
        for (j = 0; j < @NX@; ++j) {
          double v = 0.0;
          for (l = 0; l < @NX@; ++l)
            v += bc[l * @NU@ + i] * t[l * @NX@ + j] + hux[i * @NX@ + l] * ac[l * @NX@ + j];
          sm[i * @NX@ + j] += v;
        }
      for (i = 0; i < @NU@; ++i)
        for (j = 0; j <= i; ++j) {
          double v = huu[i * @NU@ + j];
          for (l = 0; l < @NX@; ++l)
            v += bc[l * @NU@ + i] * tb[l * @NU@ + j] + hux[i * @NX@ + l] * bc[l * @NU@ + j] +
                 hux[j * @NX@ + l] * bc[l * @NU@ + i];
          r[i * @NU@ + j] += v;
        }
    }
    if (s + 1 == @S@) break;
    ai = as + s * @NX@ * @NX@;
    bi = bs + s * @NX@ * @NU@;
    if (s == 0) {
      for (i = 0; i < @NX@ * @NX@; ++i) ac[i] = ai[i];
      for (i = 0; i < @NX@ * @NU@; ++i) bc[i] = bi[i];
    } else {
@CHAIN@    }
  }
  for (i = 0; i < @NX@; ++i)
    for (j = 0; j < i; ++j) q[j * @NX@ + i] = q[i * @NX@ + j];
  for (i = 0; i < @NU@; ++i)
    for (j = 0; j < i; ++j) r[j * @NU@ + i] = r[i * @NU@ + j];
  if (out[0])
    for (i = 0; i < @NX@ * @NX@; ++i) out[0][i] = q[i];
  if (out[1])
    for (i = 0; i < @NU@ * @NX@; ++i) out[1][i] = sm[i];
  if (out[2])
    for (i = 0; i < @NU@ * @NU@; ++i) out[2][i] = r[i];
  return 0;
}
)";

std::vector<std::pair<std::string, std::string>> keys(const OcpProblem& pb, int work) {
  return {{"CHAIN", kChainStep},
          {"NAME", pb.name},
          {"NX", std::to_string(pb.nx())},
          {"NU", std::to_string(pb.nu())},
          {"NP1", std::to_string(std::max(pb.np(), 1))},
          {"NP", std::to_string(pb.np())},
          {"S1", std::to_string(pb.integrator_steps + 1)},
          {"S", std::to_string(pb.integrator_steps)},
          {"W", std::to_string(work)}};
}

}  // namespace

JacobianPatterns composed_jacobian_patterns(const OcpProblem& pb) {
  validate(pb);
  const sym::Mat phi = pb.substep_dynamics();
  const Pattern ai = pattern_of(sym::jacobian(phi, pb.x));
  const Pattern bi = pattern_of(sym::jacobian(phi, pb.u));
  JacobianPatterns p{ai, bi};
  for (int s = 1; s < pb.integrator_steps; ++s) {
    p.a = product(ai, p.a);
    Pattern b = product(ai, p.b);
    for (std::size_t i = 0; i < b.size(); ++i)
      for (std::size_t j = 0; j < b[i].size(); ++j) b[i][j] = b[i][j] || bi[i][j];
    p.b = std::move(b);
  }
  return p;
}

void add_composed_stage(const OcpProblem& pb, codegen::CModule& module) {
  const std::string by = pb.name + "_stage";
  const auto& step = required(module, pb.name + "_substep", by);
  const auto& cost = required(module, pb.name + "_stage_cost", by);
  const int nx = pb.nx(), nu = pb.nu(), np1 = std::max(pb.np(), 1);
  const int sub = std::max({step.work_size, cost.work_size, 0});
  codegen::CFunctionInfo info = composed_info(by, {"x", "u", "p"}, {nx, nu, pb.np()});
  info.output_names = {"F", "A", "B", "Q", "S", "R", "q", "r", "cost"};
  info.output_sparsity = {
      sym::Sparsity::dense(nx, 1),  sym::Sparsity::dense(nx, nx), sym::Sparsity::dense(nu, nx),
      sym::Sparsity::dense(nx, nx), sym::Sparsity::dense(nx, nu), sym::Sparsity::dense(nu, nu),
      sym::Sparsity::dense(nx, 1),  sym::Sparsity::dense(nu, 1),  sym::Sparsity::dense(1, 1)};
  info.work_size = sub + 2 * nx + nu + np1 + 3 * nx * nx + 3 * nx * nu;
  info.ops.shared = pb.integrator_steps * step.ops.shared + cost.ops.shared;
  info.ops.tree = pb.integrator_steps * step.ops.tree + cost.ops.tree;
  module.add_handwritten(std::move(info), fill(kStage, keys(pb, sub)));
}

void add_composed_stage_hessian(const OcpProblem& pb, codegen::CModule& module) {
  const std::string by = pb.name + "_stage_hess";
  const auto& step = required(module, pb.name + "_substep", by);
  const auto& hess = required(module, pb.name + "_substep_hess", by);
  const auto& cost = required(module, pb.name + "_stage_cost_hess", by);
  const int nx = pb.nx(), nu = pb.nu(), np1 = std::max(pb.np(), 1), s = pb.integrator_steps;
  const int sub = std::max({step.work_size, hess.work_size, cost.work_size, 0});
  codegen::CFunctionInfo info = composed_info(by, {"x", "u", "p", "lambda"}, {nx, nu, pb.np(), nx});
  info.output_names = {"Q", "S", "R"};
  info.output_sparsity = {sym::Sparsity::dense(nx, nx), sym::Sparsity::dense(nx, nu),
                          sym::Sparsity::dense(nu, nu)};
  info.work_size = sub + (s + 1) * nx + s * (nx * nx + nx * nu + nx) + nu + np1 +
                   2 * (nx * nx + nu * nx + nu * nu) + 2 * (nx * nx + nx * nu);
  info.ops.shared = s * (step.ops.shared + hess.ops.shared) + cost.ops.shared;
  info.ops.tree = s * (step.ops.tree + hess.ops.tree) + cost.ops.tree;
  module.add_handwritten(std::move(info), fill(kStageHess, keys(pb, sub)));
}

}  // namespace loong::ocp
