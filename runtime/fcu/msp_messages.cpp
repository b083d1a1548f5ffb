#include "fcu/msp_messages.hpp"

#include "fcu/byte_io.hpp"

namespace loong::fcu {
namespace {

std::size_t finish(const ByteWriter& w) {
  return w.overflow() ? 0 : w.size();
}

}  // namespace

std::size_t encode_api_version(const MspApiVersion& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(m.protocol);
  w.u8(m.major);
  w.u8(m.minor);
  return finish(w);
}

bool decode_api_version(std::span<const std::uint8_t> payload, MspApiVersion& m) {
  ByteReader r(payload);
  MspApiVersion v;
  v.protocol = r.u8();
  v.major = r.u8();
  v.minor = r.u8();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_status(const MspStatus& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u16(m.cycle_time_us);
  w.u16(m.i2c_errors);
  w.u16(m.sensors);
  w.u32(m.mode_flags);
  w.u8(m.pid_profile);
  if (m.has_extended) {
    w.u16(m.system_load);
    w.u16(m.gyro_cycle_time);
    w.u8(0);  // no flight-mode flag bytes beyond the first 32 boxes
    w.u8(m.arming_disable_count);
    w.u32(m.arming_disable_flags);
    w.u8(m.config_state);
  }
  return finish(w);
}

bool decode_status(std::span<const std::uint8_t> payload, MspStatus& m) {
  constexpr std::size_t kBase = 11;
  if (payload.size() < kBase) return false;
  ByteReader r(payload);
  MspStatus s;
  s.cycle_time_us = r.u16();
  s.i2c_errors = r.u16();
  s.sensors = r.u16();
  s.mode_flags = r.u32();
  s.pid_profile = r.u8();
  if (r.remaining() > 0) {
    s.system_load = r.u16();
    s.gyro_cycle_time = r.u16();
    const std::uint8_t extra_flag_bytes = r.u8() & 0x0F;
    for (std::uint8_t i = 0; i < extra_flag_bytes; ++i) r.u8();
    s.arming_disable_count = r.u8();
    s.arming_disable_flags = r.u32();
    s.config_state = r.u8();
    // A truncated tail is a malformed extension, not a short base message: keep the base.
    s.has_extended = !r.underflow();
    if (!s.has_extended) {
      s.system_load = s.gyro_cycle_time = 0;
      s.arming_disable_count = s.config_state = 0;
      s.arming_disable_flags = 0;
    }
  }
  m = s;
  return true;
}

std::size_t encode_raw_imu(const MspRawImu& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  for (auto v : m.acc) w.i16(v);
  for (auto v : m.gyro) w.i16(v);
  for (auto v : m.mag) w.i16(v);
  return finish(w);
}

bool decode_raw_imu(std::span<const std::uint8_t> payload, MspRawImu& m) {
  ByteReader r(payload);
  MspRawImu v;
  for (auto& x : v.acc) x = r.i16();
  for (auto& x : v.gyro) x = r.i16();
  for (auto& x : v.mag) x = r.i16();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_rc_channels(const MspRc& m, std::span<std::uint8_t> out) {
  if (m.count > msp::kMaxRcChannels) return 0;
  ByteWriter w(out);
  for (std::size_t i = 0; i < m.count; ++i) w.u16(m.channels[i]);
  return finish(w);
}

bool decode_rc_channels(std::span<const std::uint8_t> payload, MspRc& m) {
  // An odd byte count or more than 18 channels is not a channel list (Betaflight answers such
  // a SET_RAW_RC with an error reply).
  if (payload.size() % 2 != 0 || payload.size() / 2 > msp::kMaxRcChannels) return false;
  ByteReader r(payload);
  MspRc v;
  v.count = payload.size() / 2;
  for (std::size_t i = 0; i < v.count; ++i) v.channels[i] = r.u16();
  m = v;
  return true;
}

std::size_t encode_attitude(const MspAttitude& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.i16(m.roll_decideg);
  w.i16(m.pitch_decideg);
  w.i16(m.yaw_deg);
  return finish(w);
}

bool decode_attitude(std::span<const std::uint8_t> payload, MspAttitude& m) {
  ByteReader r(payload);
  MspAttitude v;
  v.roll_decideg = r.i16();
  v.pitch_decideg = r.i16();
  v.yaw_deg = r.i16();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_set_motor(const MspMotors& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  for (auto v : m.values) w.u16(v);
  return finish(w);
}

bool decode_set_motor(std::span<const std::uint8_t> payload, MspMotors& m) {
  ByteReader r(payload);
  MspMotors v;
  for (auto& x : v.values) x = r.u16();
  if (r.underflow()) return false;
  m = v;
  return true;
}

}  // namespace loong::fcu
