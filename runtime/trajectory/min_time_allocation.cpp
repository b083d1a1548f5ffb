#include "trajectory/min_time_allocation.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "trajectory/feasible_time_scaling.hpp"
#include "trajectory/minco_s3.hpp"

namespace loong::trajectory {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kFiniteDifferenceStep = 1e-6;  // in log-duration, i.e. relative in T

class MinTimeNlp : public Ipopt::TNLP {
 public:
  MinTimeNlp(const WaypointProblem& problem, const SampledLimits& limits,
             const MinTimeOptions& options, const Eigen::VectorXd& start)
      : problem_(problem),
        limits_(limits),
        options_(options),
        m_(problem.num_segments()),
        n_con_(limits.num_constraints(problem.num_segments())),
        minco_(problem.num_segments()),
        start_(start),
        durations_(m_),
        g_plus_(n_con_),
        g_minus_(n_con_),
        best_(start) {}

  const Eigen::VectorXd& solution() const { return best_; }
  bool has_solution() const { return has_solution_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = m_;
    m = n_con_;
    nnz_jac_g = m_ * n_con_;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::log(options_.min_duration);
      x_u[i] = std::log(options_.max_duration);
    }
    (void)m;
    limits_.bounds(m_, g_l, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = std::log(start_[i]);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = 0.0;
    for (Index i = 0; i < n; ++i) obj += std::exp(x[i]);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    for (Index i = 0; i < n; ++i) grad[i] = std::exp(x[i]);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    return constraints(x, n, g);
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {  // structure: dense, row-major
      Index k = 0;
      for (Index r = 0; r < n_con_; ++r) {
        for (Index c = 0; c < n; ++c) {
          rows[k] = r;
          cols[k] = c;
          ++k;
        }
      }
      return true;
    }
    std::vector<Number> xp(x, x + n);
    for (Index c = 0; c < n; ++c) {
      xp[c] = x[c] + kFiniteDifferenceStep;
      if (!constraints(xp.data(), n, g_plus_.data())) return false;
      xp[c] = x[c] - kFiniteDifferenceStep;
      if (!constraints(xp.data(), n, g_minus_.data())) return false;
      xp[c] = x[c];
      for (Index r = 0; r < n_con_; ++r) {
        values[r * n + c] = (g_plus_[r] - g_minus_[r]) / (2.0 * kFiniteDifferenceStep);
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    for (Index i = 0; i < n; ++i) best_[i] = std::exp(x[i]);
    has_solution_ = best_.allFinite();
  }

 private:
  bool constraints(const Number* x, Index n, Number* g) {
    for (Index i = 0; i < n; ++i) durations_[i] = std::exp(x[i]);
    if (minco_.solve(problem_.waypoints, durations_, problem_.v0, problem_.a0, problem_.vf,
                     problem_.af) != Status::kOk) {
      return false;
    }
    // A singular flatness map (free fall) makes Ipopt shorten its step.
    return limits_.evaluate(minco_.trajectory(), g) == Status::kOk;
  }

  const WaypointProblem& problem_;
  const SampledLimits& limits_;
  const MinTimeOptions& options_;
  Index m_, n_con_;
  MincoS3 minco_;
  Eigen::VectorXd start_, durations_;
  std::vector<Number> g_plus_, g_minus_;
  Eigen::VectorXd best_;
  bool has_solution_ = false;
};

}  // namespace

MinTimeAllocator::MinTimeAllocator(const SampledLimits& limits, const MinTimeOptions& options)
    : limits_(limits), options_(options) {}

Status MinTimeAllocator::optimize(const WaypointProblem& problem,
                                  const Eigen::Ref<const Eigen::VectorXd>& initial_durations,
                                  MinTimeResult* result) const {
  const int m = problem.num_segments();
  if (m < 1) return Status::kNoSegments;
  if (initial_durations.size() != m) return Status::kOutOfRange;
  if (!problem.waypoints.allFinite() || !initial_durations.allFinite() || !problem.v0.allFinite() ||
      !problem.a0.allFinite() || !problem.vf.allFinite() || !problem.af.allFinite()) {
    return Status::kNonFiniteInput;
  }
  if ((initial_durations.array() <= 0.0).any()) return Status::kNonPositiveDuration;

  MincoS3 minco(m);
  ScalingResult start_scaling;
  Status s = feasible_uniform_scaling(problem, initial_durations, limits_, &minco, &start_scaling);
  if (s != Status::kOk) return s;
  const Eigen::VectorXd start = start_scaling.scale * initial_durations;
  result->initial_total = start_scaling.total_duration;

  Ipopt::SmartPtr<MinTimeNlp> nlp = new MinTimeNlp(problem, limits_, options_, start);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options_.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", options_.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options_.tolerance);
  app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return Status::kOptimizerFailed;
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result->ipopt_status = static_cast<int>(status);
  result->iterations = IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  if ((status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) ||
      !nlp->has_solution()) {
    return Status::kOptimizerFailed;
  }

  const Eigen::VectorXd ipopt_durations = nlp->solution();
  result->ipopt_total = ipopt_durations.sum();
  s = minco.solve(problem.waypoints, ipopt_durations, problem.v0, problem.a0, problem.vf,
                  problem.af);
  if (s != Status::kOk) return s;
  s = limits_.max_violation(minco.trajectory(), &result->ipopt_violation);
  if (s != Status::kOk) return s;

  // Remove Ipopt's residual (within-tolerance) violation by the smallest uniform stretch.
  ScalingResult clean;
  s = feasible_uniform_scaling(problem, ipopt_durations, limits_, &minco, &clean, 1e-9);
  if (s != Status::kOk) return s;
  const double scale = std::max(1.0, clean.scale);
  result->durations = scale * ipopt_durations;
  result->total_duration = result->durations.sum();
  s = minco.solve(problem.waypoints, result->durations, problem.v0, problem.a0, problem.vf,
                  problem.af);
  if (s != Status::kOk) return s;
  return limits_.max_violation(minco.trajectory(), &result->max_violation);
}

}  // namespace loong::trajectory
