#include "solver/circle_scenario.hpp"

#include <time.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace loong::solver {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void circle_point(double radius, double height, double theta, double* p, double* t) {
  const double a = theta / radius;
  p[0] = radius * std::cos(a);
  p[1] = radius * std::sin(a);
  p[2] = height;
  t[0] = -std::sin(a);
  t[1] = std::cos(a);
  t[2] = 0.0;
}

namespace {

// Explicit Euler or RK4 of the continuous model, matching the solver's discretisation is the
// caller's business; the solver plans with F, and the "plant" here is F itself when the
// airframe uses Euler (the default). For RK4 airframes the plant is RK4 as well.
// Scratch of plant_step, sized once per run (the loop itself does not allocate).
struct PlantScratch {
  explicit PlantScratch(const loong_solver_interface& I)
      : work(std::max(1, I.model_work_size)), k1(I.nx), k2(I.nx), k3(I.nx), k4(I.nx), tmp(I.nx) {}
  std::vector<double> work, k1, k2, k3, k4, tmp;
};

void plant_step(const loong_solver_interface& I, const double* x, const double* u, double* xn,
                PlantScratch& sc, bool rk4) {
  const int nx = I.nx;
  auto f = [&](const double* xs, double* out) {
    const double* in[2] = {xs, u};
    double* o[1] = {out};
    I.model_f(in, o, sc.work.data());
  };
  std::vector<double>&k1 = sc.k1, &k2 = sc.k2, &k3 = sc.k3, &k4 = sc.k4, &tmp = sc.tmp;
  f(x, k1.data());
  if (!rk4) {
    for (int i = 0; i < nx; ++i) xn[i] = x[i] + I.dt * k1[i];
    return;
  }
  for (int i = 0; i < nx; ++i) tmp[i] = x[i] + 0.5 * I.dt * k1[i];
  f(tmp.data(), k2.data());
  for (int i = 0; i < nx; ++i) tmp[i] = x[i] + 0.5 * I.dt * k2[i];
  f(tmp.data(), k3.data());
  for (int i = 0; i < nx; ++i) tmp[i] = x[i] + I.dt * k3[i];
  f(tmp.data(), k4.data());
  for (int i = 0; i < nx; ++i) xn[i] = x[i] + I.dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

}  // namespace

CircleRunLog run_circle(MpccSolver& s, const CircleScenario& sc, const std::vector<double>& x_lo,
                        const std::vector<double>& x_hi, const std::vector<double>& u_lo,
                        const std::vector<double>& u_hi) {
  const loong_solver_interface& I = s.iface();
  const int nx = I.nx, N = I.n, rows = sc.corridor_rows < 0 ? I.ng : sc.corridor_rows;
  CircleRunLog log;
  PlantScratch scratch(I);
  // Start from the solver's hover state (init), keeping the caller's options.
  const lrti_options options = s.options();
  s.init();
  s.options() = options;
  std::vector<double> x(s.x(0).begin(), s.x(0).end()), xn(nx), p(I.np);
  double pd[3], t[3];
  circle_point(sc.radius, sc.height, 0.0, pd, t);
  for (int i = 0; i < 3; ++i) x[I.idx_p + i] = pd[i];
  s.reset(x);
  I.set_clock(s.raw(), &thread_cpu_seconds);
  // The corridor of one stage: a tube around the path point, `rows` planes whose normals are
  // spread over the circle perpendicular to the tangent (and two caps along it).
  Eigen::MatrixXd D(rows, 3);
  Eigen::VectorXd d(rows);
  auto corridor_at = [&](const double* c, const double* tan) {
    const Eigen::Vector3d tv(tan[0], tan[1], tan[2]);
    const Eigen::Vector3d up(0, 0, 1);
    const Eigen::Vector3d side = up.cross(tv).normalized();
    const int ring = std::max(0, rows - 2);
    for (int r = 0; r < rows; ++r) {
      Eigen::Vector3d n;
      double w = sc.tube_half_width;
      if (r < ring) {
        const double a = 2.0 * M_PI * r / ring;
        n = std::cos(a) * side + std::sin(a) * up;
      } else {
        n = (r == ring ? 1.0 : -1.0) * tv;
        w = 3.0;  // caps well outside one stage's motion
      }
      D.row(r) = n.transpose();
      d[r] = n.dot(Eigen::Vector3d(c[0], c[1], c[2])) + w;
    }
  };
  const bool rk4 = false;
  for (int step = 0; step < sc.steps; ++step) {
    if (step > 0) s.shift();
    for (int k = 0; k <= N; ++k) {
      const double th = s.x(k)[I.idx_theta];
      circle_point(sc.radius, sc.height, th, pd, t);
      p[I.par_theta_hat] = th;
      for (int i = 0; i < 3; ++i) {
        p[I.par_path_point + i] = pd[i];
        p[I.par_tangent + i] = t[i];
      }
      s.set_params(k, p);
      if (k >= I.g_first && k <= I.corridor_last && rows > 0) {
        corridor_at(pd, t);
        s.set_corridor(k, D, d);
      }
    }
    const double t0 = thread_cpu_seconds();
    s.preparation();
    s.set_x0(x);
    const SolverStatus st = s.feedback();
    const double t1 = thread_cpu_seconds();
    const auto& stats = s.stats();
    log.prep_ms.push_back(1e3 * stats.prep_time);
    log.feedback_ms.push_back(1e3 * stats.feedback_time);
    log.rti_ms.push_back(1e3 * (t1 - t0));
    log.qp_iterations.push_back(stats.qp_iter);
    log.status.push_back(static_cast<int>(st));
    log.max_slack = std::max(log.max_slack, stats.max_slack);
    if (st == SolverStatus::kNanInput || st == SolverStatus::kQpFailed) ++log.failures;
    // Apply u_0 on the plant, measure where the plane of stage 1's corridor puts the result.
    const auto u0 = s.u(0);
    for (int i = 0; i < I.nu; ++i) {
      log.max_bound_violation =
          std::max({log.max_bound_violation, u_lo[i] - u0[i], u0[i] - u_hi[i]});
    }
    plant_step(I, x.data(), u0.data(), xn.data(), scratch, rk4);
    x = xn;
    for (int i = 0; i < nx; ++i) {
      log.max_bound_violation = std::max({log.max_bound_violation, x_lo[i] - x[i], x[i] - x_hi[i]});
    }
    if (rows > 0) {
      // The flown position against the corridor of stage 1 of this cycle (the plan's x_1).
      const double th1 = s.x(1)[I.idx_theta];
      circle_point(sc.radius, sc.height, th1, pd, t);
      corridor_at(pd, t);
      const Eigen::Vector3d pos(x[I.idx_p], x[I.idx_p + 1], x[I.idx_p + 2]);
      log.max_corridor_violation = std::max(log.max_corridor_violation, (D * pos - d).maxCoeff());
    }
    const double px = x[I.idx_p], py = x[I.idx_p + 1], pz = x[I.idx_p + 2];
    const double rr = std::hypot(px, py);
    log.contour_error.push_back(std::hypot(rr - sc.radius, pz - sc.height));
    // Arc length of the closest circle point, unwrapped near the progress variable.
    const double th = x[I.idx_theta];
    double arc = sc.radius * std::atan2(py, px);
    const double period = 2.0 * M_PI * sc.radius;
    arc += period * std::round((th - arc) / period);
    log.lag_error.push_back(std::abs(th - arc));
    log.progress_speed.push_back(x[I.idx_vtheta]);
    double thrust = 0.0;
    for (int i = 0; i < I.n_rotors; ++i) thrust += x[I.idx_f + i];
    log.collective_thrust.push_back(thrust);
    log.speed.push_back(std::sqrt(x[I.idx_v] * x[I.idx_v] + x[I.idx_v + 1] * x[I.idx_v + 1] +
                                  x[I.idx_v + 2] * x[I.idx_v + 2]));
  }
  return log;
}

}  // namespace loong::solver
