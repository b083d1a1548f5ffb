// MAVLink 2 framing: known-answer frames, trailing-zero truncation, decode(encode(x)) = x on
// seeded random messages, and the parser under every truncation and single-bit flip.
#include "fcu/mavlink_frame.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fcu/crc.hpp"
#include "fcu/mavlink_messages.hpp"
#include "fcu_test_util.hpp"

namespace loong::fcu {
namespace {

using test::Bytes;
using test::bytes;
using test::hex;

Bytes from_hex(const std::string& s) {
  Bytes b;
  for (std::size_t i = 0; i + 1 < s.size(); i += 2) {
    b.push_back(static_cast<std::uint8_t>(std::stoi(s.substr(i, 2), nullptr, 16)));
  }
  return b;
}

template <class M>
Bytes frame_of(const M& m, std::uint8_t seq, std::uint8_t sysid, std::uint8_t compid) {
  MavlinkSender sender(sysid, compid);
  for (int i = 0; i < seq; ++i) {
    Bytes scratch(kMavlinkMaxFrameSize);
    sender.pack(MavHeartbeat{}, scratch);
  }
  Bytes out(kMavlinkMaxFrameSize);
  out.resize(sender.pack(m, out));
  return out;
}

std::vector<MavlinkFrameView> parse_into(MavlinkParser& p, const Bytes& in,
                                         std::vector<Bytes>* payloads = nullptr) {
  std::vector<MavlinkFrameView> out;
  p.feed(in, [&](const MavlinkFrameView& f) {
    out.push_back(f);
    if (payloads) payloads->emplace_back(f.payload.begin(), f.payload.end());
  });
  return out;
}

// Header and payload bytes follow from the layout by hand (custom_mode 6 << 16 = PX4 offboard,
// type 2 quadrotor, autopilot 12 PX4, base_mode 0x81 armed + custom, state 4 active, version
// 3); the CRC bytes a0 37 are the ones the npm node-mavlink 2.3.0 serialiser produced for the
// same message (the live comparison is in mavlink_oracle_test.cpp).
TEST(MavlinkFrame, HeartbeatKnownAnswer) {
  MavHeartbeat h;
  h.custom_mode = mavlink::kPx4MainModeOffboard << 16;
  h.type = mavlink::kMavTypeQuadrotor;
  h.autopilot = mavlink::kMavAutopilotPx4;
  h.base_mode = mavlink::kMavModeFlagSafetyArmed | mavlink::kMavModeFlagCustomModeEnabled;
  h.system_status = mavlink::kMavStateActive;
  h.mavlink_version = 3;
  EXPECT_EQ(hex(frame_of(h, 5, 1, 1)), hex(from_hex("fd09000005010100000000000600020c810403a037")));
}

// SET_ATTITUDE_TARGET: rates 0.25, -0.5, 1.0 rad/s, thrust 0.5, attitude ignored (type_mask
// 128). thrust_body (extension) is zero, so the 51-byte payload goes out as its 39 base bytes.
TEST(MavlinkFrame, SetAttitudeTargetKnownAnswerAndTruncation) {
  MavSetAttitudeTarget s;
  s.time_boot_ms = 1000;
  s.q = {1, 0, 0, 0};
  s.body_roll_rate = 0.25f;
  s.body_pitch_rate = -0.5f;
  s.body_yaw_rate = 1.0f;
  s.thrust = 0.5f;
  s.target_system = 1;
  s.target_component = 1;
  s.type_mask = mavlink::kIgnoreAttitude;
  const Bytes f = frame_of(s, 42, 255, 190);
  EXPECT_EQ(f[1], 39);
  EXPECT_EQ(hex(f), hex(from_hex("fd2700002affbe520000e80300000000803f00000000000000000000000000"
                                 "00803e000000bf0000803f0000003f010180bd85")));
}

// COMMAND_LONG arm: confirmation 0 is the last byte and is truncated (33 -> 32).
TEST(MavlinkFrame, CommandLongArmKnownAnswer) {
  MavCommandLong c;
  c.param[0] = 1;
  c.command = mavlink::kCmdComponentArmDisarm;
  c.target_system = 1;
  c.target_component = 1;
  const Bytes f = frame_of(c, 0, 255, 190);
  EXPECT_EQ(f[1], 32);
  EXPECT_EQ(hex(f), hex(from_hex("fd20000000ffbe4c00000000803f0000000000000000000000000000"
                                 "00000000000000000000900101019e4e")));
}

TEST(MavlinkFrame, AllZeroPayloadKeepsOneByteAndZeroLengthIsAccepted) {
  const Bytes f = frame_of(MavHeartbeat{0, 0, 0, 0, 0, 0}, 0, 1, 1);
  EXPECT_EQ(f[1], 1);  // the first payload byte is never truncated
  MavlinkParser p;
  auto frames = parse_into(p, f);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].payload.size(), 9u);
  // node-mavlink truncates an all-zero payload to length 0; such a frame is still valid.
  frames = parse_into(p, from_hex("fd0000000001010000007981"));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].wire_length, 0);
  MavHeartbeat h{1, 1, 1, 1, 1, 1};
  ASSERT_TRUE(decode_payload(frames[0].payload, h));
  EXPECT_EQ(h, (MavHeartbeat{0, 0, 0, 0, 0, 0}));
}

