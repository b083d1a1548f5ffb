#include "fcu/stick_mapping.hpp"

#include <numbers>

namespace loong::fcu {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

StickCommand body_rate_to_sticks(const StickMapping& m, const BodyRateSetpoint& sp) {
  StickCommand c;
  c.roll = betaflight_deflection(m.roll, sp.rate[0] * kDegPerRad);
  c.pitch = betaflight_deflection(m.pitch, sp.rate[1] * kDegPerRad);
  c.yaw = betaflight_deflection(m.yaw, -sp.rate[2] * kDegPerRad);
  c.throttle = m.thrust.throttle(sp.collective);
  c.throttle_low = false;
  c.arm = true;
  return c;
}

std::array<double, 3> sticks_to_body_rate(const StickMapping& m, const StickCommand& c) {
  return {betaflight_rate(m.roll, c.roll) / kDegPerRad,
          betaflight_rate(m.pitch, c.pitch) / kDegPerRad,
          -betaflight_rate(m.yaw, c.yaw) / kDegPerRad};
}

}  // namespace loong::fcu
