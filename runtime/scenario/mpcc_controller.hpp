// The generated MPCC (SQP-RTI, any airframe, through solver::MpccSolver) as a scenario
// Controller. Per control cycle (100 Hz; the solver's stages are dt = 30 ms apart):
//   1. shift the previous plan one stage when a stage's worth of control periods has passed
//      (otherwise the previous plan, 10 or 20 ms old, is the warm start as it is);
//   2. x0 = the estimate's p, q, v, w with the plan's own rotor thrusts, theta and v_theta
//      (a rate-loop FCU does not report rotor thrusts, and the progress states exist only in
//      the MPCC): the previous plan evaluated one control period on;
//   3. the reference source updates (path, corridor); stage k's parameters are the path point
//      and unit tangent at theta_hat_k = x_k[theta] of the warm start;
//      Near the goal the references switch to a braking profile (terminal_braking.hpp): fixed
//      points at the goal; along-track soft (horizontal path tangent, progress pinned at the
//      cap) for an end that is not the goal, e.g. the observed-space end mid-flight.
//   4. corridor rows on stages G_FIRST..G_LAST; preparation, set_x0, feedback;
//   5. setpoint: the shaper's (setpoint_shaper.hpp) from the plan: the rotor thrusts one control
//      period ahead, or body rates + collective with the rate-loop FCU's response inverted.
//      A NaN-input or failed QP (or an unusable reference) gives kFallback: the last good plan
//      continued in time, then hover once it runs out.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "airframe/airframe.hpp"
#include "plant/default_model.hpp"
#include "scenario/controller.hpp"
#include "scenario/reference_source.hpp"
#include "scenario/setpoint_shaper.hpp"
#include "scenario/terminal_braking.hpp"
#include "solver/mpcc_solver.hpp"

namespace loong::scenario {

struct MpccControllerConfig {
  // What the FCU takes. Rotor thrusts are the MPCC's own actuation (its model has f as states):
  // flown directly they match the plan. Body rates + collective go to a rate-loop FCU, whose
  // response (rate_loop) the setpoint shaper inverts; sent as the plan's w, it tumbled.
  fcu::SetpointKind setpoint = fcu::SetpointKind::kRotorThrust;
  RateLoopModel rate_loop;
  double control_period = 0.01;                    // s, the runner's tick
  Eigen::Vector3d body_rate_max{10.0, 10.0, 0.3};  // rad/s, plan limit; caps rate setpoints
  int warmup_iterations = 20;  // full SQP iterations at reset (from hover at the start)
  BrakingModel braking;        // disabled by default: no terminal braking (open path end)
  // Bound on the tilt (body z axis vs world z) on every soft-row stage, rad; >= pi: none. One of
  // the solver's soft rows, linearised at the warm start: q_x^2 + q_y^2 <= (1 - cos tilt_max) / 2.
  double tilt_max = 4.0;
};

class MpccController final : public Controller {
 public:
  // Keeps references to the solver and the reference source. Throws std::invalid_argument for a
  // control period that does not divide the solver's dt or is not positive.
  MpccController(solver::MpccSolver& solver, ReferenceSource& reference,
                 MpccControllerConfig config);
  MpccController(const MpccController&) = delete;  // the shaper's plan sampler points here
  MpccController& operator=(const MpccController&) = delete;

  fcu::SetpointKind setpoint_kind() const override { return shaper_->kind(); }
  std::string name() const override { return "mpcc/" + reference_.name(); }
  void reset(const Mission& mission, const Eigen::VectorXd& initial_state) override;
  void step(const ControllerInput& in, ControllerOutput& out) override;
  void map(const ControllerInput& in) override { reference_.map(in); }

  bool braking() const { return braking_; }
  // Statistics of the last cycle.
  solver::SolverStatus last_status() const { return last_status_; }
  int last_qp_iterations() const { return solver_.stats().qp_iter; }

 private:
  // Stage parameters and corridor rows from x0 (the estimate with the plan's thrusts and
  // progress); sets x0's progress speed while soft braking and on the release of a braking.
  void set_stage_data(Eigen::VectorXd& x0);
  void store_plan(double time);
  // The stored plan's state at time t (linear between stages, held after the horizon).
  Eigen::VectorXd plan_state(double t) const;

  solver::MpccSolver& solver_;
  ReferenceSource& reference_;
  MpccControllerConfig config_;
  const loong_solver_interface& I_;
  std::unique_ptr<SetpointShaper> shaper_;
  PlanSampler plan_at_;  // plan_state, for the shaper
  int ticks_per_stage_ = 3;
  long cycle_ = 0;
  double mass_ = 1.0;
  Eigen::VectorXd x0_;
  Eigen::MatrixXd plan_;  // nx x (N+1), last good plan
  double plan_time_ = 0.0;
  bool have_plan_ = false;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  std::vector<double> params_;
  std::vector<Eigen::Vector3d> reference_points_;  // per stage, as last set (diagnostics)
  Eigen::MatrixXd D_, Dt_;  // rows of the corridor stages 1..G, of the stages after G
  Eigen::VectorXd d_, dt_;
  solver::SolverStatus last_status_ = solver::SolverStatus::kSolved;
  BrakingProfile braking_profile_;
  std::vector<double> brake_s_;  // reference arc length per stage while braking
  bool braking_ = false;
  double remaining_ = std::numeric_limits<double>::infinity();  // last cycle's braking distance
  double v_along_ = 0.0;       // m/s, the vehicle's speed along the path (>= 0)
  bool released_ = false;      // this cycle ends a braking
  bool soft_brake_ = false;    // the braking is for an end that is not the goal (along-track soft)
  double relax_accel_ = 0.0;   // m/s^2, deceleration the corridor relaxation allows (0: none)
  double corner_accel_ = 0.0;  // m/s^2, lateral acceleration a path corner's arc is flown at
};

}  // namespace loong::scenario

namespace loong::scenario {

// The plant model of the solver's airframe (the continuous model the generator emitted with
// it), so that the CVODE plant and the MPCC describe the same vehicle for any airframe.
plant::GeneratedModelFunctions plant_model_of(const loong_solver_interface& iface);

// The configuration `loong sim` flies an airframe's MPCC with: its body-rate limit and the
// terminal braking from its thrust, drag and progress-speed cap (none when the thrust cannot
// lift it); braking eta, tilt bound and commands at their defaults.
MpccControllerConfig mpcc_controller_config(const airframe::Airframe& af);

}  // namespace loong::scenario
