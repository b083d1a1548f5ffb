#include "plant/gust_wind.hpp"

#include <cmath>
#include <stdexcept>

namespace loong::plant {

GustWind::GustWind(const WindConfig& config, double tick) : config_(config) {
  if (!config_.mean.allFinite()) throw std::invalid_argument("wind: mean must be finite");
  if (!config_.gust_std.allFinite() || (config_.gust_std.array() < 0.0).any()) {
    throw std::invalid_argument("wind: gust_std must be finite and >= 0");
  }
  if (!(config_.gust_time_constant > 0.0) || !(tick > 0.0)) {
    throw std::invalid_argument("wind: gust_time_constant and tick must be > 0");
  }
  decay_ = std::exp(-tick / config_.gust_time_constant);
  reset();
}

void GustWind::reset() {
  rng_.seed(config_.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 3; ++i) gust_[i] = config_.gust_std[i] * normal(rng_);
  velocity_ = config_.mean + gust_;
}

void GustWind::advance() {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double drive = std::sqrt(1.0 - decay_ * decay_);
  for (int i = 0; i < 3; ++i) {
    gust_[i] = decay_ * gust_[i] + config_.gust_std[i] * drive * normal(rng_);
  }
  velocity_ = config_.mean + gust_;
}

}  // namespace loong::plant
