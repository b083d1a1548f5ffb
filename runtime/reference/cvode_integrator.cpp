#include "reference/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "reference/cvode_status.hpp"

namespace loong::reference {
namespace {

// RAII for every SUNDIALS object, so early returns and exceptions never leak.
struct ContextDeleter {
  void operator()(std::remove_pointer_t<SUNContext>* ctx) const {
    SUNContext c = ctx;
    SUNContext_Free(&c);
  }
};
struct VectorDeleter {
  void operator()(std::remove_pointer_t<N_Vector>* v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(std::remove_pointer_t<SUNMatrix>* m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(std::remove_pointer_t<SUNLinearSolver>* ls) const { SUNLinSolFree(ls); }
};
struct CvodeMemDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

// Thrown only inside this file when a SUNDIALS set-up call fails; turned into a result.
struct SetupFailure {
  int flag;
  std::string what;
};

// Everything the C callbacks need; also collects the error text for the result.
struct CallbackData {
  int nx = 0;
  const OdeRhs* rhs = nullptr;
  const DenseStateJacobian* dense_jacobian = nullptr;
  const SparsityCsc* sparse_pattern = nullptr;
  const SparseStateJacobian* sparse_jacobian = nullptr;
  Eigen::VectorXd x;  // copy of CVODE's state so callbacks see a plain Eigen vector
  Eigen::VectorXd u;
  std::string callback_error;   // first user-callback problem (exception or non-finite output)
  std::string cvode_error;      // last error text CVODE reported through its handler
  int small_step_warnings = 0;  // CVODE's "t + h = t" warnings: the step has collapsed
};

void noteCallbackError(CallbackData& data, const std::string& text) {
  if (data.callback_error.empty()) data.callback_error = text;
}

std::string timeText(double t) {
  std::ostringstream out;
  out.precision(17);
  out << t;
  return out.str();
}

// Return codes follow CVODE: > 0 recoverable (CVODE retries with a smaller step, which rescues
// rhs functions that go non-finite only when probed too far ahead), < 0 unrecoverable.
int rhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto& data = *static_cast<CallbackData*>(user);
  try {
    data.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), data.nx);
    Eigen::Map<Eigen::VectorXd> out(N_VGetArrayPointer(ydot), data.nx);
    out.setZero();
    (*data.rhs)(t, data.x, data.u, out);
    if (!out.allFinite()) {
      noteCallbackError(data, "rhs returned a non-finite value at t = " + timeText(t));
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    noteCallbackError(data, "rhs threw at t = " + timeText(t) + ": " + e.what());
  } catch (...) {
    noteCallbackError(data, "rhs threw a non-standard exception at t = " + timeText(t));
  }
  return -1;
}

int denseJacobianCallback(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user,
                          N_Vector, N_Vector, N_Vector) {
  auto& data = *static_cast<CallbackData*>(user);
  try {
    data.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), data.nx);
    Eigen::Map<Eigen::MatrixXd> out(SUNDenseMatrix_Data(jac), data.nx, data.nx);
    out.setZero();
    (*data.dense_jacobian)(t, data.x, data.u, out);
    if (!out.allFinite()) {
      noteCallbackError(data, "dense Jacobian returned a non-finite value at t = " + timeText(t));
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    noteCallbackError(data, "dense Jacobian threw at t = " + timeText(t) + ": " + e.what());
  } catch (...) {
    noteCallbackError(data, "dense Jacobian threw a non-standard exception");
  }
  return -1;
}

int sparseJacobianCallback(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user,
                           N_Vector, N_Vector, N_Vector) {
  auto& data = *static_cast<CallbackData*>(user);
  try {
    const SparsityCsc& pattern = *data.sparse_pattern;
    const int nnz = pattern.nonZeros();
    // CVODE adds the identity into this matrix in place and may have grown or rewritten its
    // pattern since the last call, so the pattern is written afresh every time.
    if (SUNSparseMatrix_NNZ(jac) < nnz && SUNSparseMatrix_Reallocate(jac, nnz) != 0) {
      noteCallbackError(data, "could not grow the sparse Jacobian storage");
      return -1;
    }
    sunindextype* col_ptr = SUNSparseMatrix_IndexPointers(jac);
    sunindextype* row_idx = SUNSparseMatrix_IndexValues(jac);
    double* values = SUNSparseMatrix_Data(jac);
    for (int j = 0; j <= pattern.cols; ++j) col_ptr[j] = pattern.col_ptr[j];
    for (int k = 0; k < nnz; ++k) {
      row_idx[k] = pattern.row_idx[k];
      values[k] = 0.0;
    }
    data.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), data.nx);
    (*data.sparse_jacobian)(t, data.x, data.u, values);
    if (!std::all_of(values, values + nnz, [](double v) { return std::isfinite(v); })) {
      noteCallbackError(data, "sparse Jacobian returned a non-finite value at t = " + timeText(t));
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    noteCallbackError(data, "sparse Jacobian threw at t = " + timeText(t) + ": " + e.what());
  } catch (...) {
    noteCallbackError(data, "sparse Jacobian threw a non-standard exception");
  }
  return -1;
}

