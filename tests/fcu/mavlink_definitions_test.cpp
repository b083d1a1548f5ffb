// The message definitions against common.xml/minimal.xml: the field lists below are copied in
// the XML's order (names, types, array lengths, extension marker); from them this test derives,
// by the MAVLink spec's rules, the wire order (base fields sorted by type size, stable;
// extensions appended), each field's offset, the lengths and the CRC_EXTRA byte (CRC-16/MCRF4XX
// over "NAME " and, per base field in wire order, "type name " and the array length). Those
// must equal the module's table, the published CRC_EXTRA values, and where the encoder puts
// each field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "fcu/crc.hpp"
#include "fcu/mavlink_frame.hpp"
#include "fcu/mavlink_messages.hpp"

namespace loong::fcu {
namespace {

struct FieldDef {
  std::string type;  // as in the XML (uint8_t_mavlink_version is hashed as uint8_t)
  std::string name;
  int array = 0;  // 0: scalar
  bool extension = false;
};

struct MessageDef {
  std::uint32_t id;
  std::string name;
  std::vector<FieldDef> fields;  // XML order
  int published_crc_extra;
};

std::vector<MessageDef> definitions() {
  return {
      {0,
       "HEARTBEAT",
       {{"uint8_t", "type"},
        {"uint8_t", "autopilot"},
        {"uint8_t", "base_mode"},
        {"uint32_t", "custom_mode"},
        {"uint8_t", "system_status"},
        {"uint8_t_mavlink_version", "mavlink_version"}},
       50},
      {30,
       "ATTITUDE",
       {{"uint32_t", "time_boot_ms"},
        {"float", "roll"},
        {"float", "pitch"},
        {"float", "yaw"},
        {"float", "rollspeed"},
        {"float", "pitchspeed"},
        {"float", "yawspeed"}},
       39},
      {76,
       "COMMAND_LONG",
       {{"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint16_t", "command"},
        {"uint8_t", "confirmation"},
        {"float", "param1"},
        {"float", "param2"},
        {"float", "param3"},
        {"float", "param4"},
        {"float", "param5"},
        {"float", "param6"},
        {"float", "param7"}},
       152},
      {77,
       "COMMAND_ACK",
       {{"uint16_t", "command"},
        {"uint8_t", "result"},
        {"uint8_t", "progress", 0, true},
        {"int32_t", "result_param2", 0, true},
        {"uint8_t", "target_system", 0, true},
        {"uint8_t", "target_component", 0, true}},
       143},
      {82,
       "SET_ATTITUDE_TARGET",
       {{"uint32_t", "time_boot_ms"},
        {"uint8_t", "target_system"},
        {"uint8_t", "target_component"},
        {"uint8_t", "type_mask"},
        {"float", "q", 4},
        {"float", "body_roll_rate"},
        {"float", "body_pitch_rate"},
        {"float", "body_yaw_rate"},
        {"float", "thrust"},
        {"float", "thrust_body", 3, true}},
       49},
  };
}

std::string hashed_type(const std::string& t) {
  return t == "uint8_t_mavlink_version" ? "uint8_t" : t;
}

int type_size(const std::string& t) {
  const std::string h = hashed_type(t);
  if (h == "uint8_t" || h == "int8_t" || h == "char") return 1;
  if (h == "uint16_t" || h == "int16_t") return 2;
  if (h == "uint32_t" || h == "int32_t" || h == "float") return 4;
  return 8;
}

std::vector<FieldDef> wire_order(const MessageDef& m) {
  std::vector<FieldDef> base, ext;
  for (const auto& f : m.fields) (f.extension ? ext : base).push_back(f);
  std::stable_sort(base.begin(), base.end(), [](const FieldDef& a, const FieldDef& b) {
    return type_size(a.type) > type_size(b.type);
  });
  base.insert(base.end(), ext.begin(), ext.end());
  return base;
}

std::uint8_t crc_extra(const MessageDef& m) {
  std::uint16_t crc = kCrc16Mcrf4xxInit;
  const auto add = [&](const std::string& s) {
    crc = crc16_mcrf4xx(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), crc);
  };
  add(m.name + " ");
  for (const auto& f : wire_order(m)) {
    if (f.extension) break;
    add(hashed_type(f.type) + " ");
    add(f.name + " ");
    if (f.array) crc = crc16_mcrf4xx_update(crc, static_cast<std::uint8_t>(f.array));
  }
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

int length(const MessageDef& m, bool with_extensions) {
  int n = 0;
  for (const auto& f : m.fields) {
    if (f.extension && !with_extensions) continue;
    n += type_size(f.type) * std::max(f.array, 1);
  }
  return n;
}

TEST(MavlinkDefinitions, CrcExtraFromFieldListsMatchesPublishedAndTable) {
  for (const auto& m : definitions()) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(crc_extra(m), m.published_crc_extra);
    const MavlinkMessageInfo* info = mavlink_message_info(m.id);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->crc_extra, m.published_crc_extra);
    EXPECT_EQ(info->name, m.name);
    EXPECT_EQ(info->base_length, length(m, false));
    EXPECT_EQ(info->full_length, length(m, true));
  }
  EXPECT_EQ(mavlink_message_info(1), nullptr);
}

