#pragma once
// From an MPCC plan to the setpoint the FCU behind the link takes (fcu/setpoint.hpp). The
// controller owns the plan; a shaper only samples it, so the controller never branches on what
// the FCU is: it asks its shaper.
//
//   RotorThrustShaper  the plan's rotor thrusts one control period ahead (the MPCC's own
//                      actuation: flown directly they match the plan).
//   BodyRateShaper     body rates + collective thrust for a rate-loop FCU (Betaflight, PX4).
//                      The MPCC plans w as a state driven by its rotor thrusts; a rate loop
//                      instead makes w follow its setpoint with a first-order response
//                      (w' = k (w_sp - w), k = 1/time constant per axis, the rate PID's
//                      proportional gain over the inertia) after the link's delay. Sending the
//                      plan's w as it is lags the plan by 1/k (50 ms: the vehicle tumbled on the
//                      100 m mission). The shaper inverts the model: it takes the plan at the
//                      look-ahead t + period + delay (forward prediction over the delay: the
//                      setpoint acts that much later), and adds the plan's angular acceleration
//                      over k (w_sp = w + w'/k makes the first-order loop track a ramp without
//                      lag). The collective is the plan's sum of rotor thrusts at the same time
//                      (the mixer realises it at once, through the FCU's thrust curve on a wire).
#include <Eigen/Core>
#include <functional>
#include <memory>

#include "fcu/setpoint.hpp"
#include "loong_solver_interface.h"

namespace loong::scenario {

// The stored plan's state (solver layout) at time t.
using PlanSampler = std::function<Eigen::VectorXd(double t)>;

class SetpointShaper {
 public:
  virtual ~SetpointShaper() = default;
  virtual fcu::SetpointKind kind() const = 0;
  // The setpoint for the control period that starts at t; `estimate` is the cycle's state
  // estimate (solver layout).
  virtual void shape(const PlanSampler& plan, double t, const Eigen::VectorXd& estimate,
                     fcu::Setpoint& out) const = 0;
  // Level hover: zero rates and the weight, or the weight split evenly over the rotors.
  virtual void hover(fcu::Setpoint& out) const = 0;
};

// The rate-loop FCU as the MPCC needs to know it.
struct RateLoopModel {
  // 1/s per axis: the rate loop's first-order bandwidth (the plant's rate PID: kp, 20/20/8);
  // 0 on an axis: no feed-forward there.
  Eigen::Vector3d bandwidth{20.0, 20.0, 8.0};
  double delay = 0.0;  // s from setpoint to the FCU's rate loop (link + FCU), >= 0
  // rad/s: the setpoint is clamped here (the FCU's rate range; MpccController caps it at the
  // plan's w bounds, body_rate_max: a setpoint beyond them drove w out of the box).
  Eigen::Vector3d rate_limit{20.0, 20.0, 5.0};
  // Deadbeat on the measured rate instead of the feed-forward: the constant setpoint over the
  // period that takes the first-order loop from the estimate's w to the plan's w at the
  // period's end, w_sp = (w_plan(t + h) - e^{-k h} w) / (1 - e^{-k h}). Without delay only (the
  // measured rate says nothing about setpoints still in flight). Empty world, front end:
  // 4.86 s against the feed-forward's 4.47 s, so not the default.
  bool deadbeat = false;
};

class RotorThrustShaper final : public SetpointShaper {
 public:
  RotorThrustShaper(const loong_solver_interface& iface, double control_period);
  fcu::SetpointKind kind() const override { return fcu::SetpointKind::kRotorThrust; }
  void shape(const PlanSampler& plan, double t, const Eigen::VectorXd& estimate,
             fcu::Setpoint& out) const override;
  void hover(fcu::Setpoint& out) const override;

 private:
  const loong_solver_interface& I_;
  double period_;
};

class BodyRateShaper final : public SetpointShaper {
 public:
  // Throws std::invalid_argument for a negative or non-finite bandwidth, delay or rate limit,
  // and for deadbeat with a delay.
  BodyRateShaper(const loong_solver_interface& iface, double control_period, RateLoopModel model);
  fcu::SetpointKind kind() const override { return fcu::SetpointKind::kBodyRate; }
  void shape(const PlanSampler& plan, double t, const Eigen::VectorXd& estimate,
             fcu::Setpoint& out) const override;
  void hover(fcu::Setpoint& out) const override;
  const RateLoopModel& model() const { return model_; }

 private:
  const loong_solver_interface& I_;
  double period_;
  RateLoopModel model_;
};

// The shaper for an FCU that takes `kind` (the rate-loop model only matters for body rates).
std::unique_ptr<SetpointShaper> make_setpoint_shaper(fcu::SetpointKind kind,
                                                     const loong_solver_interface& iface,
                                                     double control_period,
                                                     const RateLoopModel& model = {});

}  // namespace loong::scenario
