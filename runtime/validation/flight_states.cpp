#include "validation/flight_states.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "models/quadrotor.hpp"

namespace loong::validation {
namespace {

constexpr double kPi = 3.14159265358979323846;

void set_attitude(Eigen::VectorXd& x, const models::StateLayout& L, const Eigen::Quaterniond& q) {
  x.segment(L.q, 4) << q.w(), q.x(), q.y(), q.z();
}

// Per-rotor thrust giving collective `total`, spread by +-spread around the mean and clamped to
// each rotor's limits.
void set_thrusts(Eigen::VectorXd& x, const models::QuadrotorParams& par,
                 const models::StateLayout& L, double total, double spread) {
  const int nr = par.n_rotors();
  for (int i = 0; i < nr; ++i) {
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;
    const double f = total / nr + sign * spread * (1.0 + 0.25 * i);
    x[L.f + i] = std::clamp(f, par.rotors[i].thrust_min, par.rotors[i].thrust_max);
  }
}

}  // namespace

Eigen::VectorXd hover_state(const airframe::Airframe& af, const Eigen::Vector3d& position) {
  const models::QuadrotorParams& par = af.params;
  const models::StateLayout L(par.n_rotors());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(par.nx());
  x.segment(L.p, 3) = position;
  x[L.q] = 1.0;
  set_thrusts(x, par, L, par.mass * par.gravity, 0.0);
  return x;
}

std::vector<FlightState> flight_states(const airframe::Airframe& af) {
  const models::QuadrotorParams& par = af.params;
  const models::StateLayout L(par.n_rotors());
  const int nr = par.n_rotors();
  const double weight = par.mass * par.gravity;
  const Eigen::Vector3d wmax = af.limits.body_rate_max;
  const double df = af.limits.thrust_rate_max;
  const double dv = af.limits.progress_accel_max;
  std::vector<FlightState> out;

  auto inputs = [&](double df_scale, double dv_scale) {
    Eigen::VectorXd u(par.nu());
    for (int i = 0; i < nr; ++i) u[i] = df_scale * df * ((i % 2 == 0) ? 1.0 : -0.7);
    u[nr] = dv_scale * dv;
    return u;
  };

  {
    FlightState s{"hover", hover_state(af, {0.0, 0.0, 1.0}), Eigen::VectorXd::Zero(par.nu())};
    out.push_back(s);
  }
  {
    // 20 m/s forward, nose down so the thrust tilts against drag.
    Eigen::VectorXd x = hover_state(af, {5.0, -1.0, 2.0});
    const double pitch = std::atan2(par.drag.x() * 20.0, par.gravity);
    set_attitude(x, L, Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())));
    x.segment(L.v, 3) << 20.0, 0.0, 0.0;
    set_thrusts(x, par, L, weight / std::cos(pitch), 0.0);
    x[L.theta] = 3.0;
    x[L.v_theta] = 20.0;
    out.push_back({"forward_20mps", x, inputs(0.1, 0.2)});
  }
  {
    Eigen::VectorXd x = hover_state(af, {0.0, 2.0, 3.0});
    set_attitude(x, L,
                 Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 3.0, Eigen::Vector3d(1, 0.3, 0)
                                                                    .normalized())));
    x.segment(L.v, 3) << 4.0, -3.0, 1.0;
    x.segment(L.w, 3) << 0.2 * wmax.x(), -0.2 * wmax.y(), 0.2 * wmax.z();
    set_thrusts(x, par, L, 2.0 * weight, 0.05 * weight / nr);
    out.push_back({"tilt_60deg", x, inputs(-0.3, -0.2)});
  }
  {
    Eigen::VectorXd x = hover_state(af, {1.0, 1.0, 1.0});
    set_attitude(x, L,
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.1)
                                                               .normalized())));
    x.segment(L.v, 3) << 2.0, 1.0, -0.5;
    x.segment(L.w, 3) << 0.9 * wmax.x(), -0.9 * wmax.y(), 0.9 * wmax.z();
    set_thrusts(x, par, L, weight, 0.1 * weight / nr);
    out.push_back({"high_body_rates", x, inputs(0.5, 0.0)});
  }
  {
    Eigen::VectorXd x = hover_state(af, {-3.0, 4.0, 1.5});
    set_attitude(x, L,
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d(-0.5, 0.7, 0.4)
                                                               .normalized())));
    x.segment(L.v, 3) << 8.0, -6.0, 2.5;
    x.segment(L.w, 3) << 0.5 * wmax.x(), 0.4 * wmax.y(), -0.6 * wmax.z();
    set_thrusts(x, par, L, 1.3 * weight, 0.2 * weight / nr);
    x[L.theta] = 12.0;
    x[L.v_theta] = 9.0;
    out.push_back({"mix", x, inputs(0.8, 0.5)});
  }
  return out;
}

Eigen::MatrixXd varying_inputs(const airframe::Airframe& af, const Eigen::VectorXd& u0,
                               int steps) {
  const int nr = af.params.n_rotors();
  Eigen::MatrixXd u(u0.size(), steps);
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < nr; ++i) {
      const double wave = 0.4 * af.limits.thrust_rate_max * std::sin(0.7 * k + 1.3 * i);
      u(i, k) = std::clamp(u0[i] + wave, -af.limits.thrust_rate_max, af.limits.thrust_rate_max);
    }
    const double a = af.limits.progress_accel_max;
    u(nr, k) = std::clamp(u0[nr] + 0.3 * a * std::cos(0.5 * k), -a, a);
  }
  return u;
}

}  // namespace loong::validation
