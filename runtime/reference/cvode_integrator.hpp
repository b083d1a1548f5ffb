#pragma once
// Reference ODE integrator: SUNDIALS CVODE (BDF or Adams) for x' = f(t, x, u) with the input u
// held constant on each interval (zero-order hold). Used to validate generated model code, so it
// favours tight tolerances and honest failure reports over speed.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "reference/sparse_csc.hpp"

namespace loong::reference {

// xdot = f(t, x, u). Throwing signals an evaluation failure (reported, never propagated
// through CVODE).
using OdeRhs = std::function<void(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                  Eigen::Ref<Eigen::VectorXd> xdot)>;
// Dense state Jacobian df/dx (nx x nx, column-major, pre-zeroed).
using DenseStateJacobian = std::function<void(
    double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::Ref<Eigen::MatrixXd> jac)>;
// Values of the sparse state Jacobian in the order of a fixed CSC pattern (nnz entries).
using SparseStateJacobian = std::function<void(double t, const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& u, double* values)>;

enum class MultistepMethod { kBdf, kAdams };

struct CvodeOptions {
  // Adams (orders up to 12) is the default because reference runs of non-stiff flight dynamics
  // need a small *global* error: on an oscillator at rtol 1e-10 BDF (order <= 5) drifts to
  // ~1e-8 where Adams stays below 1e-9. Choose BDF for stiff models (fast motor lag, ...).
  MultistepMethod method = MultistepMethod::kAdams;
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  long max_steps = 100000;     // per output interval (CVodeSetMaxNumSteps)
  double max_step_size = 0.0;  // 0: unlimited
  // A step below min_relative_step * max(1, |t|) at a failure is reported as step-size collapse.
  double min_relative_step = 1e-12;
};

struct CvodeStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
};

// Outcome of one integration. On failure `state` holds the last good state at `time_reached`.
struct IntegrationResult {
  bool success = false;
  int flag = 0;           // CVODE return flag (CV_SUCCESS, CV_TOO_MUCH_WORK, ...)
  std::string flag_name;  // CVodeGetReturnFlagName(flag)
  std::string message;    // human-readable reason, including CVODE's own error text
  bool step_size_collapsed = false;
  double time_reached = 0.0;
  double last_step_size = 0.0;
  Eigen::VectorXd state;
  CvodeStats stats;
};

// States at the grid points of a piecewise-constant input trajectory.
struct TrajectoryResult {
  bool success = false;
  int flag = 0;
  std::string flag_name;
  std::string message;
  bool step_size_collapsed = false;
  int completed_intervals = 0;  // grid intervals integrated successfully
  // nx x (completed_intervals + 1): column k = x(t_k); only states actually reached are stored.
  Eigen::MatrixXd states;
  double time_reached = 0.0;    // where integration stopped (last grid time on success)
  double last_step_size = 0.0;  // CVODE's last step: tiny values mean step-size collapse
  Eigen::VectorXd last_state;   // state at time_reached
  CvodeStats stats;
};

class CvodeIntegrator {
 public:
  // Throws std::invalid_argument for non-positive sizes, an empty rhs or bad tolerances.
  CvodeIntegrator(int nx, int nu, OdeRhs rhs, CvodeOptions options = {});

  // Newton iterations use this analytic Jacobian with SUNDIALS' dense solver.
  void setDenseJacobian(DenseStateJacobian jacobian);
  // Newton iterations use KLU with this fixed pattern (square nx x nx CSC).
  void setSparseJacobian(SparsityCsc pattern, SparseStateJacobian values);
  // Back to a dense solver with CVODE's internal difference-quotient Jacobian (the default).
  void useFiniteDifferenceJacobian();

  const CvodeOptions& options() const { return options_; }
  int stateSize() const { return nx_; }
  int inputSize() const { return nu_; }

  // x(t1) from x(t0) = x0 with u constant. Requires t1 > t0 and finite inputs, else throws
  // std::invalid_argument; integration failures are reported in the result.
  IntegrationResult integrate(const Eigen::VectorXd& x0, const Eigen::VectorXd& u, double t0,
                              double t1) const;

  // grid: strictly increasing times t_0..t_K; inputs: nu x K, column k held on [t_k, t_k+1).
  TrajectoryResult integrateTrajectory(const Eigen::VectorXd& x0, const std::vector<double>& grid,
                                       const Eigen::MatrixXd& inputs) const;

 private:
  enum class JacobianKind { kFiniteDifference, kDense, kSparse };

  int nx_;
  int nu_;
  OdeRhs rhs_;
  CvodeOptions options_;
  JacobianKind jacobian_kind_ = JacobianKind::kFiniteDifference;
  DenseStateJacobian dense_jacobian_;
  SparsityCsc sparse_pattern_;
  SparseStateJacobian sparse_jacobian_;
};

}  // namespace loong::reference