// Keeps CVODE's messages for the result instead of letting it print to stderr.
void errorHandler(int error_code, const char* /*module*/, const char* function, char* msg,
                  void* user) {
  auto& data = *static_cast<CallbackData*>(user);
  const std::string text = msg != nullptr ? msg : "";
  if (error_code == CV_WARNING) {
    if (text.find("t + h = t") != std::string::npos) ++data.small_step_warnings;
    return;
  }
  data.cvode_error = std::string(function != nullptr ? function : "CVODE") + ": " + text;
}

void check(int flag, const char* call) {
  if (flag != CV_SUCCESS) throw SetupFailure{flag, call};
}

// One CVODE solver instance; members are declared so that destruction runs mem -> context.
struct CvodeSession {
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> state;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> linear_solver;
  std::unique_ptr<void, CvodeMemDeleter> mem;
};

void accumulateStats(void* mem, CvodeStats& stats) {
  long steps = 0, rhs = 0, jac = 0;
  CVodeGetNumSteps(mem, &steps);
  CVodeGetNumRhsEvals(mem, &rhs);
  CVodeGetNumJacEvals(mem, &jac);
  stats.steps += steps;
  stats.rhs_evaluations += rhs;
  stats.jacobian_evaluations += jac;
}

void requireFinite(const Eigen::MatrixXd& m, const std::string& what) {
  if (!m.allFinite()) throw std::invalid_argument("CvodeIntegrator: " + what + " is not finite");
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(int nx, int nu, OdeRhs rhs, CvodeOptions options)
    : nx_(nx), nu_(nu), rhs_(std::move(rhs)), options_(options) {
  if (nx_ <= 0) throw std::invalid_argument("CvodeIntegrator: state size must be positive");
  if (nu_ < 0) throw std::invalid_argument("CvodeIntegrator: input size must be >= 0");
  if (!rhs_) throw std::invalid_argument("CvodeIntegrator: rhs function is empty");
  if (!(options_.relative_tolerance > 0.0) || !(options_.absolute_tolerance > 0.0)) {
    throw std::invalid_argument("CvodeIntegrator: tolerances must be positive and finite");
  }
  if (!std::isfinite(options_.relative_tolerance) || !std::isfinite(options_.absolute_tolerance)) {
    throw std::invalid_argument("CvodeIntegrator: tolerances must be positive and finite");
  }
  if (options_.max_steps <= 0)
    throw std::invalid_argument("CvodeIntegrator: max_steps must be > 0");
  if (!(options_.max_step_size >= 0.0)) {
    throw std::invalid_argument("CvodeIntegrator: max_step_size must be >= 0 (0 = unlimited)");
  }
}

void CvodeIntegrator::setDenseJacobian(DenseStateJacobian jacobian) {
  if (!jacobian) throw std::invalid_argument("CvodeIntegrator: dense Jacobian function is empty");
  dense_jacobian_ = std::move(jacobian);
  jacobian_kind_ = JacobianKind::kDense;
}

void CvodeIntegrator::setSparseJacobian(SparsityCsc pattern, SparseStateJacobian values) {
  if (!values) throw std::invalid_argument("CvodeIntegrator: sparse Jacobian function is empty");
  pattern.validate("CvodeIntegrator sparse Jacobian pattern");
  if (pattern.rows != nx_ || pattern.cols != nx_) {
    throw std::invalid_argument(
        "CvodeIntegrator: sparse Jacobian pattern is " + std::to_string(pattern.rows) + " x " +
        std::to_string(pattern.cols) + ", state size is " + std::to_string(nx_));
  }
  sparse_pattern_ = std::move(pattern);
  sparse_jacobian_ = std::move(values);
  jacobian_kind_ = JacobianKind::kSparse;
}

void CvodeIntegrator::useFiniteDifferenceJacobian() {
  jacobian_kind_ = JacobianKind::kFiniteDifference;
}

IntegrationResult CvodeIntegrator::integrate(const Eigen::VectorXd& x0, const Eigen::VectorXd& u,
                                             double t0, double t1) const {
  if (u.size() != nu_) {
    throw std::invalid_argument("CvodeIntegrator: input has size " + std::to_string(u.size()) +
                                ", expected " + std::to_string(nu_));
  }
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0)) {
    throw std::invalid_argument("CvodeIntegrator: need finite t0 < t1, got t0 = " + timeText(t0) +
                                ", t1 = " + timeText(t1));
  }
  const TrajectoryResult traj = integrateTrajectory(x0, {t0, t1}, u);
  IntegrationResult result;
  result.success = traj.success;
  result.flag = traj.flag;
  result.flag_name = traj.flag_name;
  result.message = traj.message;
  result.step_size_collapsed = traj.step_size_collapsed;
  result.stats = traj.stats;
  result.time_reached = traj.time_reached;
  result.last_step_size = traj.last_step_size;
  result.state = traj.last_state;
  return result;
}

