#pragma once
// The MSP messages the FCU link uses, with Betaflight's payload layouts (all little-endian):
//
//   API_VERSION (1)    reply: u8 protocol version, u8 API major, u8 API minor; request empty
//   STATUS (101)       reply: u16 cycle time [us], u16 i2c errors, u16 sensor bits,
//                      u32 flight-mode flags (bit 0 = ARM: the ARM box is always first),
//                      u8 PID profile; Betaflight 4 appends u16 system load [%], u16 gyro cycle
//                      time, u8 count + that many extra flag bytes, u8 arming-disable flag count,
//                      u32 arming-disable flags, u8 config-state flags. Only the first 11 bytes
//                      are required; the rest is decoded when present.
//   RAW_IMU (102)      reply: i16 acc[3] (raw, firmware scaled), i16 gyro[3] [deg/s],
//                      i16 mag[3] (raw)
//   RC (105)           reply: u16 channel[n] [us], n <= 18
//   ATTITUDE (108)     reply: i16 roll [0.1 deg], i16 pitch [0.1 deg], i16 yaw [deg]
//   SET_RAW_RC (200)   request: u16 channel[n] [us], n <= 18 (the FCU's MSP receiver; the
//                      reply is an empty acknowledgement)
//   SET_MOTOR (214)    request: u16 motor[8] (Betaflight's motor-test values, 1000..2000; the
//                      firmware applies them only while disarmed)
//
// encode_*() write the payload into a caller buffer and return its size (0: buffer too small
// or too many channels); decode_*() return false for a payload too short for the message
// (trailing bytes of a newer firmware are ignored).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace loong::fcu {

namespace msp {
constexpr std::uint16_t kApiVersion = 1;
constexpr std::uint16_t kStatus = 101;
constexpr std::uint16_t kRawImu = 102;
constexpr std::uint16_t kRc = 105;
constexpr std::uint16_t kAttitude = 108;
constexpr std::uint16_t kSetRawRc = 200;
constexpr std::uint16_t kSetMotor = 214;
constexpr std::size_t kMaxRcChannels = 18;  // Betaflight's MAX_SUPPORTED_RC_CHANNEL_COUNT
constexpr std::size_t kMotorCount = 8;      // Betaflight's MAX_SUPPORTED_MOTORS
constexpr std::uint32_t kModeArm = 1u << 0;
}  // namespace msp

struct MspApiVersion {
  std::uint8_t protocol = 0;
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  bool operator==(const MspApiVersion&) const = default;
};

struct MspStatus {
  std::uint16_t cycle_time_us = 0;
  std::uint16_t i2c_errors = 0;
  std::uint16_t sensors = 0;
  std::uint32_t mode_flags = 0;
  std::uint8_t pid_profile = 0;
  // Betaflight 4 tail; has_extended is false when a firmware sent only the first 11 bytes.
  bool has_extended = false;
  std::uint16_t system_load = 0;
  std::uint16_t gyro_cycle_time = 0;
  std::uint8_t arming_disable_count = 0;
  std::uint32_t arming_disable_flags = 0;
  std::uint8_t config_state = 0;
  bool armed() const { return (mode_flags & msp::kModeArm) != 0; }
  bool operator==(const MspStatus&) const = default;
};

struct MspRawImu {
  std::array<std::int16_t, 3> acc{};
  std::array<std::int16_t, 3> gyro{};  // deg/s
  std::array<std::int16_t, 3> mag{};
  bool operator==(const MspRawImu&) const = default;
};

struct MspRc {
  std::array<std::uint16_t, msp::kMaxRcChannels> channels{};
  std::size_t count = 0;
  bool operator==(const MspRc&) const = default;
};

struct MspAttitude {
  std::int16_t roll_decideg = 0;
  std::int16_t pitch_decideg = 0;
  std::int16_t yaw_deg = 0;
  bool operator==(const MspAttitude&) const = default;
};

struct MspMotors {
  std::array<std::uint16_t, msp::kMotorCount> values{};
  bool operator==(const MspMotors&) const = default;
};

std::size_t encode_api_version(const MspApiVersion& m, std::span<std::uint8_t> out);
bool decode_api_version(std::span<const std::uint8_t> payload, MspApiVersion& m);

std::size_t encode_status(const MspStatus& m, std::span<std::uint8_t> out);
bool decode_status(std::span<const std::uint8_t> payload, MspStatus& m);

std::size_t encode_raw_imu(const MspRawImu& m, std::span<std::uint8_t> out);
bool decode_raw_imu(std::span<const std::uint8_t> payload, MspRawImu& m);

// RC (105) and SET_RAW_RC (200) share the channel-list layout.
std::size_t encode_rc_channels(const MspRc& m, std::span<std::uint8_t> out);
bool decode_rc_channels(std::span<const std::uint8_t> payload, MspRc& m);

std::size_t encode_attitude(const MspAttitude& m, std::span<std::uint8_t> out);
bool decode_attitude(std::span<const std::uint8_t> payload, MspAttitude& m);

std::size_t encode_set_motor(const MspMotors& m, std::span<std::uint8_t> out);
bool decode_set_motor(std::span<const std::uint8_t> payload, MspMotors& m);

}  // namespace loong::fcu
