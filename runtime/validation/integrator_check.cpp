#include "validation/integrator_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "airframe/airframe.hpp"

namespace loong::validation {
namespace {

Eigen::VectorXd eval_f(const CFunction& f, int nx, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& u) {
  Eigen::VectorXd xdot(nx);
  const double* in[2] = {x.data(), u.data()};
  double* out[1] = {xdot.data()};
  f(in, out);
  return xdot;
}

Eigen::VectorXd eval_stage_F(const CFunction& stage, int nx, int np, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& u) {
  Eigen::VectorXd next(nx);
  const Eigen::VectorXd p = Eigen::VectorXd::Zero(std::max(np, 1));
  const double* in[3] = {x.data(), u.data(), p.data()};
  double* out[9] = {next.data(), nullptr, nullptr, nullptr, nullptr,
                    nullptr,     nullptr, nullptr, nullptr};
  stage(in, out);
  return next;
}

double rel_max(const Eigen::VectorXd& got, const Eigen::VectorXd& want) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < got.size(); ++i) {
    const double e = std::abs(got[i] - want[i]) / std::max(1.0, std::abs(want[i]));
    m = std::max(m, std::isnan(e) ? INFINITY : e);
  }
  return m;
}

}  // namespace

double BlockErrors::max() const {
  return std::max({p, q, v, w, rest});
}

void BlockErrors::update(const Eigen::VectorXd& e) {
  auto seg = [&](int first, int n) {
    double m = 0.0;
    for (int i = first; i < first + n; ++i)
      m = std::max(m, std::isnan(e[i]) ? INFINITY : std::abs(e[i]));
    return m;
  };
  const int n = static_cast<int>(e.size());
  p = std::max(p, seg(0, 3));
  q = std::max(q, seg(3, 4));
  v = std::max(v, seg(7, 3));
  w = std::max(w, seg(10, 3));
  rest = std::max(rest, seg(13, n - 13));
}

nlohmann::json BlockErrors::to_json() const {
  return {{"p", p}, {"q", q}, {"v", v}, {"w", w}, {"rest", rest}, {"max", max()}};
}

CvodeReference run_cvode(const ContinuousModel& model, const std::vector<FlightState>& states,
                         const std::vector<Eigen::MatrixXd>& inputs, double dt,
                         const reference::CvodeOptions& options) {
  if (states.size() != inputs.size()) throw std::invalid_argument("run_cvode: one input per state");
  const int nx = model.nx;
  const CFunction& f = model.f;
  const CFunction& jac = model.jac_x;
  reference::CvodeIntegrator cvode(
      nx, model.nu,
      [&f, nx](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
               Eigen::Ref<Eigen::VectorXd> xdot) { xdot = eval_f(f, nx, x, u); },
      options);
  cvode.setSparseJacobian(model.jac_x_pattern, [&jac](double, const Eigen::VectorXd& x,
                                                      const Eigen::VectorXd& u, double* values) {
    const double* in[2] = {x.data(), u.data()};
    double* out[1] = {values};
    jac(in, out);
  });
  CvodeReference ref;
  ref.dt = dt;
  ref.steps = inputs.empty() ? 0 : static_cast<int>(inputs.front().cols());
  for (std::size_t s = 0; s < states.size(); ++s) {
    CvodeReference::PerState r;
    r.state = states[s].name;
    r.inputs = inputs[s];
    const reference::IntegrationResult one = cvode.integrate(states[s].x, states[s].u, 0.0, dt);
    std::vector<double> grid(static_cast<std::size_t>(ref.steps + 1));
    for (int k = 0; k <= ref.steps; ++k) grid[static_cast<std::size_t>(k)] = k * dt;
    const reference::TrajectoryResult traj =
        cvode.integrateTrajectory(states[s].x, grid, inputs[s]);
    if (!one.success) {
      r.failure = "CVODE " + one.flag_name + " (one step from " + r.state + "): " + one.message;
    } else if (!traj.success) {
      r.failure = "CVODE " + traj.flag_name + " (horizon from " + r.state + "): " + traj.message;
    } else {
      r.ok = true;
      r.step = one.state;
      r.horizon = traj.states;
    }
    ref.states.push_back(std::move(r));
  }
  return ref;
}

