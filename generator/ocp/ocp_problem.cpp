#include "ocp/ocp_problem.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <unordered_set>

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

}  // namespace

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
