#include "frontend/front_end_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace loong::frontend {

namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("FrontEndConfig.") + field + " " + what);
}
}  // namespace

void validate(const FrontEndConfig& c) {
  require(c.astar.node_budget >= 2, "astar.node_budget", "must be at least 2");
  require(std::isfinite(c.astar.heuristic_weight) && c.astar.heuristic_weight >= 1.0,
          "astar.heuristic_weight", "must be finite and >= 1");
  require(std::isfinite(c.corridor_margin) && c.corridor_margin > 0.0, "corridor_margin",
          "must be finite and positive");
  require(std::isfinite(c.corridor_margin_z) && c.corridor_margin_z > 0.0, "corridor_margin_z",
          "must be finite and positive");
  require(std::isfinite(c.corridor.robot_radius) && c.corridor.robot_radius >= 0.0,
          "corridor.robot_radius", "must be finite and non-negative");
  require(std::isfinite(c.fallback_robot_radius) && c.fallback_robot_radius >= 0.0 &&
              c.fallback_robot_radius <= c.corridor.robot_radius,
          "fallback_robot_radius", "must be finite, >= 0 and at most corridor.robot_radius");
  require(c.max_segments >= 1 && c.max_segments <= 1000, "max_segments", "must be in 1..1000");
  require(c.horizon_N >= 1 && c.horizon_N <= 10000, "horizon_N", "must be in 1..10000");
  require(c.corridor_G >= 1 && c.corridor_G <= c.horizon_N, "corridor_G",
          "must be in 1..horizon_N");
  require(std::isfinite(c.stage_dt) && c.stage_dt > 0.0, "stage_dt", "must be finite and positive");
  require(std::isfinite(c.braking_box_half_width) && c.braking_box_half_width > 0.0,
          "braking_box_half_width", "must be finite and positive");
  require(std::isfinite(c.allocation.max_speed) && c.allocation.max_speed > 0.0,
          "allocation.max_speed", "must be finite and positive");
  require(std::isfinite(c.allocation.max_acceleration) && c.allocation.max_acceleration > 0.0,
          "allocation.max_acceleration", "must be finite and positive");
  require(std::isfinite(c.mlp_max_violation) && c.mlp_max_violation >= 0.0, "mlp_max_violation",
          "must be finite and non-negative");
  require(c.mlp_check_samples >= 1 && c.mlp_check_samples <= 1000, "mlp_check_samples",
          "must be in 1..1000");
  require(std::isfinite(c.limits.min_thrust) && std::isfinite(c.limits.max_thrust) &&
              c.limits.min_thrust > 0.0 && c.limits.max_thrust > c.limits.min_thrust,
          "limits.max_thrust", "must be finite with 0 < min_thrust < max_thrust");
  require(c.limits.max_body_rate.allFinite() && (c.limits.max_body_rate.array() > 0.0).all(),
          "limits.max_body_rate", "must be finite and positive");
}

}  // namespace loong::frontend