DiscreteComparison compare_discrete(const CFunction& stage, int nx, int np,
                                    const std::vector<FlightState>& states,
                                    const CvodeReference& cvode) {
  DiscreteComparison out;
  out.ok = true;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const CvodeReference::PerState& ref = cvode.states[s];
    Eigen::MatrixXd pred(nx, cvode.steps + 1);
    pred.col(0) = states[s].x;
    for (int k = 0; k < cvode.steps; ++k) {
      pred.col(k + 1) = eval_stage_F(stage, nx, np, pred.col(k), ref.inputs.col(k));
    }
    out.predicted.push_back(pred);
    out.names.push_back(ref.state);
    BlockErrors step, horizon;
    if (ref.ok) {
      step.update(eval_stage_F(stage, nx, np, states[s].x, states[s].u) - ref.step);
      for (int k = 1; k <= cvode.steps; ++k) horizon.update(pred.col(k) - ref.horizon.col(k));
    } else if (out.ok) {
      out.ok = false;
      out.failure = ref.failure;
    }
    out.step.push_back(step);
    out.horizon.push_back(horizon);
  }
  return out;
}

namespace {

bool selected(const FlightState& s, int gated) {
  return gated < 0 || s.rk4_gated == (gated == 1);
}

BlockErrors max_of(const std::vector<BlockErrors>& e, const std::vector<FlightState>& states,
                   int gated) {
  BlockErrors m;
  for (std::size_t i = 0; i < e.size() && i < states.size(); ++i) {
    if (!selected(states[i], gated)) continue;
    m.p = std::max(m.p, e[i].p);
    m.q = std::max(m.q, e[i].q);
    m.v = std::max(m.v, e[i].v);
    m.w = std::max(m.w, e[i].w);
    m.rest = std::max(m.rest, e[i].rest);
  }
  return m;
}

}  // namespace

BlockErrors DiscreteComparison::max_step(const std::vector<FlightState>& states, int gated) const {
  return max_of(step, states, gated);
}

BlockErrors DiscreteComparison::max_horizon(const std::vector<FlightState>& states,
                                            int gated) const {
  return max_of(horizon, states, gated);
}

nlohmann::json DiscreteComparison::per_state(const std::vector<FlightState>& states,
                                             int gated) const {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < states.size(); ++i) {
    if (!selected(states[i], gated)) continue;
    j[names[i]] = {{"step", step[i].to_json()}, {"horizon", horizon[i].to_json()}};
  }
  return j;
}

double scheme_max_err(const CFunction& stage, int np, const ContinuousModel& ref, bool rk4,
                      double dt, int steps, const std::vector<FlightState>& states) {
  const int nx = ref.nx;
  const double h = dt / steps;
  double m = 0.0;
  for (const FlightState& s : states) {
    const Eigen::VectorXd& u = s.u;
    Eigen::VectorXd want = s.x;
    for (int i = 0; i < steps; ++i) {
      const Eigen::VectorXd x = want;
      const Eigen::VectorXd k1 = eval_f(ref.f, nx, x, u);
      if (!rk4) {
        want = x + h * k1;
      } else {
        const Eigen::VectorXd k2 = eval_f(ref.f, nx, x + 0.5 * h * k1, u);
        const Eigen::VectorXd k3 = eval_f(ref.f, nx, x + 0.5 * h * k2, u);
        const Eigen::VectorXd k4 = eval_f(ref.f, nx, x + h * k3, u);
        want = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    }
    m = std::max(m, rel_max(eval_stage_F(stage, nx, np, s.x, u), want));
  }
  return m;
}

double model_max_err(const CFunction& f, const ContinuousModel& ref,
                     const std::vector<FlightState>& states) {
  double m = 0.0;
  for (const FlightState& s : states) {
    m = std::max(m, rel_max(eval_f(f, ref.nx, s.x, s.u), eval_f(ref.f, ref.nx, s.x, s.u)));
  }
  return m;
}

int rk4_sub_steps_for(double err, double tol, int steps) {
  if (!(err > tol) || !(tol > 0.0)) return steps;
  const double need = steps * std::pow(1.5 * err / tol, 0.25);
  return std::clamp(static_cast<int>(std::ceil(need)), steps, airframe::kMaxIntegratorSteps);
}

}  // namespace loong::validation