TEST(MavlinkFrame, EncoderRejectsUnknownIdAndBadArguments) {
  Bytes out(kMavlinkMaxFrameSize);
  MavlinkHeader h;
  h.msgid = 1;  // SYS_STATUS: not in the table
  EXPECT_EQ(encode_mavlink_frame(h, bytes({1}), out), 0u);
  h.msgid = 0;
  h.incompat_flags = kMavlinkIncompatSigned;
  EXPECT_EQ(encode_mavlink_frame(h, bytes({1}), out), 0u);
  h.incompat_flags = 0;
  Bytes tiny(12);
  EXPECT_EQ(encode_mavlink_frame(h, bytes({1, 2}), tiny), 0u);
}

TEST(MavlinkFrame, RandomMessagesRoundTrip) {
  std::mt19937 rng(82);
  std::uniform_real_distribution<float> f(-10.f, 10.f);
  std::uniform_int_distribution<int> b(0, 255);
  const auto u8 = [&] { return static_cast<std::uint8_t>(b(rng)); };
  const auto u32 = [&] {
    return static_cast<std::uint32_t>(b(rng)) << 24 | static_cast<std::uint32_t>(b(rng)) << 8;
  };
  MavlinkSender sender(7, 9);
  MavlinkParser parser;
  Bytes buf(kMavlinkMaxFrameSize);
  for (int trial = 0; trial < 300; ++trial) {
    MavHeartbeat hb{u32(), u8(), u8(), u8(), u8(), u8()};
    MavAttitude at{u32(), f(rng), f(rng), f(rng), f(rng), f(rng), f(rng)};
    MavCommandLong cl;
    for (float& x : cl.param) x = f(rng);
    cl.command = static_cast<std::uint16_t>(b(rng) * 256 + b(rng));
    cl.target_system = u8();
    cl.target_component = u8();
    cl.confirmation = trial % 3 == 0 ? 0 : u8();
    MavCommandAck ack{static_cast<std::uint16_t>(b(rng)),   u8(), u8(),
                      static_cast<std::int32_t>(u32()) - 5, u8(), u8()};
    if (trial % 2) ack.progress = ack.result_param2 = ack.target_system = ack.target_component = 0;
    MavSetAttitudeTarget st;
    st.time_boot_ms = u32();
    for (float& x : st.q) x = f(rng);
    st.body_roll_rate = f(rng);
    st.body_pitch_rate = f(rng);
    st.body_yaw_rate = f(rng);
    st.thrust = f(rng);
    st.target_system = u8();
    st.target_component = u8();
    st.type_mask = u8();
    if (trial % 2) st.thrust_body = {f(rng), f(rng), f(rng)};

    Bytes stream;
    const auto add = [&](std::size_t n) {
      ASSERT_GT(n, 0u);
      stream.insert(stream.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    };
    add(sender.pack(hb, buf));
    add(sender.pack(at, buf));
    add(sender.pack(cl, buf));
    add(sender.pack(ack, buf));
    add(sender.pack(st, buf));
    std::vector<Bytes> payloads;
    const auto frames = parse_into(parser, stream, &payloads);
    ASSERT_EQ(frames.size(), 5u);
    MavHeartbeat hb2;
    MavAttitude at2;
    MavCommandLong cl2;
    MavCommandAck ack2;
    MavSetAttitudeTarget st2;
    ASSERT_TRUE(decode_payload(payloads[0], hb2));
    ASSERT_TRUE(decode_payload(payloads[1], at2));
    ASSERT_TRUE(decode_payload(payloads[2], cl2));
    ASSERT_TRUE(decode_payload(payloads[3], ack2));
    ASSERT_TRUE(decode_payload(payloads[4], st2));
    EXPECT_EQ(hb, hb2);
    EXPECT_EQ(at, at2);
    EXPECT_EQ(cl, cl2);
    EXPECT_EQ(ack, ack2);
    EXPECT_EQ(st, st2);
    EXPECT_EQ(frames[4].header.msgid, 82u);
    EXPECT_EQ(frames[4].header.sysid, 7);
    EXPECT_EQ(frames[4].header.compid, 9);
    EXPECT_EQ(frames[4].header.seq, static_cast<std::uint8_t>(trial * 5 + 4));
  }
  EXPECT_EQ(parser.counters().frames, 1500u);
  EXPECT_EQ(parser.counters().sequence_gaps, 0u);
  EXPECT_EQ(parser.counters().crc_errors, 0u);
}

Bytes sample_attitude_frame() {
  MavAttitude a{123456, 0.1f, -0.2f, 3.0f, 0.01f, 0.02f, -0.03f};
  return frame_of(a, 3, 1, 1);
}

TEST(MavlinkFrame, EveryTruncationAndBitFlipIsRejectedAndTheNextFrameRecovered) {
  const Bytes next = frame_of(MavHeartbeat{1, 2, 3, 4, 5, 3}, 9, 1, 1);
  const std::vector<Bytes> samples = {
      sample_attitude_frame(),
      frame_of(MavCommandAck{400, 0, 0, 0, 0, 0}, 1, 1, 1),
  };
  for (const Bytes& f : samples) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      Bytes stream(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(k));
      stream.insert(stream.end(), next.begin(), next.end());
      stream.insert(stream.end(), kMavlinkMaxFrameSize, 0x00);
      MavlinkParser p;
      const auto frames = parse_into(p, stream);
      ASSERT_EQ(frames.size(), 1u) << hex(f) << " cut at " << k;
      EXPECT_EQ(frames[0].header.seq, 9) << hex(f) << " cut at " << k;
    }
    for (std::size_t i = 0; i < f.size() * 8; ++i) {
      Bytes stream = f;
      stream[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
      stream.insert(stream.end(), next.begin(), next.end());
      stream.insert(stream.end(), kMavlinkMaxFrameSize, 0x00);
      MavlinkParser p;
      const auto frames = parse_into(p, stream);
      ASSERT_EQ(frames.size(), 1u) << hex(f) << " bit " << i;
      EXPECT_EQ(frames[0].header.seq, 9) << hex(f) << " bit " << i;
    }
  }
}

