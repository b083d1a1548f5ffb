#pragma once
// The MAVLink messages of a PX4 offboard link, with their wire layouts: MAVLink sorts a
// message's base fields by type size (largest first, stable), then appends the MAVLink 2
// extension fields in definition order.
//
//   HEARTBEAT (0)             u32 custom_mode, u8 type, autopilot, base_mode, system_status,
//                             mavlink_version
//   ATTITUDE (30)             u32 time_boot_ms, f32 roll, pitch, yaw, rollspeed, pitchspeed,
//                             yawspeed [rad, rad/s; FRD body, NED world]
//   COMMAND_LONG (76)         f32 param1..7, u16 command, u8 target_system, target_component,
//                             confirmation
//   COMMAND_ACK (77)          u16 command, u8 result | ext: u8 progress, i32 result_param2,
//                             u8 target_system, target_component
//   SET_ATTITUDE_TARGET (82)  u32 time_boot_ms, f32 q[4] (w,x,y,z), body_roll_rate,
//                             body_pitch_rate, body_yaw_rate, thrust (0..1), u8 target_system,
//                             target_component, type_mask | ext: f32 thrust_body[3]
//
// encode_payload() writes the full-length payload (encode_mavlink_frame truncates);
// decode_payload() reads a zero-extended payload (MavlinkFrameView::payload) and returns
// false only if it is shorter than the message (never for a parser's frame).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "fcu/mavlink_frame.hpp"

namespace loong::fcu {

namespace mavlink {
// Enumerations from common.xml / minimal.xml used by the link.
constexpr std::uint8_t kMavTypeQuadrotor = 2;
constexpr std::uint8_t kMavTypeOnboardController = 18;
constexpr std::uint8_t kMavAutopilotInvalid = 8;
constexpr std::uint8_t kMavAutopilotPx4 = 12;
constexpr std::uint8_t kMavModeFlagCustomModeEnabled = 1;
constexpr std::uint8_t kMavModeFlagSafetyArmed = 128;
constexpr std::uint8_t kMavStateActive = 4;
constexpr std::uint16_t kCmdDoSetMode = 176;
constexpr std::uint16_t kCmdComponentArmDisarm = 400;
constexpr float kArmDisarmForceMagic = 21196.0f;  // param2 of 400: force (disarm in flight)
constexpr std::uint8_t kMavResultAccepted = 0;
// SET_ATTITUDE_TARGET type_mask bits: set = ignore that input.
constexpr std::uint8_t kIgnoreRollRate = 1;
constexpr std::uint8_t kIgnorePitchRate = 2;
constexpr std::uint8_t kIgnoreYawRate = 4;
constexpr std::uint8_t kIgnoreThrust = 64;
constexpr std::uint8_t kIgnoreAttitude = 128;
// PX4's custom_mode: main mode in bits 16..23; 6 = offboard.
constexpr std::uint32_t kPx4MainModeOffboard = 6;
}  // namespace mavlink

struct MavHeartbeat {
  static constexpr std::uint32_t kId = 0;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::uint8_t mavlink_version = 3;
  bool operator==(const MavHeartbeat&) const = default;
};

struct MavAttitude {
  static constexpr std::uint32_t kId = 30;
  std::uint32_t time_boot_ms = 0;
  float roll = 0, pitch = 0, yaw = 0;
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  bool operator==(const MavAttitude&) const = default;
};

struct MavCommandLong {
  static constexpr std::uint32_t kId = 76;
  std::array<float, 7> param{};
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;
  bool operator==(const MavCommandLong&) const = default;
};

struct MavCommandAck {
  static constexpr std::uint32_t kId = 77;
  std::uint16_t command = 0;
  std::uint8_t result = 0;
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  bool operator==(const MavCommandAck&) const = default;
};

struct MavSetAttitudeTarget {
  static constexpr std::uint32_t kId = 82;
  std::uint32_t time_boot_ms = 0;
  std::array<float, 4> q{1, 0, 0, 0};
  float body_roll_rate = 0, body_pitch_rate = 0, body_yaw_rate = 0;
  float thrust = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t type_mask = 0;
  std::array<float, 3> thrust_body{};
  bool operator==(const MavSetAttitudeTarget&) const = default;
};

std::size_t encode_payload(const MavHeartbeat& m, std::span<std::uint8_t> out);
std::size_t encode_payload(const MavAttitude& m, std::span<std::uint8_t> out);
std::size_t encode_payload(const MavCommandLong& m, std::span<std::uint8_t> out);
std::size_t encode_payload(const MavCommandAck& m, std::span<std::uint8_t> out);
std::size_t encode_payload(const MavSetAttitudeTarget& m, std::span<std::uint8_t> out);

bool decode_payload(std::span<const std::uint8_t> p, MavHeartbeat& m);
bool decode_payload(std::span<const std::uint8_t> p, MavAttitude& m);
bool decode_payload(std::span<const std::uint8_t> p, MavCommandLong& m);
bool decode_payload(std::span<const std::uint8_t> p, MavCommandAck& m);
bool decode_payload(std::span<const std::uint8_t> p, MavSetAttitudeTarget& m);

// One MAVLink endpoint: its system/component id and the sequence number it stamps on every
// frame it sends (incremented per frame, wrapping at 256).
class MavlinkSender {
 public:
  MavlinkSender(std::uint8_t sysid, std::uint8_t compid) : sysid_(sysid), compid_(compid) {}

  // Encodes `message` into `out`; returns the frame size (0 if `out` is too small).
  template <class Message>
  std::size_t pack(const Message& message, std::span<std::uint8_t> out) {
    std::array<std::uint8_t, kMavlinkMaxPayload> payload{};
    const std::size_t n = encode_payload(message, payload);
    MavlinkHeader h;
    h.seq = seq_;
    h.sysid = sysid_;
    h.compid = compid_;
    h.msgid = Message::kId;
    const std::size_t size = encode_mavlink_frame(h, std::span(payload).first(n), out);
    if (size) ++seq_;
    return size;
  }

  std::uint8_t next_sequence() const { return seq_; }

 private:
  std::uint8_t sysid_, compid_;
  std::uint8_t seq_ = 0;
};

}  // namespace loong::fcu
