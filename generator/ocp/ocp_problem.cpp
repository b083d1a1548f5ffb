#include "ocp/ocp_problem.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "airframe/airframe.hpp"

namespace loong::ocp {
namespace {

[[noreturn]] void fail(const OcpProblem& pb, const std::string& what) {
  throw std::invalid_argument(fmt::format("OCP '{}': {}", pb.name, what));
}

void check_column(const OcpProblem& pb, const sym::Mat& m, int size, const char* field) {
  if (m.size() != size || (size > 0 && m.cols() != 1)) {
    fail(pb, fmt::format("{} must be a column of {} entries, has {}x{}", field, size, m.rows(),
                         m.cols()));
  }
}

void check_weights(const OcpProblem& pb, const sym::Mat& w, const char* field) {
  for (int i = 0; i < w.size(); ++i) {
    if (w[i].is_const() && !(w[i].value() >= 0.0)) {
      fail(pb, fmt::format("{}[{}] = {} is negative", field, i, w[i].value()));
    }
  }
}

void check_bounds(const OcpProblem& pb, const std::vector<BoxBound>& bounds, int n,
                  const char* field) {
  int previous = -1;
  for (const BoxBound& b : bounds) {
    if (b.index <= previous || b.index >= n) {
      fail(pb,
           fmt::format("{}: index {} out of range 0..{} or not increasing", field, b.index, n - 1));
    }
    if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper) {
      fail(pb, fmt::format("{}: bound [{}, {}] on index {} is empty or NaN", field, b.lower,
                           b.upper, b.index));
    }
    previous = b.index;
  }
}

// Every symbol in e (iterative walk over the DAG: expression graphs can be deep).
std::unordered_set<std::uint32_t> symbols_of(const sym::Expr& e) {
  std::unordered_set<std::uint32_t> seen, symbols;
  std::vector<sym::Expr> stack{e};
  while (!stack.empty()) {
    const sym::Expr n = stack.back();
    stack.pop_back();
    if (!seen.insert(n.id()).second) continue;
    if (n.is_symbol()) symbols.insert(n.id());
    for (int i = 0; i < n.arity(); ++i) stack.push_back(n.arg(i));
  }
  return symbols;
}

void check_constraint(const OcpProblem& pb, const StageConstraint& c, std::size_t index,
                      const std::unordered_set<std::uint32_t>& allowed) {
  const std::string what = fmt::format("constraints[{}] '{}'", index, c.name);
  if (c.name.empty()) fail(pb, fmt::format("constraints[{}] has no name", index));
  for (std::uint32_t id : symbols_of(c.h)) {
    if (!allowed.count(id)) {
      fail(pb, fmt::format("{}: h uses symbol {} that is not in x, u or p", what,
                           sym::Expr::from_id(id).name()));
    }
  }
  if (std::isnan(c.lower) || std::isnan(c.upper) || c.lower > c.upper)
    fail(pb, fmt::format("{}: bounds [{}, {}] are empty or NaN", what, c.lower, c.upper));
  if (std::isinf(c.lower) && c.lower > 0) fail(pb, fmt::format("{}: lower bound is +inf", what));
  if (std::isinf(c.upper) && c.upper < 0) fail(pb, fmt::format("{}: upper bound is -inf", what));
  if (std::isinf(c.lower) && std::isinf(c.upper))
    fail(pb, fmt::format("{}: both bounds are infinite (the row constrains nothing)", what));
  if (c.first_stage < 0 || c.first_stage > c.last_stage || c.last_stage > pb.horizon) {
    fail(pb, fmt::format("{}: stages {}..{} outside 0..{}", what, c.first_stage, c.last_stage,
                         pb.horizon));
  }
  const bool uses_u = depends_on(c.h, pb.u);
  if (uses_u && c.last_stage > pb.horizon - 1)
    fail(pb, fmt::format("{}: h depends on u, so it cannot reach stage N = {}", what, pb.horizon));
  if (!uses_u && c.first_stage == 0)
    fail(pb, fmt::format("{}: on stage 0 h would be a constant (x_0 is fixed, h does not depend "
                         "on u)",
                         what));
  if (c.soft) {
    if (!(std::isfinite(c.l1_weight) && std::isfinite(c.l2_weight) && c.l1_weight >= 0.0 &&
          c.l2_weight >= 0.0 && c.l1_weight + c.l2_weight > 0.0)) {
      fail(pb, fmt::format("{}: soft slack weights (l1 {}, l2 {}) must be finite, >= 0 and not "
                           "both 0",
                           what, c.l1_weight, c.l2_weight));
    }
  } else if (c.l1_weight != 0.0 || c.l2_weight != 0.0) {
    fail(pb, fmt::format("{}: a hard constraint has no slack weights", what));
  }
}

}  // namespace

