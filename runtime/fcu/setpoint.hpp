#pragma once
// The typed setpoints a controller hands to an FCU link, in loong's body frame (x forward,
// y left, z up; rates right-handed about those axes) and SI units.
#include <array>
#include <cstddef>
#include <cstdint>
#include <variant>

namespace loong::fcu {

constexpr std::size_t kMaxRotors = 16;  // as many as an airframe file may list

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

// Which of the two an FCU takes (the variant's index): a property of the FCU behind a link,
// so a controller is built to produce that kind, and the FCU rejects the other.
enum class SetpointKind : std::uint8_t { kRotorThrust = 0, kBodyRate = 1 };

inline SetpointKind kind_of(const Setpoint& s) {
  return static_cast<SetpointKind>(s.index());
}

inline const char* to_string(SetpointKind k) {
  return k == SetpointKind::kRotorThrust ? "rotor thrusts" : "body rates + collective";
}

}  // namespace loong::fcu
