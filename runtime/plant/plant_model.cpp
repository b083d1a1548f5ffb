#include "plant/plant_model.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::plant {
namespace {

constexpr int kVelocity = 7;  // StateLayout::v
constexpr int kThrust = 13;   // StateLayout::f

struct Scratch {
  Eigen::VectorXd x_air;
  Eigen::VectorXd u_model;
  std::vector<double> work;
  std::vector<double> jac_values;
};

// The generated model's (x, u) for the plant's state and input: air-relative velocity, the
// motor-lag df, and no progress acceleration.
void modelArguments(const Eigen::VectorXd& x, const Eigen::VectorXd& u, int n_rotors, double tau,
                    Scratch& s) {
  s.x_air = x;
  s.x_air.segment<3>(kVelocity) -= u.segment<3>(n_rotors);
  s.u_model.setZero();
  if (tau > 0.0) {
    s.u_model.head(n_rotors) = (u.head(n_rotors) - x.segment(kThrust, n_rotors)) / tau;
  }
}

void call(reference::GeneratedFunction f, const char* what, Scratch& s, double* out) {
  const double* in[2] = {s.x_air.data(), s.u_model.data()};
  double* outs[1] = {out};
  const int code = f(in, outs, s.work.empty() ? nullptr : s.work.data());
  if (code != 0) {
    throw std::runtime_error(std::string("plant: generated ") + what + " returned error code " +
                             std::to_string(code));
  }
}

}  // namespace

PlantModel::PlantModel(GeneratedModelFunctions functions, int n_rotors, double motor_time_constant)
    : functions_(functions), n_rotors_(n_rotors), motor_time_constant_(motor_time_constant) {
  if (functions_.f == nullptr || functions_.jac_x == nullptr ||
      functions_.jac_x_sparsity == nullptr) {
    throw std::invalid_argument("plant model: generated f, jac_x and its sparsity are required");
  }
  if (n_rotors_ <= 0 || functions_.nx != 15 + n_rotors_ || functions_.nu != n_rotors_ + 1) {
    throw std::invalid_argument(
        "plant model: generated model has nx = " + std::to_string(functions_.nx) +
        ", nu = " + std::to_string(functions_.nu) + ", expected " + std::to_string(15 + n_rotors_) +
        " and " + std::to_string(n_rotors_ + 1) + " for " + std::to_string(n_rotors_) + " rotors");
  }
  const int* sp = functions_.jac_x_sparsity(0);
  if (sp == nullptr || sp[0] != functions_.nx || sp[1] != functions_.nx) {
    throw std::invalid_argument("plant model: jac_x sparsity is not nx x nx");
  }
  if (!(motor_time_constant_ >= 0.0)) {
    throw std::invalid_argument("plant model: motor time constant must be >= 0");
  }
}

reference::OdeRhs PlantModel::rhs() const {
  auto s = std::make_shared<Scratch>();
  s->x_air.resize(functions_.nx);
  s->u_model.resize(functions_.nu);
  s->work.resize(static_cast<size_t>(functions_.work_size));
  return [fn = functions_, n = n_rotors_, tau = motor_time_constant_, s](
             double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
             Eigen::Ref<Eigen::VectorXd> xdot) {
    modelArguments(x, u, n, tau, *s);
    call(fn.f, "rhs", *s, xdot.data());
    xdot.head<3>() += u.segment<3>(n);  // p' = v = (v - v_wind) + v_wind
  };
}

reference::DenseStateJacobian PlantModel::jacobian() const {
  auto s = std::make_shared<Scratch>();
  s->x_air.resize(functions_.nx);
  s->u_model.resize(functions_.nu);
  s->work.resize(static_cast<size_t>(functions_.work_size));
  const int* sp = functions_.jac_x_sparsity(0);
  const int nx = functions_.nx;
  s->jac_values.resize(static_cast<size_t>(sp[2 + nx]));
  return [fn = functions_, n = n_rotors_, tau = motor_time_constant_, s, sp, nx](
             double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
             Eigen::Ref<Eigen::MatrixXd> jac) {
    modelArguments(x, u, n, tau, *s);
    call(fn.jac_x, "Jacobian", *s, s->jac_values.data());
    const int* colptr = sp + 2;
    const int* rowind = sp + 3 + nx;
    for (int c = 0; c < nx; ++c) {
      for (int k = colptr[c]; k < colptr[c + 1]; ++k) {
        jac(rowind[k], c) = s->jac_values[static_cast<size_t>(k)];
      }
    }
    // d(df)/df = -1/tau_m enters through f' = df (the generated B is identity on those rows).
    if (tau > 0.0) {
      for (int i = 0; i < n; ++i) jac(kThrust + i, kThrust + i) -= 1.0 / tau;
    }
  };
}

}  // namespace loong::plant
