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

// +1, -0.7, +1, -0.7, ...: an uneven pattern, so it excites roll, pitch and yaw.
double pattern(int i) {
  return (i % 2 == 0) ? 1.0 : -0.7;
}

// Largest s in (0, 1] for which the differential thrust rates s * thrust_rate_max * pattern,
// held for `time`, change no body rate by more than fraction * its limit (|J^-1 M df| t^2 / 2).
double differential_scale(const airframe::Airframe& af, double time, double fraction) {
  const models::QuadrotorParams& par = af.params;
  Eigen::VectorXd df(par.n_rotors());
  for (int i = 0; i < par.n_rotors(); ++i) df[i] = pattern(i) * af.limits.thrust_rate_max;
  const Eigen::Vector3d jerk = par.inertia.inverse() * (par.torque_map() * df);
  double s = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double dw = std::abs(jerk[a]) * time * time / 2.0;
    if (dw > 0.0) s = std::min(s, fraction * af.limits.body_rate_max[a] / dw);
  }
  return s;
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
  std::vector<FlightState> out;

  const Eigen::Vector3d wmax = af.limits.body_rate_max;
  const double dv = af.limits.progress_accel_max;
  // Held inputs: a collective thrust rate plus a differential part small enough that the body
  // rates change by at most 5 % of their limits over the step (a real manoeuvre, not a flip).
  auto inputs = [&](double df_scale, double dv_scale) {
    const double df = df_scale * af.limits.thrust_rate_max;
    const double diff = differential_scale(af, af.mpcc.dt, 0.05);
    Eigen::VectorXd u(par.nu());
    for (int i = 0; i < nr; ++i) u[i] = df * (0.5 + diff * 0.5 * pattern(i));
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
    set_attitude(
        x, L,
        Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 3.0, Eigen::Vector3d(1, 0.3, 0).normalized())));
    x.segment(L.v, 3) << 4.0, -3.0, 1.0;
    x.segment(L.w, 3) << 0.2 * wmax.x(), -0.2 * wmax.y(), 0.2 * wmax.z();
    set_thrusts(x, par, L, 2.0 * weight, 0.05 * weight / nr);
    out.push_back({"tilt_60deg", x, inputs(-0.1, -0.2)});
  }
  {
    Eigen::VectorXd x = hover_state(af, {1.0, 1.0, 1.0});
    set_attitude(
        x, L,
        Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.1).normalized())));
    x.segment(L.v, 3) << 2.0, 1.0, -0.5;
    x.segment(L.w, 3) << std::min(2.0, wmax.x()), -std::min(2.0, wmax.y()), 0.9 * wmax.z();
    set_thrusts(x, par, L, weight, 0.1 * weight / nr);
    out.push_back({"high_body_rates", x, inputs(0.1, 0.0)});
  }
  {
    // At 90 % of the rate limits RK4's truncation error, growing like (|w| dt)^4, is far above
    // 1e-7 at dt = 0.03 whatever the code: reported (and checked against the exact RK4 map by the
    // scheme check), not gated.
    Eigen::VectorXd x = hover_state(af, {0.0, -1.0, 1.0});
    set_attitude(
        x, L,
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 0.5, 0.2).normalized())));
    x.segment(L.v, 3) << 1.0, 2.0, 0.5;
    x.segment(L.w, 3) << 0.9 * wmax.x(), -0.9 * wmax.y(), 0.9 * wmax.z();
    set_thrusts(x, par, L, weight, 0.1 * weight / nr);
    FlightState s{"rate_limit", x, inputs(0.5, 0.0)};
    s.rk4_gated = false;
    out.push_back(s);
  }
  {
    Eigen::VectorXd x = hover_state(af, {-3.0, 4.0, 1.5});
    set_attitude(
        x, L,
        Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d(-0.5, 0.7, 0.4).normalized())));
    x.segment(L.v, 3) << 8.0, -6.0, 2.5;
    x.segment(L.w, 3) << std::min(1.5, wmax.x()), std::min(1.2, wmax.y()), -0.6 * wmax.z();
    set_thrusts(x, par, L, 1.3 * weight, 0.2 * weight / nr);
    x[L.theta] = 12.0;
    x[L.v_theta] = 9.0;
    out.push_back({"mix", x, inputs(0.2, 0.5)});
  }
  return out;
}

Eigen::MatrixXd varying_inputs(const airframe::Airframe& af, const Eigen::VectorXd& u0, int steps) {
  const models::QuadrotorParams& par = af.params;
  const int nr = par.n_rotors();
  // One period of thrust-rate waves over the horizon: a collective part that swings each rotor's
  // thrust by at most half its hover value (never a negative thrust), and a differential part
  // sized so the body rates move by at most 20 % of their limits (a manoeuvre, not a flip). u0's
  // thrust rates are held on the first stage only.
  const double horizon = steps * af.mpcc.dt;
  const double omega = 2.0 * kPi / horizon;
  const double hover = par.mass * par.gravity / nr;
  const double collective = std::min(0.5 * af.limits.thrust_rate_max, 0.5 * hover * omega);
  const double diff = af.limits.thrust_rate_max * differential_scale(af, horizon / 2.0, 0.2);
  Eigen::MatrixXd u(u0.size(), steps);
  for (int k = 0; k < steps; ++k) {
    const double t = k * af.mpcc.dt;
    for (int i = 0; i < nr; ++i) {
      const double held = k == 0 ? u0[i] : 0.0;
      const double wave =
          collective * std::sin(omega * t) + diff * pattern(i) * std::sin(omega * t + 0.5);
      u(i, k) = std::clamp(held + wave, -af.limits.thrust_rate_max, af.limits.thrust_rate_max);
    }
    const double a = af.limits.progress_accel_max;
    u(nr, k) = std::clamp(u0[nr] + 0.3 * a * std::cos(omega * t), -a, a);
  }
  return u;
}

}  // namespace loong::validation
