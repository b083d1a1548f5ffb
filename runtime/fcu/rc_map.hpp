#pragma once
// RC channels for Betaflight's MSP receiver (SET_RAW_RC): which channel carries which stick,
// and the conversion from a stick command to channel values in microseconds.
//
// The channel map uses Betaflight's `map` syntax: one letter per channel in channel order,
// A = roll (aileron), E = pitch (elevator), T = throttle, R = yaw (rudder), 1..8 = AUX1..8.
// The default "AETR1234" is Betaflight's default; the FCU applies its own map to MSP frames,
// so this string must equal the FCU's. Channels not named stay at mid (1500), except the arm
// channel (AUX1 by default), which is high (arm_high_us, inside Betaflight's usual ARM range)
// to arm and low (1000) otherwise, and the optional angle-mode channel (AUX2 by default), high
// when the link wants the FCU to level itself (its failsafe) and low otherwise.
//
// Stick values: roll/pitch/yaw deflection d in [-1, 1] goes to 1500 + sign(d) (deadband +
// |d| (500 - deadband)) us (Betaflight's rcCommand before the rate curve is |d| 500 after
// subtracting the deadband, hence this is exact for any deadband); throttle u in [0, 1] goes
// to min_check + u (2000 - min_check) (Betaflight maps min_check..2000 to zero..full
// throttle). Values are rounded to whole microseconds (the wire resolution) and clamped to
// 1000..2000; a non-finite input gives the safe value (centre, throttle 1000).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fcu/msp_messages.hpp"

namespace loong::fcu {

enum class RcFunction : std::uint8_t { kRoll, kPitch, kThrottle, kYaw, kAux1 };

struct StickCommand {
  double roll = 0, pitch = 0, yaw = 0;  // deflection [-1, 1]
  double throttle = 0;                  // [0, 1] after min_check; ignored when throttle_low
  bool throttle_low = true;             // 1000 us: below min_check, as arming requires
  bool arm = false;                     // arm channel high
  bool angle_mode = false;              // angle-mode channel high (the FCU levels itself)
};

struct RcMapConfig {
  std::string map = "AETR1234";
  int aux_arm = 1;                // AUX channel that carries ARM (1..8)
  int aux_angle = 2;              // AUX channel of the FCU's ANGLE mode (1..8), 0: none
  std::size_t channel_count = 8;  // channels sent (<= 18, >= every mapped channel)
  int deadband_us = 0;            // Betaflight `deadband` (roll/pitch) and `yaw_deadband`
  int yaw_deadband_us = 0;
  int min_check_us = 1050;  // Betaflight `min_check`
  int arm_high_us = 1900;   // inside the FCU's ARM mode range
};

class RcMap {
 public:
  // nullopt (and `error` set) for an invalid map: each of A, E, T, R exactly once, digits at
  // most once, the arm AUX channel present, channel_count in range.
  static std::optional<RcMap> make(const RcMapConfig& config, std::string* error = nullptr);

  MspRc channels(const StickCommand& command) const;
  std::size_t channel_of(RcFunction f) const { return index_[static_cast<int>(f)]; }
  std::size_t arm_channel() const { return arm_index_; }
  bool has_angle_channel() const { return has_angle_; }
  std::size_t angle_channel() const { return angle_index_; }
  const RcMapConfig& config() const { return config_; }

 private:
  RcMapConfig config_;
  std::array<std::size_t, 4> index_{};
  std::size_t arm_index_ = 0;
  bool has_angle_ = false;
  std::size_t angle_index_ = 0;
};

}  // namespace loong::fcu
