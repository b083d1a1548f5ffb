// MSP payloads: Betaflight's documented layouts byte by byte, and decode(encode(x)) = x on
// seeded random messages.
#include "fcu/msp_messages.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fcu_test_util.hpp"

namespace loong::fcu {
namespace {

using test::Bytes;
using test::bytes;
using test::hex;

template <class M, class Enc>
Bytes payload_of(const M& m, Enc enc) {
  Bytes out(64);
  out.resize(enc(m, std::span<std::uint8_t>(out)));
  return out;
}

TEST(MspMessages, StatusBaseLayoutAndArmBit) {
  // u16 cycle 125 us, u16 i2c 0, u16 sensors 0x0021 (acc, gyro), u32 flags 0x00000005 (ARM,
  // box 2), u8 profile 1.
  const Bytes p = bytes({0x7d, 0x00, 0x00, 0x00, 0x21, 0x00, 0x05, 0x00, 0x00, 0x00, 0x01});
  MspStatus s;
  ASSERT_TRUE(decode_status(p, s));
  EXPECT_EQ(s.cycle_time_us, 125);
  EXPECT_EQ(s.sensors, 0x21);
  EXPECT_EQ(s.mode_flags, 5u);
  EXPECT_EQ(s.pid_profile, 1);
  EXPECT_TRUE(s.armed());
  EXPECT_FALSE(s.has_extended);
  EXPECT_EQ(hex(payload_of(s, encode_status)), hex(p));
  EXPECT_FALSE(decode_status(Bytes(p.begin(), p.end() - 1), s));
}

TEST(MspMessages, StatusBetaflight4Tail) {
  // Base + u16 load 17 %, u16 gyro cycle 0, u8 0 extra flag bytes, u8 26 arming-disable flags,
  // u32 0x00040000 (one disable reason), u8 config state 0.
  const Bytes p = bytes({0x7d, 0x00, 0x00, 0x00, 0x21, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                         0x11, 0x00, 0x00, 0x00, 0x00, 0x1a, 0x00, 0x00, 0x04, 0x00, 0x00});
  MspStatus s;
  ASSERT_TRUE(decode_status(p, s));
  EXPECT_TRUE(s.has_extended);
  EXPECT_FALSE(s.armed());
  EXPECT_EQ(s.system_load, 17);
  EXPECT_EQ(s.arming_disable_count, 26);
  EXPECT_EQ(s.arming_disable_flags, 0x00040000u);
  EXPECT_EQ(hex(payload_of(s, encode_status)), hex(p));
}

TEST(MspMessages, StatusSkipsExtraFlightModeBytes) {
  Bytes p = bytes({0x7d, 0x00, 0x00, 0x00, 0x21, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x11,
                   0x00, 0x00, 0x00, 0x02, 0xaa, 0xbb, 0x1a, 0x01, 0x00, 0x00, 0x00, 0x00});
  MspStatus s;
  ASSERT_TRUE(decode_status(p, s));
  EXPECT_TRUE(s.armed());
  EXPECT_TRUE(s.has_extended);
  EXPECT_EQ(s.arming_disable_count, 0x1a);
  EXPECT_EQ(s.arming_disable_flags, 1u);
}

TEST(MspMessages, AttitudeLayout) {
  // roll -12.3 deg = -123 decideg (0xff85), pitch 45.0 deg = 450 (0x01c2), yaw 270 deg.
  const Bytes p = bytes({0x85, 0xff, 0xc2, 0x01, 0x0e, 0x01});
  MspAttitude a;
  ASSERT_TRUE(decode_attitude(p, a));
  EXPECT_EQ(a.roll_decideg, -123);
  EXPECT_EQ(a.pitch_decideg, 450);
  EXPECT_EQ(a.yaw_deg, 270);
  EXPECT_EQ(hex(payload_of(a, encode_attitude)), hex(p));
}

TEST(MspMessages, RawImuLayout) {
  Bytes p;
  for (int i = 1; i <= 9; ++i) {
    p.push_back(static_cast<std::uint8_t>(-i & 0xFF));
    p.push_back(0xFF);
  }
  MspRawImu m;
  ASSERT_TRUE(decode_raw_imu(p, m));
  EXPECT_EQ(m.acc[0], -1);
  EXPECT_EQ(m.gyro[0], -4);
  EXPECT_EQ(m.mag[2], -9);
  EXPECT_FALSE(decode_raw_imu(Bytes(17, 0), m));
}

TEST(MspMessages, RcChannelListLimits) {
  MspRc rc;
  EXPECT_FALSE(decode_rc_channels(Bytes(3, 0), rc));   // odd
  EXPECT_FALSE(decode_rc_channels(Bytes(38, 0), rc));  // 19 channels
  ASSERT_TRUE(decode_rc_channels(bytes({0xe8, 0x03, 0xd0, 0x07}), rc));
  EXPECT_EQ(rc.count, 2u);
  EXPECT_EQ(rc.channels[0], 1000);
  EXPECT_EQ(rc.channels[1], 2000);
  rc.count = 19;
  Bytes out(64);
  EXPECT_EQ(encode_rc_channels(rc, out), 0u);
}

TEST(MspMessages, SetMotorIsEightWords) {
  MspMotors m;
  for (std::size_t i = 0; i < 8; ++i) m.values[i] = static_cast<std::uint16_t>(1000 + i);
  const Bytes p = payload_of(m, encode_set_motor);
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p[0], 0xe8);
  EXPECT_EQ(p[1], 0x03);
  EXPECT_EQ(p[14], 0xef);
  EXPECT_EQ(p[15], 0x03);
}

TEST(MspMessages, RandomRoundTrip) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> u16(0, 0xFFFF);
  const auto i16 = [&] { return static_cast<std::int16_t>(u16(rng) - 0x8000); };
  Bytes buf(64);
  for (int trial = 0; trial < 500; ++trial) {
    MspApiVersion v{static_cast<std::uint8_t>(u16(rng)), static_cast<std::uint8_t>(u16(rng)),
                    static_cast<std::uint8_t>(u16(rng))};
    MspApiVersion v2;
    ASSERT_TRUE(decode_api_version(std::span(buf).first(encode_api_version(v, buf)), v2));
    EXPECT_EQ(v, v2);

    MspStatus s;
    s.cycle_time_us = static_cast<std::uint16_t>(u16(rng));
    s.i2c_errors = static_cast<std::uint16_t>(u16(rng));
    s.sensors = static_cast<std::uint16_t>(u16(rng));
    s.mode_flags =
        static_cast<std::uint32_t>(u16(rng)) << 16 | static_cast<std::uint32_t>(u16(rng));
    s.pid_profile = static_cast<std::uint8_t>(u16(rng));
    s.has_extended = trial % 2 == 0;
    if (s.has_extended) {
      s.system_load = static_cast<std::uint16_t>(u16(rng));
      s.gyro_cycle_time = static_cast<std::uint16_t>(u16(rng));
      s.arming_disable_count = static_cast<std::uint8_t>(u16(rng));
      s.arming_disable_flags = static_cast<std::uint32_t>(u16(rng)) << 8;
      s.config_state = static_cast<std::uint8_t>(u16(rng));
    }
    MspStatus s2;
    ASSERT_TRUE(decode_status(std::span(buf).first(encode_status(s, buf)), s2));
    EXPECT_EQ(s, s2);

    MspRawImu imu;
    for (auto& x : imu.acc) x = i16();
    for (auto& x : imu.gyro) x = i16();
    for (auto& x : imu.mag) x = i16();
    MspRawImu imu2;
    ASSERT_TRUE(decode_raw_imu(std::span(buf).first(encode_raw_imu(imu, buf)), imu2));
    EXPECT_EQ(imu, imu2);

    MspRc rc;
    rc.count = static_cast<std::size_t>(u16(rng)) % (msp::kMaxRcChannels + 1);
    for (std::size_t i = 0; i < rc.count; ++i)
      rc.channels[i] = static_cast<std::uint16_t>(u16(rng));
    MspRc rc2;
    ASSERT_TRUE(decode_rc_channels(std::span(buf).first(encode_rc_channels(rc, buf)), rc2));
    EXPECT_EQ(rc, rc2);

    MspAttitude a{i16(), i16(), i16()};
    MspAttitude a2;
    ASSERT_TRUE(decode_attitude(std::span(buf).first(encode_attitude(a, buf)), a2));
    EXPECT_EQ(a, a2);

    MspMotors m;
    for (auto& x : m.values) x = static_cast<std::uint16_t>(u16(rng));
    MspMotors m2;
    ASSERT_TRUE(decode_set_motor(std::span(buf).first(encode_set_motor(m, buf)), m2));
    EXPECT_EQ(m, m2);
  }
}

}  // namespace
}  // namespace loong::fcu
