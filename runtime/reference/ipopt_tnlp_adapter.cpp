#include "reference/ipopt_tnlp_adapter.hpp"

#include <algorithm>
#include <exception>
#include <utility>

namespace loong::reference {

IpoptTnlpAdapter::IpoptTnlpAdapter(const NlpProblem& problem, IpoptResult& result)
    : problem_(problem), result_(result), x_(problem.n), lambda_(problem.m) {}

template <typename F>
bool IpoptTnlpAdapter::guarded(const char* name, F&& body) {
  // After one failure every further evaluation fails too, so Ipopt stops promptly.
  if (callbackFailed()) return false;
  try {
    std::forward<F>(body)();
    return true;
  } catch (const std::exception& e) {
    result_.callback_error = std::string(name) + " threw: " + e.what();
  } catch (...) {
    result_.callback_error = std::string(name) + " threw a non-standard exception";
  }
  return false;
}

const Eigen::VectorXd& IpoptTnlpAdapter::copyX(const Ipopt::Number* x) {
  x_ = Eigen::Map<const Eigen::VectorXd>(x, problem_.n);
  return x_;
}

bool IpoptTnlpAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = problem_.n;
  m = problem_.m;
  nnz_jac_g = problem_.jacobian_structure.nonZeros();
  nnz_h_lag = problem_.hessian_values ? problem_.hessian_structure.nonZeros() : 0;
  index_style = C_STYLE;
  return true;
}

bool IpoptTnlpAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                       Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  Eigen::Map<Eigen::VectorXd>(x_l, n) = problem_.x_lower;
  Eigen::Map<Eigen::VectorXd>(x_u, n) = problem_.x_upper;
  Eigen::Map<Eigen::VectorXd>(g_l, m) = problem_.g_lower;
  Eigen::Map<Eigen::VectorXd>(g_u, m) = problem_.g_upper;
  return true;
}

bool IpoptTnlpAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                          bool init_z, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                                          bool init_lambda, Ipopt::Number*) {
  // Only a primal start is offered; Ipopt asks for duals only under warm-start options.
  if (init_z || init_lambda) return false;
  if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = problem_.x0;
  return true;
}

bool IpoptTnlpAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                              Ipopt::Number& obj_value) {
  return guarded("objective", [&] { obj_value = problem_.objective(copyX(x)); });
}

bool IpoptTnlpAdapter::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                   Ipopt::Number* grad_f) {
  return guarded("gradient", [&] {
    Eigen::Map<Eigen::VectorXd> grad(grad_f, n);
    grad.setZero();
    problem_.gradient(copyX(x), grad);
  });
}

bool IpoptTnlpAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
                              Ipopt::Number* g) {
  return guarded("constraints", [&] {
    Eigen::Map<Eigen::VectorXd> out(g, m);
    out.setZero();
    if (m > 0) problem_.constraints(copyX(x), out);
  });
}

bool IpoptTnlpAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                  Ipopt::Number* values) {
  if (values == nullptr) {  // structure request
    for (Ipopt::Index k = 0; k < nele_jac; ++k) {
      iRow[k] = problem_.jacobian_structure.rows[k];
      jCol[k] = problem_.jacobian_structure.cols[k];
    }
    return true;
  }
  return guarded("constraint Jacobian", [&] {
    std::fill(values, values + nele_jac, 0.0);
    if (nele_jac > 0) problem_.jacobian_values(copyX(x), values);
  });
}

bool IpoptTnlpAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                              Ipopt::Index m, const Ipopt::Number* lambda, bool,
                              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  if (!problem_.hessian_values) return false;  // quasi-Newton mode never calls this
  if (values == nullptr) {
    for (Ipopt::Index k = 0; k < nele_hess; ++k) {
      iRow[k] = problem_.hessian_structure.rows[k];
      jCol[k] = problem_.hessian_structure.cols[k];
    }
    return true;
  }
  return guarded("Lagrangian Hessian", [&] {
    std::fill(values, values + nele_hess, 0.0);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    problem_.hessian_values(copyX(x), obj_factor, lambda_, values);
  });
}

void IpoptTnlpAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n,
                                         const Ipopt::Number* x, const Ipopt::Number* z_L,
                                         const Ipopt::Number* z_U, Ipopt::Index m,
                                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  result_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
  result_.lower_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  result_.upper_bound_multipliers = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  result_.constraint_values = Eigen::Map<const Eigen::VectorXd>(g, m);
  result_.constraint_multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  result_.objective = obj_value;
  finalized_ = true;
}

bool IpoptTnlpAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                             Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                             Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                             Ipopt::IpoptCalculatedQuantities*) {
  last_iteration_ = iter;
  return !callbackFailed();  // false makes Ipopt stop with User_Requested_Stop
}

}  // namespace loong::reference
