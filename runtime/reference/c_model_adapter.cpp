#include "reference/c_model_adapter.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace loong::reference {
namespace {

void validate(GeneratedFunction f, const GeneratedModel& model) {
  if (f == nullptr) throw std::invalid_argument("generated model: function pointer is null");
  if (model.nx <= 0 || model.nu < 0 || model.work_size < 0) {
    throw std::invalid_argument("generated model: need nx > 0, nu >= 0, work_size >= 0");
  }
}

// Calls f(x, u, p) -> out, throwing with the return code when the generated code reports failure.
void callGenerated(GeneratedFunction f, const char* what, const Eigen::VectorXd& x,
                   const Eigen::VectorXd& u, const std::vector<double>& parameters,
                   std::vector<double>& work, double* out) {
  const double* in[3] = {x.data(), u.data(), parameters.data()};
  double* outs[1] = {out};
  const int code = f(in, outs, work.empty() ? nullptr : work.data());
  if (code != 0) {
    throw std::runtime_error(std::string("generated ") + what + " returned error code " +
                             std::to_string(code));
  }
}

}  // namespace

OdeRhs makeGeneratedRhs(GeneratedFunction f, const GeneratedModel& model) {
  validate(f, model);
  auto work = std::make_shared<std::vector<double>>(static_cast<size_t>(model.work_size));
  return [f, model, work](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          Eigen::Ref<Eigen::VectorXd> xdot) {
    callGenerated(f, "rhs", x, u, model.parameters, *work, xdot.data());
  };
}

SparseStateJacobian makeGeneratedSparseJacobian(GeneratedFunction f, const GeneratedModel& model) {
  validate(f, model);
  auto work = std::make_shared<std::vector<double>>(static_cast<size_t>(model.work_size));
  return
      [f, model, work](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, double* values) {
        callGenerated(f, "Jacobian", x, u, model.parameters, *work, values);
      };
}

}  // namespace loong::reference
