#include "loong/mapping/local_map_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::mapping {

void validate(const LocalMapConfig& config) {
  const double res = config.resolution;
  if (!std::isfinite(res) || res <= 0.0) {
    throw std::invalid_argument("LocalMapConfig.resolution must be finite and > 0, got " +
                                std::to_string(res));
  }
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double s = config.window_size[a];
    if (!std::isfinite(s) || s < res) {
      throw std::invalid_argument("LocalMapConfig.window_size[" + std::to_string(a) +
                                  "] must be finite and >= resolution, got " + std::to_string(s));
    }
    cells *= std::round(s / res);
  }
  // Cell keys are int32 (A* hash keys, storage indices): keep the window well inside that range.
  if (cells > 1.0e9) {
    throw std::invalid_argument("LocalMapConfig.window_size / resolution gives " +
                                std::to_string(cells) + " voxels, more than the 1e9 supported");
  }
  const double r = config.inflation_radius;
  if (!std::isfinite(r) || r < 0.0) {
    throw std::invalid_argument("LocalMapConfig.inflation_radius must be finite and >= 0, got " +
                                std::to_string(r));
  }
  // The inflation counter is 16 bit; a sphere of radius 16 voxels holds ~17k voxels, safe.
  if (r / res > 16.0) {
    throw std::invalid_argument(
        "LocalMapConfig.inflation_radius must be at most 16 voxels (resolution * 16), got " +
        std::to_string(r));
  }
}

}  // namespace loong::mapping
