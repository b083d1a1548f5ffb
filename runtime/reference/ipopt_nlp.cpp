#include "reference/ipopt_nlp.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <cmath>
#include <set>
#include <stdexcept>

#include "reference/ipopt_status.hpp"
#include "reference/ipopt_tnlp_adapter.hpp"

namespace loong::reference {
namespace {

void fail(const std::string& why) {
  throw std::invalid_argument("NlpProblem: " + why);
}

void requireSize(const Eigen::VectorXd& v, int expected, const char* name) {
  if (v.size() != expected) {
    fail(std::string(name) + " has size " + std::to_string(v.size()) + ", expected " +
         std::to_string(expected));
  }
}

void requireNoNan(const Eigen::VectorXd& v, const char* name) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isnan(v(i))) fail(std::string(name) + "[" + std::to_string(i) + "] is NaN");
  }
}

void checkBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const char* name) {
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    if (lower(i) > upper(i)) {
      fail(std::string(name) + " bounds crossed at index " + std::to_string(i) + ": " +
           std::to_string(lower(i)) + " > " + std::to_string(upper(i)));
    }
  }
}

void checkStructure(const SparsityTriplets& s, int rows, int cols, bool lower_triangle,
                    const char* name) {
  if (s.rows.size() != s.cols.size()) {
    fail(std::string(name) + " structure: row and column arrays differ in length");
  }
  std::set<std::pair<int, int>> seen;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    const int r = s.rows[k];
    const int c = s.cols[k];
    const std::string where = std::string(name) + " entry " + std::to_string(k) + " (" +
                              std::to_string(r) + ", " + std::to_string(c) + ")";
    if (r < 0 || r >= rows || c < 0 || c >= cols) fail(where + " is out of range");
    if (lower_triangle && r < c) fail(where + " is above the diagonal; give the lower triangle");
    // Ipopt would silently add duplicates; a duplicated declaration is almost always a bug.
    if (!seen.insert({r, c}).second) fail(where + " is declared twice");
  }
}

}  // namespace

void NlpProblem::validate() const {
  if (n <= 0) fail("number of variables must be positive");
  if (m < 0) fail("number of constraints must be >= 0");
  requireSize(x_lower, n, "x_lower");
  requireSize(x_upper, n, "x_upper");
  requireSize(g_lower, m, "g_lower");
  requireSize(g_upper, m, "g_upper");
  requireSize(x0, n, "x0");
  requireNoNan(x_lower, "x_lower");
  requireNoNan(x_upper, "x_upper");
  requireNoNan(g_lower, "g_lower");
  requireNoNan(g_upper, "g_upper");
  if (!x0.allFinite()) fail("x0 is not finite");
  checkBounds(x_lower, x_upper, "variable");
  checkBounds(g_lower, g_upper, "constraint");
  if (!objective) fail("objective callback is empty");
  if (!gradient) fail("gradient callback is empty");
  if (m > 0 && !constraints) fail("constraints callback is empty but m > 0");
  checkStructure(jacobian_structure, m, n, false, "Jacobian");
  if (jacobian_structure.nonZeros() > 0 && !jacobian_values) {
    fail("Jacobian structure declared but jacobian_values callback is empty");
  }
  if (hessian_values) checkStructure(hessian_structure, n, n, true, "Hessian");
}

IpoptResult solveWithIpopt(const NlpProblem& problem, const IpoptOptions& options) {
  problem.validate();
  if (!(options.tolerance > 0.0))
    throw std::invalid_argument("IpoptOptions: tolerance must be > 0");
  if (options.max_iterations < 0) {
    throw std::invalid_argument("IpoptOptions: max_iterations must be >= 0");
  }

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& opts = *app->Options();
  auto set_string = [&](const std::string& name, const std::string& value) {
    if (!opts.SetStringValue(name, value)) {
      throw std::invalid_argument("IpoptOptions: Ipopt rejected option " + name + " = " + value);
    }
  };
  auto set_number = [&](const std::string& name, double value) {
    if (!opts.SetNumericValue(name, value)) {
      throw std::invalid_argument("IpoptOptions: Ipopt rejected option " + name + " = " +
                                  std::to_string(value));
    }
  };
  auto set_integer = [&](const std::string& name, int value) {
    if (!opts.SetIntegerValue(name, value)) {
      throw std::invalid_argument("IpoptOptions: Ipopt rejected option " + name + " = " +
                                  std::to_string(value));
    }
  };
  set_integer("print_level", options.print_level);
  set_string("sb", "yes");  // no copyright banner on stdout
  set_number("tol", options.tolerance);
  set_integer("max_iter", options.max_iterations);
  set_string("linear_solver", options.linear_solver);
  if (!problem.hessian_values) set_string("hessian_approximation", "limited-memory");
  for (const auto& [name, value] : options.string_options) set_string(name, value);
  for (const auto& [name, value] : options.numeric_options) set_number(name, value);
  for (const auto& [name, value] : options.integer_options) set_integer(name, value);

  IpoptResult result;
  result.x = problem.x0;
  result.constraint_multipliers = Eigen::VectorXd::Zero(problem.m);
  result.lower_bound_multipliers = Eigen::VectorXd::Zero(problem.n);
  result.upper_bound_multipliers = Eigen::VectorXd::Zero(problem.n);
  result.constraint_values = Eigen::VectorXd::Zero(problem.m);

  const Ipopt::ApplicationReturnStatus init_status = app->Initialize();
  if (init_status != Ipopt::Solve_Succeeded) {
    result.status = fromIpoptStatus(init_status);
    result.status_text = "Ipopt initialisation failed: " + ipoptStatusText(result.status);
    return result;
  }

  auto* adapter = new IpoptTnlpAdapter(problem, result);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = adapter;  // Ipopt's reference counting owns it
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);

  result.status = fromIpoptStatus(status);
  result.status_text = ipoptStatusText(result.status);
  if (adapter->callbackFailed()) {
    result.status_text = ipoptStatusText(IpoptStatus::kCallbackFailed) + " " +
                         result.callback_error + " (Ipopt: " + result.status_text + ")";
    result.status = IpoptStatus::kCallbackFailed;
  }
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  result.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : adapter->lastIteration();
  result.success = result.status == IpoptStatus::kSolveSucceeded ||
                   result.status == IpoptStatus::kSolvedToAcceptableLevel;
  // An aborted solve may never reach finalize_solution, or leave non-finite iterates there;
  // keep the starting point rather than hand NaN to the caller.
  const bool finite_iterate =
      result.x.allFinite() && std::isfinite(result.objective) &&
      result.constraint_multipliers.allFinite() && result.lower_bound_multipliers.allFinite() &&
      result.upper_bound_multipliers.allFinite() && result.constraint_values.allFinite();
  if (!adapter->finalized() || !finite_iterate) {
    if (adapter->finalized()) result.status_text += " (non-finite final iterate discarded)";
    result.success = false;
    result.x = problem.x0;
    result.objective = 0.0;
    result.constraint_multipliers.setZero(problem.m);
    result.lower_bound_multipliers.setZero(problem.n);
    result.upper_bound_multipliers.setZero(problem.n);
    result.constraint_values.setZero(problem.m);
  }
  return result;
}

}  // namespace loong::reference
