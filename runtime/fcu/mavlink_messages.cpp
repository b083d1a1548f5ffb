#include "fcu/mavlink_messages.hpp"

#include "fcu/byte_io.hpp"

namespace loong::fcu {
namespace {

std::size_t finish(const ByteWriter& w) {
  return w.overflow() ? 0 : w.size();
}

}  // namespace

std::size_t encode_payload(const MavHeartbeat& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.custom_mode);
  w.u8(m.type);
  w.u8(m.autopilot);
  w.u8(m.base_mode);
  w.u8(m.system_status);
  w.u8(m.mavlink_version);
  return finish(w);
}

bool decode_payload(std::span<const std::uint8_t> p, MavHeartbeat& m) {
  ByteReader r(p);
  MavHeartbeat v;
  v.custom_mode = r.u32();
  v.type = r.u8();
  v.autopilot = r.u8();
  v.base_mode = r.u8();
  v.system_status = r.u8();
  v.mavlink_version = r.u8();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_payload(const MavAttitude& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.time_boot_ms);
  for (float f : {m.roll, m.pitch, m.yaw, m.rollspeed, m.pitchspeed, m.yawspeed}) w.f32(f);
  return finish(w);
}

bool decode_payload(std::span<const std::uint8_t> p, MavAttitude& m) {
  ByteReader r(p);
  MavAttitude v;
  v.time_boot_ms = r.u32();
  v.roll = r.f32();
  v.pitch = r.f32();
  v.yaw = r.f32();
  v.rollspeed = r.f32();
  v.pitchspeed = r.f32();
  v.yawspeed = r.f32();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_payload(const MavCommandLong& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  for (float f : m.param) w.f32(f);
  w.u16(m.command);
  w.u8(m.target_system);
  w.u8(m.target_component);
  w.u8(m.confirmation);
  return finish(w);
}

bool decode_payload(std::span<const std::uint8_t> p, MavCommandLong& m) {
  ByteReader r(p);
  MavCommandLong v;
  for (float& f : v.param) f = r.f32();
  v.command = r.u16();
  v.target_system = r.u8();
  v.target_component = r.u8();
  v.confirmation = r.u8();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_payload(const MavCommandAck& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u16(m.command);
  w.u8(m.result);
  w.u8(m.progress);
  w.i32(m.result_param2);
  w.u8(m.target_system);
  w.u8(m.target_component);
  return finish(w);
}

bool decode_payload(std::span<const std::uint8_t> p, MavCommandAck& m) {
  ByteReader r(p);
  MavCommandAck v;
  v.command = r.u16();
  v.result = r.u8();
  v.progress = r.u8();
  v.result_param2 = r.i32();
  v.target_system = r.u8();
  v.target_component = r.u8();
  if (r.underflow()) return false;
  m = v;
  return true;
}

std::size_t encode_payload(const MavSetAttitudeTarget& m, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u32(m.time_boot_ms);
  for (float f : m.q) w.f32(f);
  w.f32(m.body_roll_rate);
  w.f32(m.body_pitch_rate);
  w.f32(m.body_yaw_rate);
  w.f32(m.thrust);
  w.u8(m.target_system);
  w.u8(m.target_component);
  w.u8(m.type_mask);
  for (float f : m.thrust_body) w.f32(f);
  return finish(w);
}

bool decode_payload(std::span<const std::uint8_t> p, MavSetAttitudeTarget& m) {
  ByteReader r(p);
  MavSetAttitudeTarget v;
  v.time_boot_ms = r.u32();
  for (float& f : v.q) f = r.f32();
  v.body_roll_rate = r.f32();
  v.body_pitch_rate = r.f32();
  v.body_yaw_rate = r.f32();
  v.thrust = r.f32();
  v.target_system = r.u8();
  v.target_component = r.u8();
  v.type_mask = r.u8();
  for (float& f : v.thrust_body) f = r.f32();
  if (r.underflow()) return false;
  m = v;
  return true;
}

}  // namespace loong::fcu
