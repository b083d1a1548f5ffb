#pragma once
// State-estimate noise: what a flight controller would see instead of the true state. Gaussian,
// independent per axis and tick: additive on position, velocity and body rates; on attitude a
// rotation vector dtheta ~ N(0, attitude_std^2 I) applied as q_meas = q ⊗ exp(dtheta / 2) (body
// frame), so the measured quaternion stays unit length.
#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace loong::plant {

struct NoiseConfig {
  double position_std = 0.0;  // m
  double velocity_std = 0.0;  // m/s
  double attitude_std = 0.0;  // rad per body axis
  double rate_std = 0.0;      // rad/s
  std::uint64_t seed = 1;
};

class StateNoise {
 public:
  // Throws std::invalid_argument for a negative or non-finite std.
  explicit StateNoise(const NoiseConfig& config);

  void reset();  // restart the noise sequence from the seed
  // The measured state for a true state in the quadrotor layout [p, q, v, w, ...].
  Eigen::VectorXd measure(const Eigen::VectorXd& true_state);

 private:
  NoiseConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace loong::plant
