// A geometric tracking controller on the straight segment start -> goal: the test double that
// lets the scenario runner be exercised without the generated MPCC (and a baseline to compare
// it with). It knows nothing of obstacles, so it flies straight into a wall on the way.
//
// Reference: a trapezoidal speed profile along the segment (accelerate at `accel` to
// `cruise_speed`, cruise, brake to rest at the goal; triangular when the segment is short).
// Control (Lee et al.'s geometric controller reduced to a rate-loop FCU): the desired thrust
// vector T = a_ref + kp e_p + kv e_v + g e_z + R D R^T v (the plant's linear drag cancelled),
// collective c = T . z_body clamped to [0, c_max], desired attitude from T and the held yaw,
// body-rate command w = -k_att e_R with e_R = vee(R_d^T R - R^T R_d) / 2, clamped to the limits.
#pragma once

#include <Eigen/Core>

#include "models/quadrotor.hpp"
#include "scenario/controller.hpp"

namespace loong::scenario {

struct TrackingConfig {
  double cruise_speed = 5.0;                       // m/s
  double accel = 3.0;                              // m/s^2, of the reference profile
  double kp = 4.0;                                 // 1/s^2
  double kv = 4.0;                                 // 1/s
  double k_att = 8.0;                              // 1/s
  Eigen::Vector3d body_rate_max{10.0, 10.0, 0.3};  // rad/s, command clamp
};

class TrackingController final : public Controller {
 public:
  // Throws std::invalid_argument for non-positive speeds, accelerations or gains.
  TrackingController(const models::QuadrotorParams& params, TrackingConfig config);

  fcu::SetpointKind setpoint_kind() const override { return fcu::SetpointKind::kBodyRate; }
  std::string name() const override { return "tracking"; }
  void reset(const Mission& mission, const Eigen::VectorXd& initial_state) override;
  void step(const ControllerInput& in, ControllerOutput& out) override;

  // Reference distance along the segment, speed and acceleration at time t.
  Eigen::Vector3d profile(double t) const;

 private:
  models::QuadrotorParams params_;
  TrackingConfig config_;
  double collective_max_ = 0.0;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero(), dir_ = Eigen::Vector3d::UnitX();
  double length_ = 0.0, yaw_ = 0.0;
  double t_accel_ = 0.0, t_cruise_ = 0.0, v_peak_ = 0.0;
};

}  // namespace loong::scenario