bool depends_on(const sym::Expr& e, const sym::Mat& m) {
  const std::unordered_set<std::uint32_t> symbols = symbols_of(e);
  for (const sym::Expr& s : m.elements())
    if (symbols.count(s.id())) return true;
  return false;
}

sym::Mat OcpProblem::discrete_dynamics() const {
  return discretise(xdot, x, u, dt, integrator, integrator_steps);
}

sym::Mat OcpProblem::substep_dynamics() const {
  return discretise(xdot, x, u, dt / integrator_steps, integrator, 1);
}

void validate(const OcpProblem& pb) {
  if (pb.horizon < 1) fail(pb, fmt::format("horizon must be >= 1, got {}", pb.horizon));
  if (pb.nx() < 1 || pb.x.cols() != 1) fail(pb, "x must be a non-empty column of symbols");
  if (pb.u.size() > 0 && pb.u.cols() != 1) fail(pb, "u must be a column of symbols");
  if (pb.p.size() > 0 && pb.p.cols() != 1) fail(pb, "p must be a column of symbols");
  std::unordered_set<std::uint32_t> seen;
  for (const sym::Mat* m : {&pb.x, &pb.u, &pb.p}) {
    for (const sym::Expr& e : m->elements()) {
      if (!e.is_symbol()) fail(pb, "x, u and p must hold symbols only");
      if (!seen.insert(e.id()).second) fail(pb, "symbol " + e.name() + " used twice in x, u, p");
    }
  }
  check_column(pb, pb.xdot, pb.nx(), "xdot");
  if (!(std::isfinite(pb.dt) && pb.dt > 0.0)) fail(pb, fmt::format("dt = {} not > 0", pb.dt));
  if (pb.integrator_steps < 1 || pb.integrator_steps > airframe::kMaxIntegratorSteps) {
    fail(pb, fmt::format("integrator_steps = {} outside 1..{}", pb.integrator_steps,
                         airframe::kMaxIntegratorSteps));
  }
  check_column(pb, pb.stage_weight, pb.stage_residual.size(), "stage_weight");
  check_column(pb, pb.terminal_weight, pb.terminal_residual.size(), "terminal_weight");
  check_column(pb, pb.stage_linear_x, pb.nx(), "stage_linear_x");
  check_column(pb, pb.stage_linear_u, pb.nu(), "stage_linear_u");
  check_column(pb, pb.terminal_linear_x, pb.nx(), "terminal_linear_x");
  check_weights(pb, pb.stage_weight, "stage_weight");
  check_weights(pb, pb.terminal_weight, "terminal_weight");
  check_bounds(pb, pb.state_bounds, pb.nx(), "state_bounds");
  check_bounds(pb, pb.input_bounds, pb.nu(), "input_bounds");
  for (std::size_t i = 0; i < pb.constraints.size(); ++i) {
    check_constraint(pb, pb.constraints[i], i, seen);
    for (std::size_t j = 0; j < i; ++j)
      if (pb.constraints[j].name == pb.constraints[i].name)
        fail(pb, fmt::format("constraints[{}]: name '{}' used twice", i, pb.constraints[i].name));
  }
  const SoftRows& s = pb.soft_rows;
  if (s.rows < 0) fail(pb, "soft_rows.rows is negative");
  if (s.rows > 0) {
    if (s.first_stage < 1 || s.first_stage > s.last_stage || s.last_stage > pb.horizon) {
      fail(pb, fmt::format("soft rows on stages {}..{} outside 1..{}", s.first_stage, s.last_stage,
                           pb.horizon));
    }
    if (s.cols < 1 || s.cols > pb.nx()) {
      fail(pb, fmt::format("soft_rows.cols = {} outside 1..{}", s.cols, pb.nx()));
    }
    if (!(s.l1_weight >= 0.0 && s.l2_weight >= 0.0 && std::isfinite(s.l1_weight) &&
          std::isfinite(s.l2_weight))) {
      fail(pb, "soft-row slack weights must be finite and >= 0");
    }
  }
}

}  // namespace loong::ocp