TEST(MavlinkFrame, CountersForUnknownIdBadFlagsCrcAndSequenceGaps) {
  MavlinkParser p;
  Bytes f = sample_attitude_frame();
  Bytes unknown = f;
  unknown[7] = 1;  // SYS_STATUS: no CRC_EXTRA known
  Bytes bad_flags = f;
  bad_flags[2] = 0x02;
  Bytes bad_crc = f;
  bad_crc[12] ^= 0x40;
  Bytes stream;
  for (const Bytes* b : {&unknown, &bad_flags, &bad_crc, &f}) {
    stream.insert(stream.end(), b->begin(), b->end());
  }
  const Bytes later = frame_of(MavHeartbeat{}, 7, 1, 1);  // seq 3 -> 7: three lost
  stream.insert(stream.end(), later.begin(), later.end());
  const auto frames = parse_into(p, stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(p.counters().unknown_messages, 1u);
  EXPECT_EQ(p.counters().bad_incompat_flags, 1u);
  EXPECT_EQ(p.counters().crc_errors, 1u);
  EXPECT_EQ(p.counters().sequence_gaps, 3u);
}

TEST(MavlinkFrame, SignedFrameIsAcceptedWithSignatureSkipped) {
  Bytes f = sample_attitude_frame();
  // A signed frame: incompat flag 0x01 (covered by the CRC, so recompute it) + 13 bytes.
  f[2] = kMavlinkIncompatSigned;
  const std::size_t n = f[1];
  std::uint16_t crc = crc16_mcrf4xx(std::span(f).subspan(1, kMavlinkHeaderSize - 1 + n));
  crc = crc16_mcrf4xx_update(crc, mavlink_message_info(30)->crc_extra);
  f[kMavlinkHeaderSize + n] = static_cast<std::uint8_t>(crc & 0xFF);
  f[kMavlinkHeaderSize + n + 1] = static_cast<std::uint8_t>(crc >> 8);
  f.insert(f.end(), 13, 0xAB);
  const Bytes next = frame_of(MavHeartbeat{}, 4, 1, 1);
  f.insert(f.end(), next.begin(), next.end());
  MavlinkParser p;
  const auto frames = parse_into(p, f);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0].is_signed);
  EXPECT_EQ(frames[1].header.msgid, 0u);
}

TEST(MavlinkFrame, RandomBytesNeverCrash) {
  std::mt19937 rng(30);
  std::uniform_int_distribution<int> b(0, 255);
  MavlinkParser p;
  Bytes noise(200000);
  for (auto& x : noise) x = static_cast<std::uint8_t>(b(rng) < 16 ? 0xFD : b(rng));
  std::size_t frames = 0;
  p.feed(noise, [&](const MavlinkFrameView&) { ++frames; });
  EXPECT_LT(frames, 5u);  // a random 16-bit CRC passes about once in 65536 candidates
  EXPECT_GT(
      p.counters().unknown_messages + p.counters().crc_errors + p.counters().bad_incompat_flags,
      1000u);
}

}  // namespace
}  // namespace loong::fcu