TrajectoryResult CvodeIntegrator::integrateTrajectory(const Eigen::VectorXd& x0,
                                                      const std::vector<double>& grid,
                                                      const Eigen::MatrixXd& inputs) const {
  if (x0.size() != nx_) {
    throw std::invalid_argument("CvodeIntegrator: initial state has size " +
                                std::to_string(x0.size()) + ", expected " + std::to_string(nx_));
  }
  requireFinite(x0, "initial state");
  if (grid.size() < 2) throw std::invalid_argument("CvodeIntegrator: time grid needs >= 2 points");
  for (size_t k = 0; k < grid.size(); ++k) {
    if (!std::isfinite(grid[k])) {
      throw std::invalid_argument("CvodeIntegrator: grid time " + std::to_string(k) +
                                  " is not finite");
    }
    if (k > 0 && !(grid[k] > grid[k - 1])) {
      throw std::invalid_argument("CvodeIntegrator: time grid not strictly increasing at index " +
                                  std::to_string(k));
    }
  }
  const auto intervals = static_cast<Eigen::Index>(grid.size() - 1);
  if (inputs.rows() != nu_ || inputs.cols() != intervals) {
    throw std::invalid_argument("CvodeIntegrator: inputs are " + std::to_string(inputs.rows()) +
                                " x " + std::to_string(inputs.cols()) + ", expected " +
                                std::to_string(nu_) + " x " + std::to_string(intervals) +
                                " (one column per grid interval)");
  }
  requireFinite(inputs, "input trajectory");

  TrajectoryResult result;
  result.states.resize(nx_, grid.size());
  result.states.col(0) = x0;
  result.time_reached = grid.front();
  result.last_state = x0;

  CallbackData data;
  data.nx = nx_;
  data.rhs = &rhs_;
  data.dense_jacobian = &dense_jacobian_;
  data.sparse_pattern = &sparse_pattern_;
  data.sparse_jacobian = &sparse_jacobian_;
  data.u = inputs.col(0);

  CvodeSession s;
  int flag = CV_SUCCESS;
  try {
    SUNContext ctx = nullptr;
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    s.context.reset(ctx);
    s.state.reset(N_VNew_Serial(nx_, ctx));
    if (!s.state) throw SetupFailure{CV_MEM_FAIL, "N_VNew_Serial"};
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.state.get()), nx_) = x0;

    s.mem.reset(CVodeCreate(options_.method == MultistepMethod::kBdf ? CV_BDF : CV_ADAMS, ctx));
    if (!s.mem) throw SetupFailure{CV_MEM_FAIL, "CVodeCreate"};
    void* mem = s.mem.get();
    check(CVodeSetErrHandlerFn(mem, errorHandler, &data), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, rhsCallback, grid.front(), s.state.get()), "CVodeInit");
    check(CVodeSStolerances(mem, options_.relative_tolerance, options_.absolute_tolerance),
          "CVodeSStolerances");
    check(CVodeSetUserData(mem, &data), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(mem, options_.max_steps), "CVodeSetMaxNumSteps");
    if (options_.max_step_size > 0.0) {
      check(CVodeSetMaxStep(mem, options_.max_step_size), "CVodeSetMaxStep");
    }

    if (jacobian_kind_ == JacobianKind::kSparse) {
      // Room for the diagonal CVODE adds when it forms I - gamma J.
      s.matrix.reset(SUNSparseMatrix(nx_, nx_, sparse_pattern_.nonZeros() + nx_, CSC_MAT, ctx));
      if (!s.matrix) throw SetupFailure{CV_MEM_FAIL, "SUNSparseMatrix"};
      s.linear_solver.reset(SUNLinSol_KLU(s.state.get(), s.matrix.get(), ctx));
      if (!s.linear_solver) throw SetupFailure{CV_MEM_FAIL, "SUNLinSol_KLU"};
    } else {
      s.matrix.reset(SUNDenseMatrix(nx_, nx_, ctx));
      if (!s.matrix) throw SetupFailure{CV_MEM_FAIL, "SUNDenseMatrix"};
      s.linear_solver.reset(SUNLinSol_Dense(s.state.get(), s.matrix.get(), ctx));
      if (!s.linear_solver) throw SetupFailure{CV_MEM_FAIL, "SUNLinSol_Dense"};
    }
    check(CVodeSetLinearSolver(mem, s.linear_solver.get(), s.matrix.get()), "CVodeSetLinearSolver");
    if (jacobian_kind_ == JacobianKind::kDense) {
      check(CVodeSetJacFn(mem, denseJacobianCallback), "CVodeSetJacFn");
    } else if (jacobian_kind_ == JacobianKind::kSparse) {
      check(CVodeSetJacFn(mem, sparseJacobianCallback), "CVodeSetJacFn");
    }

    for (Eigen::Index k = 0; k < intervals; ++k) {
      data.u = inputs.col(k);
      // The input jumps at every grid point: restart the multistep history there rather than
      // let CVODE step across a discontinuity.
      if (k > 0) check(CVodeReInit(mem, grid[k], s.state.get()), "CVodeReInit");
      check(CVodeSetStopTime(mem, grid[k + 1]), "CVodeSetStopTime");
      double t_reached = grid[k];
      flag = CVode(mem, grid[k + 1], s.state.get(), &t_reached, CV_NORMAL);
      accumulateStats(mem, result.stats);
      CVodeGetLastStep(mem, &result.last_step_size);
      const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(s.state.get()), nx_);
      if (flag < 0 || !x.allFinite()) {
        result.time_reached = t_reached;
        if (x.allFinite()) result.last_state = x;
        break;
      }
      result.states.col(k + 1) = x;
      result.last_state = x;
      result.time_reached = grid[k + 1];
      result.completed_intervals = static_cast<int>(k + 1);
    }
  } catch (const SetupFailure& failure) {
    result.flag = failure.flag;
    result.flag_name = cvodeFlagName(failure.flag);
    result.message = "CVODE set-up call " + failure.what + " failed with " + result.flag_name +
                     (data.cvode_error.empty() ? "" : ": " + data.cvode_error);
    result.states.conservativeResize(Eigen::NoChange, 1);
    return result;
  }

  result.flag = flag;
  result.flag_name = cvodeFlagName(flag);
  result.success = result.completed_intervals == intervals;
  result.states.conservativeResize(Eigen::NoChange, result.completed_intervals + 1);
  if (result.success) return result;

  const double step_floor =
      options_.min_relative_step * std::max(1.0, std::abs(result.time_reached));
  result.step_size_collapsed =
      data.small_step_warnings > 0 || std::abs(result.last_step_size) < step_floor;
  std::ostringstream msg;
  msg.precision(17);
  if (flag >= 0) {
    msg << "state became non-finite at t = " << result.time_reached;
  } else {
    msg << "CVODE failed at t = " << result.time_reached << " with " << result.flag_name;
    if (!data.cvode_error.empty()) msg << " (" << data.cvode_error << ")";
  }
  if (!data.callback_error.empty()) msg << "; " << data.callback_error;
  if (result.step_size_collapsed) {
    msg << "; step size collapsed (last step " << result.last_step_size << ")";
  }
  result.message = msg.str();
  return result;
}

}  // namespace loong::reference
