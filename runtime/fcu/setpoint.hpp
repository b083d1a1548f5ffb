#pragma once
// The typed setpoints a controller hands to an FCU link, in loong's body frame (x forward,
// y left, z up; rates right-handed about those axes) and SI units.
#include <array>
#include <cstddef>
#include <variant>

namespace loong::fcu {

constexpr std::size_t kMaxRotors = 8;

// Per-rotor thrust [N], rotor i as in the airframe file.
struct RotorThrustSetpoint {
  std::array<double, kMaxRotors> thrust{};
  std::size_t count = 4;
};

// Body rates [rad/s] and collective thrust [N]: the interface of every stock rate loop.
struct BodyRateSetpoint {
  std::array<double, 3> rate{};
  double collective = 0;
};

using Setpoint = std::variant<RotorThrustSetpoint, BodyRateSetpoint>;

}  // namespace loong::fcu
