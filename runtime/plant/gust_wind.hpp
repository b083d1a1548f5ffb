#pragma once
// World-frame wind: a constant mean plus an optional gust, a Dryden-like first-order
// (Gauss-Markov) filtered white noise per axis, sampled once per control tick and held over the
// tick (the integrator sees a constant wind on each interval). The exact discretisation
// g_{k+1} = a g_k + sigma sqrt(1 - a^2) n_k, a = exp(-dt / T), keeps the gust stationary with
// standard deviation sigma and correlation time T for any tick length.
#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace loong::plant {

struct WindConfig {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();      // m/s, world frame
  Eigen::Vector3d gust_std = Eigen::Vector3d::Zero();  // m/s per axis; zero: constant wind
  double gust_time_constant = 1.0;                     // s
  std::uint64_t seed = 2;
};

class GustWind {
 public:
  // Throws std::invalid_argument for negative std, non-positive time constant or tick.
  GustWind(const WindConfig& config, double tick);

  // Restarts the noise from the seed with a gust drawn from the stationary distribution.
  void reset();
  const Eigen::Vector3d& velocity() const { return velocity_; }
  // Advances one tick.
  void advance();

 private:
  WindConfig config_;
  double decay_;
  std::mt19937_64 rng_;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace loong::plant
