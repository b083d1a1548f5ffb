#pragma once
// Reference optimiser: a generic sparse NLP
//   min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u
// solved by Ipopt through its C++ TNLP interface. Sparsity structures are declared once as
// triplets; callbacks fill values in that order. Used to cross-check generated solvers.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace loong::reference {

// Bounds at or beyond +-1e19 are treated by Ipopt as infinite (its nlp_*_bound_inf default).
inline constexpr double kNlpInfinity = 1e20;

struct SparsityTriplets {
  std::vector<int> rows;
  std::vector<int> cols;
  int nonZeros() const { return static_cast<int>(rows.size()); }
};

struct NlpProblem {
  int n = 0;                         // variables
  int m = 0;                         // constraints
  Eigen::VectorXd x_lower, x_upper;  // size n
  Eigen::VectorXd g_lower, g_upper;  // size m (equality: g_lower == g_upper)
  Eigen::VectorXd x0;                // size n

  std::function<double(const Eigen::VectorXd& x)> objective;
  std::function<void(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad)> gradient;
  // Required when m > 0.
  std::function<void(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g)> constraints;
  SparsityTriplets jacobian_structure;  // entries of dg/dx
  std::function<void(const Eigen::VectorXd& x, double* values)> jacobian_values;
  // Lower triangle (row >= col) of  obj_factor * Hess f + sum_i lambda_i Hess g_i.
  // If hessian_values is empty Ipopt uses its limited-memory quasi-Newton approximation.
  SparsityTriplets hessian_structure;
  std::function<void(const Eigen::VectorXd& x, double obj_factor, const Eigen::VectorXd& lambda,
                     double* values)>
      hessian_values;

  // Throws std::invalid_argument naming the first inconsistency (sizes, indices, bounds, ...).
  void validate() const;
};

struct IpoptOptions {
  double tolerance = 1e-8;
  int max_iterations = 3000;
  int print_level = 0;
  std::string linear_solver = "mumps";
  // Passed to Ipopt verbatim after the options above (later settings win).
  std::vector<std::pair<std::string, std::string>> string_options;
  std::vector<std::pair<std::string, double>> numeric_options;
  std::vector<std::pair<std::string, int>> integer_options;
};

// Mirrors Ipopt's ApplicationReturnStatus, plus the failures this wrapper detects itself.
enum class IpoptStatus {
  kSolveSucceeded,
  kSolvedToAcceptableLevel,
  kInfeasibleProblemDetected,
  kSearchDirectionBecomesTooSmall,
  kDivergingIterates,
  kUserRequestedStop,
  kFeasiblePointFound,
  kMaximumIterationsExceeded,
  kRestorationFailed,
  kErrorInStepComputation,
  kMaximumCpuTimeExceeded,
  kNotEnoughDegreesOfFreedom,
  kInvalidProblemDefinition,
  kInvalidOption,
  kInvalidNumberDetected,
  kUnrecoverableException,
  kNonIpoptExceptionThrown,
  kInsufficientMemory,
  kInternalError,
  kCallbackFailed,  // a user callback threw; Ipopt was stopped, see IpoptResult::callback_error
  kUnknown,
};

// Ipopt's own wording for a status (as in its "EXIT: ..." line), e.g.
// "Maximum Number of Iterations Exceeded.".
std::string ipoptStatusText(IpoptStatus status);

// If Ipopt stops before producing an iterate (invalid option, callback failure at the start)
// x is x0, objective 0 and the multipliers zero, so no field ever holds NaN.
struct IpoptResult {
  IpoptStatus status = IpoptStatus::kUnknown;
  std::string status_text;
  bool success = false;  // kSolveSucceeded or kSolvedToAcceptableLevel
  Eigen::VectorXd x;
  Eigen::VectorXd constraint_multipliers;   // lambda, size m (Ipopt's sign convention)
  Eigen::VectorXd lower_bound_multipliers;  // z_L, size n
  Eigen::VectorXd upper_bound_multipliers;  // z_U, size n
  Eigen::VectorXd constraint_values;        // g(x), size m
  double objective = 0.0;
  int iterations = 0;
  std::string callback_error;  // first exception message from a user callback, if any
};

// Throws std::invalid_argument for an invalid problem (see NlpProblem::validate) or a bad option
// value; all solver outcomes, including callback exceptions, are reported in the result.
IpoptResult solveWithIpopt(const NlpProblem& problem, const IpoptOptions& options = {});

}  // namespace loong::reference