// Offset of a field in the wire order.
int offset_of(const MessageDef& m, const std::string& name) {
  int off = 0;
  for (const auto& f : wire_order(m)) {
    if (f.name == name) return off;
    off += type_size(f.type) * std::max(f.array, 1);
  }
  return -1;
}

const MessageDef& def(std::uint32_t id) {
  static const auto defs = definitions();
  for (const auto& d : defs) {
    if (d.id == id) return d;
  }
  throw std::runtime_error("no definition");
}

template <class T>
T read_at(const std::vector<std::uint8_t>& p, int offset) {
  T v;
  std::memcpy(&v, p.data() + offset, sizeof(T));  // x86-64 is little-endian like the wire
  return v;
}

template <class M>
std::vector<std::uint8_t> payload(const M& m) {
  std::vector<std::uint8_t> p(kMavlinkMaxPayload);
  p.resize(encode_payload(m, p));
  return p;
}

TEST(MavlinkDefinitions, EncoderPutsEveryFieldAtItsSpecOffset) {
  {
    MavHeartbeat h{0x01020304, 5, 6, 7, 8, 9};
    const auto p = payload(h);
    const auto& d = def(0);
    ASSERT_EQ(static_cast<int>(p.size()), length(d, true));
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "custom_mode")), 0x01020304u);
    EXPECT_EQ(p[offset_of(d, "type")], 5);
    EXPECT_EQ(p[offset_of(d, "autopilot")], 6);
    EXPECT_EQ(p[offset_of(d, "base_mode")], 7);
    EXPECT_EQ(p[offset_of(d, "system_status")], 8);
    EXPECT_EQ(p[offset_of(d, "mavlink_version")], 9);
  }
  {
    MavAttitude a{77, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f, 6.5f};
    const auto p = payload(a);
    const auto& d = def(30);
    ASSERT_EQ(static_cast<int>(p.size()), length(d, true));
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "time_boot_ms")), 77u);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "roll")), 1.5f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "yaw")), 3.5f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "yawspeed")), 6.5f);
  }
  {
    MavCommandLong c;
    for (int i = 0; i < 7; ++i)
      c.param[static_cast<std::size_t>(i)] = 10.0f + static_cast<float>(i);
    c.command = 400;
    c.target_system = 1;
    c.target_component = 2;
    c.confirmation = 3;
    const auto p = payload(c);
    const auto& d = def(76);
    ASSERT_EQ(static_cast<int>(p.size()), length(d, true));
    EXPECT_EQ(read_at<float>(p, offset_of(d, "param1")), 10.0f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "param7")), 16.0f);
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "command")), 400);
    EXPECT_EQ(p[offset_of(d, "target_system")], 1);
    EXPECT_EQ(p[offset_of(d, "target_component")], 2);
    EXPECT_EQ(p[offset_of(d, "confirmation")], 3);
  }
  {
    MavCommandAck a{400, 4, 50, -7, 9, 10};
    const auto p = payload(a);
    const auto& d = def(77);
    ASSERT_EQ(static_cast<int>(p.size()), length(d, true));
    EXPECT_EQ(read_at<std::uint16_t>(p, offset_of(d, "command")), 400);
    EXPECT_EQ(p[offset_of(d, "result")], 4);
    EXPECT_EQ(p[offset_of(d, "progress")], 50);
    EXPECT_EQ(read_at<std::int32_t>(p, offset_of(d, "result_param2")), -7);
    EXPECT_EQ(p[offset_of(d, "target_system")], 9);
    EXPECT_EQ(p[offset_of(d, "target_component")], 10);
  }
  {
    MavSetAttitudeTarget s;
    s.time_boot_ms = 1234;
    s.q = {0.5f, -0.5f, 0.25f, -0.25f};
    s.body_roll_rate = 1.f;
    s.body_pitch_rate = 2.f;
    s.body_yaw_rate = 3.f;
    s.thrust = 0.6f;
    s.target_system = 1;
    s.target_component = 1;
    s.type_mask = mavlink::kIgnoreAttitude;
    s.thrust_body = {0.1f, 0.2f, 0.3f};
    const auto p = payload(s);
    const auto& d = def(82);
    ASSERT_EQ(static_cast<int>(p.size()), length(d, true));
    EXPECT_EQ(read_at<std::uint32_t>(p, offset_of(d, "time_boot_ms")), 1234u);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "q")), 0.5f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "q") + 12), -0.25f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "body_roll_rate")), 1.f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "body_yaw_rate")), 3.f);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "thrust")), 0.6f);
    EXPECT_EQ(p[offset_of(d, "type_mask")], mavlink::kIgnoreAttitude);
    EXPECT_EQ(read_at<float>(p, offset_of(d, "thrust_body") + 8), 0.3f);
  }
}

}  // namespace
}  // namespace loong::fcu
