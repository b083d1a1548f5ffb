#pragma once
// Ipopt::TNLP view of an NlpProblem. Internal to loong_reference (solveWithIpopt drives it).
// Every callback catches exceptions and turns them into an Ipopt failure plus a stored message,
// because exceptions must not unwind through Ipopt's C++/Fortran internals.

#include <coin/IpTNLP.hpp>

#include <string>

#include "reference/ipopt_nlp.hpp"

namespace loong::reference {

class IpoptTnlpAdapter : public Ipopt::TNLP {
 public:
  IpoptTnlpAdapter(const NlpProblem& problem, IpoptResult& result);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  bool finalized() const { return finalized_; }
  bool callbackFailed() const { return !result_.callback_error.empty(); }
  int lastIteration() const { return last_iteration_; }

 private:
  // Runs a user callback; an exception is recorded and reported to Ipopt as an evaluation failure.
  template <typename F>
  bool guarded(const char* name, F&& body);
  const Eigen::VectorXd& copyX(const Ipopt::Number* x);

  const NlpProblem& problem_;
  IpoptResult& result_;
  Eigen::VectorXd x_;       // x as an Eigen vector for the user callbacks
  Eigen::VectorXd lambda_;  // constraint multipliers for the Hessian callback
  bool finalized_ = false;
  int last_iteration_ = 0;
};

}  // namespace loong::reference
