#include "scenario/mpcc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "scenario/point_mass_bound.hpp"

namespace loong::scenario {

namespace {

// Braking is released when the distance left exceeds factor * (stopping distance) + distance.
constexpr double kReleaseFactor = 1.5;
constexpr double kReleaseDistance = 2.0;  // m
// A braking end this close to the goal is the goal (exact tracking of the stop).
constexpr double kGoalEnd = 1.0;  // m
// A relaxed corridor face passes this far beyond the vehicle's stopping point.
constexpr double kRelaxMargin = 0.05;  // m

bool usable(solver::SolverStatus s) {
  return s == solver::SolverStatus::kSolved || s == solver::SolverStatus::kMaxIter ||
         s == solver::SolverStatus::kSoftened;
}

}  // namespace

MpccController::MpccController(solver::MpccSolver& solver, ReferenceSource& reference,
                               MpccControllerConfig config)
    : solver_(solver),
      reference_(reference),
      config_(std::move(config)),
      I_(solver.iface()),
      braking_profile_(config_.braking) {
  if (!(config_.control_period > 0.0))
    throw std::invalid_argument("mpcc controller: control_period must be > 0");
  const double ratio = I_.dt / config_.control_period;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
    throw std::invalid_argument("mpcc controller: the control period must divide the solver dt");
  ticks_per_stage_ = static_cast<int>(std::round(ratio));
  // Body-rate setpoints stay inside the plan's w box: beyond it (the feed-forward near the
  // bound) the vehicle's w overshot the box and x0 outside it failed the QP (SUPER map, seeds
  // 1 / 3: 9/10 and 8/10 without, 10/10 and 9/10 with).
  RateLoopModel rate_loop = config_.rate_loop;
  rate_loop.rate_limit = rate_loop.rate_limit.cwiseMin(config_.body_rate_max);
  shaper_ = make_setpoint_shaper(config_.setpoint, I_, config_.control_period, rate_loop);
  plan_at_ = [this](double t) { return plan_state(t); };
  mass_ = I_.mass;
  x0_.resize(I_.nx);
  plan_.resize(I_.nx, I_.n + 1);
  params_.resize(static_cast<std::size_t>(I_.np));
  reference_points_.assign(static_cast<std::size_t>(I_.n + 1), Eigen::Vector3d::Zero());
  D_.resize(I_.ng, I_.ng_cols);
  d_.resize(I_.ng);
  Dt_.setZero(I_.ng, I_.ng_cols);
  dt_.resize(I_.ng);
  if (config_.braking.enabled()) {
    relax_accel_ =
        level_flight_accel_max(config_.braking.body.collective_max, config_.braking.body.gravity);
    corner_accel_ =
        config_.braking.eta * relax_accel_;  // as the braking plans: eta of the level bound
  }
}

void MpccController::set_stage_data(Eigen::VectorXd& est) {
  Eigen::Vector3d p, t;
  // Terminal braking: distance left from the true position's projection, speed along the path.
  if (config_.braking.enabled()) {
    const double theta_p = reference_.project(est.segment<3>(0));
    double left = reference_.remaining(theta_p);
    // A turning vertex ahead is a point to be able to slow to its arc speed at: stopping from
    // that speed takes stopping_distance(v_c) more, so braking for a stop that far beyond the
    // vertex reaches it at v_c (the envelope is a function of the speed alone).
    for (const PathCorner& c : reference_.corners()) {
      const double ahead = c.theta - theta_p;
      if (!(ahead > 0.0)) continue;
      const double v_c = corner_speed(c.angle, c.clearance, corner_accel_);
      if (v_c < config_.braking.speed_max)
        left = std::min(left, ahead + braking_profile_.stopping_distance(v_c));
    }
    remaining_ = left;
    reference_.sample(theta_p, p, t);
    const Eigen::Vector3d v = est.segment<3>(I_.idx_v);
    const double v0 = t.squaredNorm() > 0.0 ? v.dot(t) : v.norm();
    const double a0 = t.squaredNorm() > 0.0
                          ? path_acceleration(config_.braking.body, est.segment<4>(I_.idx_q), v,
                                              est.segment(I_.idx_f, I_.n_rotors).sum() / mass_, t)
                          : 0.0;
    const bool binds = std::isfinite(left) && braking_profile_.plan(theta_p, v0, a0, theta_p + left,
                                                                    I_.dt, I_.n, brake_s_);
    const double stop = std::max(0.0, v0) * config_.braking.turn_time +
                        braking_profile_.stopping_distance(std::max(0.0, v0));
    const bool was_braking = braking_;
    if (binds) {
      braking_ = true;
    } else if (braking_ && !(left <= kReleaseFactor * stop + kReleaseDistance)) {
      // The path end moved away (a re-plan, or the observed space grew): fly on. Near the goal
      // the braking profile keeps left ~ stop, far below the release threshold.
      braking_ = false;
    }
    v_along_ = std::max(0.0, v0);
    released_ = was_braking && !braking_;
    if (braking_ && !was_braking) {
      // Braking for an end that is not the goal (the observed-space end, mid-flight) is
      // along-track soft (below); the stop at the goal keeps the exact tracking it was tuned with.
      Eigen::Vector3d end, tangent;
      reference_.sample(theta_p + left, end, tangent);
      soft_brake_ = (end - goal_).norm() > kGoalEnd;
    }
  }
  const double theta_0 = est[I_.idx_theta];
  // Along-track soft braking: the tangent is the path's horizontal direction, so the along-track
  // error costs the lag weight and only the lateral and vertical errors the contour weight. With
  // a zero tangent the 3-D error is isotropic: braking from ~70 deg forward tilt the plan cut the
  // rotor thrusts to their lower bound for the whole horizon (the quickest end of the forward
  // push, but no torque left to turn the thrust back) and fell 1.6 m in 0.6 s in its own plan
  // (SUPER map, 1.13 s). The progress state would let the reference slide along the tangent: it
  // is pinned at the speed cap (the progress reward keeps it on its bound), and theta_hat_k is
  // that pinned progress, so the linearised reference is the braking point itself.
  const bool soft = braking_ && soft_brake_;
  if (soft) est[I_.idx_vtheta] = config_.braking.speed_max;
  // After braking the warm start's progress ran ahead at the cap: restart it at the vehicle's
  // speed along the path (the progress states are exact in the QP, theta_hat is only where the
  // path is linearised).
  if (released_) est[I_.idx_vtheta] = v_along_;
  for (int k = 0; k <= I_.n; ++k) {
    double th = solver_.x(k)[I_.idx_theta];
    if (released_) th = theta_0 + v_along_ * k * I_.dt;
    if (soft) {
      reference_.sample(brake_s_[static_cast<std::size_t>(k)], p, t);
      t.z() = 0.0;
      if (t.norm() > 1e-6)
        t.normalize();
      else
        t.setZero();
      th = theta_0 + config_.braking.speed_max * k * I_.dt;
    } else if (braking_) {
      th = brake_s_[static_cast<std::size_t>(k)];
      reference_.sample(th, p, t);
      t.setZero();  // a fixed point per stage: track the braking profile in time
    } else {
      reference_.sample(th, p, t);
    }
    params_[I_.par_theta_hat] = th;
    reference_points_[static_cast<std::size_t>(k)] = p;
    for (int i = 0; i < 3; ++i) {
      params_[I_.par_path_point + i] = p[i];
      params_[I_.par_tangent + i] = t[i];
    }
    solver_.set_params(k, params_);
  }
  const corridor::Polytope& poly = reference_.corridor();
  const bool tilt = config_.tilt_max < std::numbers::pi && I_.ng >= 1 && I_.ng_cols >= I_.idx_q + 4;
  const int rows = std::min(poly.size(), I_.ng - (tilt ? 1 : 0));
  D_.setZero();
  // Every face keeps room for the vehicle to stop its motion towards it: b >= a.p + v_n^2 / 2a
  // with v_n = max(0, a.v) and a the level-flight acceleration limit. A face the vehicle is
  // already past (a corridor built a cycle ago, a seed closer to an obstacle than the corridor
  // radius) or cannot stop before made the QP infeasible from its first stage; its L1 slack
  // penalty then outweighed every other cost and the plan cut the thrust and dived to shave the
  // violation (forest, 8 m/s: ground). Relaxed, the face still forbids going further than the
  // stop; the other faces are the corridor as built.
  const Eigen::Vector3d pos = est.segment<3>(I_.idx_p), vel = est.segment<3>(I_.idx_v);
  for (int r = 0; r < rows; ++r) {
    const Eigen::Vector3d& a = poly.faces[r].a;
    D_.row(r).head<3>() = a.transpose();
    double b = poly.faces[r].b;
    if (relax_accel_ > 0.0) {
      const double vn = std::max(0.0, a.dot(vel));
      b = std::max(b, a.dot(pos) + vn * vn / (2.0 * relax_accel_) + kRelaxMargin);
    }
    d_[r] = b;
  }
  // Past the corridor (stages G+1..N) the reference's horizon rows hold (the flight band's
  // floor and ceiling), so the plan's tail cannot dive below the band. (The local corridor's own
  // horizontal faces are its crop box, +-1 m around the seed: too tight for a tail 20 m on.)
  const corridor::Polytope& band = reference_.horizon_rows();
  int tail_rows = 0;
  for (int r = 0; r < band.size() && tail_rows < I_.ng - (tilt ? 1 : 0); ++r) {
    Dt_.row(tail_rows).setZero();
    Dt_.row(tail_rows).head<3>() = band.faces[r].a.transpose();
    dt_[tail_rows++] = band.faces[r].b;
  }
  // z_B . e_z = 1 - 2 (q_x^2 + q_y^2) for a unit q = (w, x, y, z): the tilt bound is a convex
  // quadratic in (q_x, q_y), linearised at the warm start's attitude of each stage; on every
  // stage of the rows.
  const double s_max = 0.5 * (1.0 - std::cos(config_.tilt_max));
  for (int k = I_.g_first; k <= I_.g_last; ++k) {
    const bool in_corridor = k <= I_.corridor_last;
    Eigen::MatrixXd& D = in_corridor ? D_ : Dt_;
    Eigen::VectorXd& d = in_corridor ? d_ : dt_;
    const int n = in_corridor ? rows : tail_rows;
    if (tilt) {
      const auto q = solver_.x(k).subspan(I_.idx_q, 4);
      const double qx = q[1], qy = q[2];
      D.row(n).setZero();
      D(n, I_.idx_q + 1) = 2.0 * qx;
      D(n, I_.idx_q + 2) = 2.0 * qy;
      d[n] = s_max + qx * qx + qy * qy;
    }
    solver_.set_corridor(k, D.topRows(n + (tilt ? 1 : 0)), d.head(n + (tilt ? 1 : 0)));
  }
}

void MpccController::store_plan(double time) {
  for (int k = 0; k <= I_.n; ++k) {
    const auto xk = solver_.x(k);
    for (int i = 0; i < I_.nx; ++i) plan_(i, k) = xk[i];
  }
  plan_time_ = time;
  have_plan_ = true;
}

Eigen::VectorXd MpccController::plan_state(double t) const {
  const double s = std::max(0.0, (t - plan_time_) / I_.dt);
  const int k = std::min(static_cast<int>(std::floor(s)), I_.n - 1);
  const double a = std::min(1.0, s - k);
  Eigen::VectorXd x = (1.0 - a) * plan_.col(k) + a * plan_.col(k + 1);
  // Renormalise the interpolated quaternion (only used for consistency; commands use w, f).
  x.segment<4>(I_.idx_q).normalize();
  return x;
}

void MpccController::reset(const Mission& mission, const Eigen::VectorXd& x_init) {
  if (x_init.size() != I_.nx)
    throw std::invalid_argument("mpcc controller: initial state has the wrong size");
  goal_ = mission.goal;
  reference_.reset(mission, x_init);
  Eigen::VectorXd x = x_init;
  x[I_.idx_theta] = 0.0;
  x[I_.idx_vtheta] = 0.0;
  solver_.init();
  solver_.reset(std::span<const double>(x.data(), std::size_t(x.size())));
  // Warm-up: iterate the SQP to convergence from hover, so the first cycle starts from a plan.
  SensedCloud none;
  ControllerInput in;
  in.state = &x;
  in.sensed = &none;
  reference_.update(in, 0.0, x.segment<3>(0));
  braking_ = false;
  released_ = soft_brake_ = false;
  x0_ = x;
  set_stage_data(x0_);
  x = x0_;
  solver_.set_x0(std::span<const double>(x.data(), std::size_t(x.size())));
  solver_.solve(config_.warmup_iterations);
  cycle_ = 0;
  have_plan_ = false;
  store_plan(0.0);
}

void MpccController::step(const ControllerInput& in, ControllerOutput& out) {
  const Eigen::VectorXd& est = *in.state;
  if (cycle_ > 0 && cycle_ % ticks_per_stage_ == 0) solver_.shift();
  ++cycle_;
  // x0: the physical part from the estimate, thrusts and progress from the plan at this time.
  x0_ = have_plan_ ? plan_state(in.time) : est;
  x0_.segment(0, I_.idx_f) = est.segment(0, I_.idx_f);
  if (!have_plan_) {
    x0_[I_.idx_theta] = 0.0;
    x0_[I_.idx_vtheta] = 0.0;
  }
  // Trajectory reuse: p_G (the next plan's A* start and corridor seed end) is the plan's
  // stage-G position. It lies in the corridor the plan was built in (convex, obstacle-free), so
  // the seed p_c -> p_G keeps the corridor's clearance; the previous reference's point at the
  // stage-G progress does not (the vehicle cuts the corners of an A* path that hugs obstacles):
  // "corridor failed" on 5 of 10 SUPER-map trials. The plan's own dive below the band, which
  // this position fed back into the next path, is held by the band rows on every stage.
  const int G = std::max(I_.corridor_last, 0);
  const Eigen::Vector3d p_G(solver_.x(G)[I_.idx_p], solver_.x(G)[I_.idx_p + 1],
                            solver_.x(G)[I_.idx_p + 2]);
  const bool ref_ok = reference_.update(in, x0_[I_.idx_theta], p_G);
  out.corridor = reference_.corridor();
  solver::SolverStatus st = solver::SolverStatus::kInvalidArgument;
  if (ref_ok) {
    set_stage_data(x0_);  // the estimate with the plan's rotor thrusts
    solver_.preparation();
    solver_.set_x0(std::span<const double>(x0_.data(), std::size_t(x0_.size())));
    st = solver_.feedback();
  }
  last_status_ = st;
  if (usable(st)) {
    store_plan(in.time);
    out.status = ControllerStatus::kOk;
  } else {
    out.status = ControllerStatus::kFallback;
    out.message = ref_ok ? std::string("solver: ") + solver::to_string(st)
                         : std::string("no usable reference");
  }
  if (have_plan_ && in.time - plan_time_ < I_.n * I_.dt) {
    shaper_->shape(plan_at_, in.time, est, out.setpoint);
  } else {
    shaper_->hover(out.setpoint);  // the last resort of the fallback
  }
  // Diagnostics for the runner's failure analysis (assigned in place: capacity kept).
  out.diagnostics.solver_status = solver::to_string(last_status_);
  out.diagnostics.frontend_status = reference_.status();
  out.diagnostics.remaining = remaining_;
  out.diagnostics.braking = braking_;
  out.diagnostics.reference = reference_points_;
  out.diagnostics.plan.resize(static_cast<std::size_t>(I_.n + 1));
  for (int k = 0; k <= I_.n; ++k) {
    const auto xk = solver_.x(k);
    out.diagnostics.plan[static_cast<std::size_t>(k)] = {xk[I_.idx_p], xk[I_.idx_p + 1],
                                                         xk[I_.idx_p + 2]};
  }
}

}  // namespace loong::scenario

namespace loong::scenario {

plant::GeneratedModelFunctions plant_model_of(const loong_solver_interface& I) {
  plant::GeneratedModelFunctions m;
  m.f = I.model_f;
  m.jac_x = I.model_jac_x;
  m.jac_x_sparsity = I.model_jac_x_sparsity;
  m.nx = I.nx;
  m.nu = I.nu;
  m.work_size = I.model_work_size;
  return m;
}

MpccControllerConfig mpcc_controller_config(const airframe::Airframe& af) {
  MpccControllerConfig mc;
  mc.body_rate_max = af.limits.body_rate_max;
  double f_max = 0.0;
  for (const auto& r : af.params.rotors) f_max += r.thrust_max;
  if (f_max / af.params.mass > af.params.gravity)
    mc.braking.body = {.collective_max = f_max / af.params.mass,
                       .gravity = af.params.gravity,
                       .drag_xy = af.params.drag.x(),
                       .drag_z = af.params.drag.z()};
  mc.braking.speed_max = af.limits.progress_speed_max;
  if (mc.braking.enabled())
    mc.braking.turn_time =
        braking_turn_time(mc.braking.body, mc.braking.speed_max, attitude_agility(af));
  return mc;
}

}  // namespace loong::scenario
