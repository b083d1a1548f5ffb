// RC mapping: Betaflight's rate curve and its inverse, the thrust curve, the channel map.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fcu/betaflight_rates.hpp"
#include "fcu/rc_map.hpp"
#include "fcu/stick_mapping.hpp"
#include "fcu/thrust_curve.hpp"

namespace loong::fcu {
namespace {

std::vector<BetaflightRates> profiles() {
  return {
      {1.0, 0.7, 0.0, 1998},   // Betaflight 4 default
      {1.0, 0.0, 0.0, 1998},   // linear
      {0.8, 0.75, 0.3, 1998},  // freestyle-like
      {1.2, 0.5, 1.0, 1998},   // full expo: flat curve at the centre
      {2.5, 0.0, 0.2, 1998},   // rc_rate above 2 (incremental region)
      {1.5, 0.9, 0.0, 1000},   // rate limit reached before full stick
  };
}

TEST(BetaflightRates, KnownValuesOfTheCurve) {
  // Default profile: 200 * 1.0 / (1 - 0.7) = 666.67 deg/s at full stick (the configurator's
  // "max rate 667" for 1.00 / 0.70 / 0.00); half stick 100 / 0.65.
  const BetaflightRates def{1.0, 0.7, 0.0, 1998};
  EXPECT_NEAR(betaflight_rate(def, 1.0), 200.0 / 0.3, 1e-12);
  EXPECT_NEAR(betaflight_rate(def, 0.5), 100.0 / 0.65, 1e-12);
  EXPECT_NEAR(betaflight_rate(def, -0.5), -100.0 / 0.65, 1e-12);
  // rc_rate 2.5: 2.5 + 14.54 * 0.5 = 9.77, so 1954 deg/s at full stick with no expo/super.
  EXPECT_NEAR(betaflight_rate({2.5, 0.0, 0.0, 1998}, 1.0), 1954.0, 1e-9);
  // Expo 0.5 at half stick: 0.5 * 0.5 + 0.5^4 * 0.5 = 0.28125 of 200 deg/s.
  EXPECT_NEAR(betaflight_rate({1.0, 0.0, 0.5, 1998}, 0.5), 200.0 * 0.28125, 1e-12);
  EXPECT_DOUBLE_EQ(betaflight_rate({1.5, 0.9, 0.0, 1000}, 1.0), 1000.0);  // limited
}

TEST(BetaflightRates, ForwardOfInverseIsIdentityOnAGrid) {
  for (const auto& r : profiles()) {
    ASSERT_TRUE(r.valid());
    const double max = betaflight_max_rate(r);
    for (int i = -200; i <= 200; ++i) {
      const double rate = max * i / 200.0;
      const double d = betaflight_deflection(r, rate);
      ASSERT_LE(std::abs(d), 1.0);
      EXPECT_NEAR(betaflight_rate(r, d), rate, 1e-9) << "rc " << r.rc_rate << " rate " << rate;
    }
  }
}

TEST(BetaflightRates, InverseOfForwardIsIdentityWhereTheCurveIsStrict) {
  const BetaflightRates r{1.0, 0.7, 0.2, 1998};
  for (int i = -100; i <= 100; ++i) {
    const double d = i / 100.0;
    EXPECT_NEAR(betaflight_deflection(r, betaflight_rate(r, d)), d, 1e-9);
  }
}

TEST(BetaflightRates, SaturatesAtTheMaximumRate) {
  for (const auto& r : profiles()) {
    const double max = betaflight_max_rate(r);
    EXPECT_DOUBLE_EQ(betaflight_deflection(r, max), 1.0);
    EXPECT_DOUBLE_EQ(betaflight_deflection(r, 3 * max), 1.0);
    EXPECT_DOUBLE_EQ(betaflight_deflection(r, -1e9), -1.0);
    EXPECT_DOUBLE_EQ(betaflight_deflection(r, std::nan("")), 0.0);
    EXPECT_DOUBLE_EQ(betaflight_deflection(r, INFINITY), 0.0);
  }
  EXPECT_FALSE((BetaflightRates{0.0, 0.7, 0, 1998}).valid());
  EXPECT_FALSE((BetaflightRates{1.0, 1.2, 0, 1998}).valid());
}

TEST(ThrustCurve, QuadraticInverseAndSaturation) {
  for (double k : {0.0, 0.3, 1.0}) {
    const auto c = ThrustCurve::quadratic(4 * 8.5, k);
    ASSERT_TRUE(c);
    EXPECT_DOUBLE_EQ(c->max_thrust(), 34.0);
    for (int i = 0; i <= 100; ++i) {
      const double t = 34.0 * i / 100.0;
      EXPECT_NEAR(c->thrust(c->throttle(t)), t, 1e-12) << "k " << k;
    }
    EXPECT_DOUBLE_EQ(c->throttle(-1), 0.0);
    EXPECT_DOUBLE_EQ(c->throttle(100), 1.0);
    EXPECT_DOUBLE_EQ(c->throttle(std::nan("")), 0.0);
  }
  // k = 1: half thrust at throttle 1/sqrt(2).
  EXPECT_NEAR(ThrustCurve::quadratic(10, 1)->throttle(5), std::sqrt(0.5), 1e-15);
  EXPECT_FALSE(ThrustCurve::quadratic(0, 0.5));
  EXPECT_FALSE(ThrustCurve::quadratic(10, 1.5));
}

TEST(ThrustCurve, CalibrationTable) {
  const auto c = ThrustCurve::table({{0.0, 0.4}, {0.5, 8.0}, {1.0, 30.0}});
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->thrust(0.25), 4.2);
  EXPECT_DOUBLE_EQ(c->throttle(19.0), 0.75);
  EXPECT_DOUBLE_EQ(c->throttle(0.1), 0.0);  // below idle thrust
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.4 + (30.0 - 0.4) * i / 50.0;
    EXPECT_NEAR(c->thrust(c->throttle(t)), t, 1e-12);
  }
  EXPECT_FALSE(ThrustCurve::table({{0.0, 1.0}, {0.5, 0.9}, {1.0, 2.0}}));  // not monotone
  EXPECT_FALSE(ThrustCurve::table({{0.1, 1.0}, {1.0, 2.0}}));              // no u = 0
}

TEST(RcMap, DefaultAetrAndChannelValues) {
  const auto m = RcMap::make({});
  ASSERT_TRUE(m);
  StickCommand c;
  c.roll = 0.5;
  c.pitch = -1.0;
  c.yaw = 0.25;
  c.throttle = 0.5;
  c.throttle_low = false;
  c.arm = true;
  const MspRc rc = m->channels(c);
  ASSERT_EQ(rc.count, 8u);
  EXPECT_EQ(rc.channels[0], 1750);  // A
  EXPECT_EQ(rc.channels[1], 1000);  // E
  EXPECT_EQ(rc.channels[2], 1525);  // T: 1050 + 0.5 * 950
  EXPECT_EQ(rc.channels[3], 1625);  // R
  EXPECT_EQ(rc.channels[4], 1900);  // AUX1 = ARM
  EXPECT_EQ(rc.channels[5], 1000);  // AUX2 = ANGLE, off
  EXPECT_EQ(rc.channels[6], 1500);
  c.angle_mode = true;
  EXPECT_EQ(m->channels(c).channels[5], 1900);
  c.arm = false;
  c.throttle_low = true;
  const MspRc idle = m->channels(c);
  EXPECT_EQ(idle.channels[2], 1000);
  EXPECT_EQ(idle.channels[4], 1000);
}

TEST(RcMap, OtherMapsDeadbandAndNonFinite) {
  RcMapConfig cfg;
  cfg.map = "TAER2134";  // throttle first, ARM on AUX1 = channel 6
  cfg.deadband_us = 10;
  const auto m = RcMap::make(cfg);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->channel_of(RcFunction::kThrottle), 0u);
  EXPECT_EQ(m->channel_of(RcFunction::kRoll), 1u);
  EXPECT_EQ(m->arm_channel(), 5u);
  StickCommand c;
  c.roll = 0.5;  // 1500 + 10 + 0.5 * 490
  c.pitch = std::nan("");
  c.throttle = std::nan("");
  c.throttle_low = false;
  const MspRc rc = m->channels(c);
  EXPECT_EQ(rc.channels[1], 1755);
  EXPECT_EQ(rc.channels[2], 1500);  // NaN pitch: centred
  EXPECT_EQ(rc.channels[0], 1000);  // NaN throttle: low
}

TEST(RcMap, InvalidMapsAreRejectedWithAReason) {
  std::string why;
  EXPECT_FALSE(RcMap::make({"AETT1234"}, &why));
  EXPECT_NE(why.find("twice"), std::string::npos);
  EXPECT_FALSE(RcMap::make({"AET1234"}, &why));
  EXPECT_FALSE(RcMap::make({"AETRX234"}, &why));
  EXPECT_NE(why.find("unknown letter"), std::string::npos);
  EXPECT_FALSE(RcMap::make({"AETR2345"}, &why));
  EXPECT_NE(why.find("AUX1"), std::string::npos);
  RcMapConfig no_angle;
  no_angle.map = "AETR1";
  EXPECT_FALSE(RcMap::make(no_angle, &why));  // AUX2 (angle) not mapped
  no_angle.aux_angle = 0;
  EXPECT_TRUE(RcMap::make(no_angle, &why));
}

TEST(StickMapping, BodyFrameSignsAndRoundTrip) {
  const StickMapping m{{1.0, 0.7, 0.0, 1998},
                       {1.0, 0.7, 0.0, 1998},
                       {1.0, 0.5, 0.0, 1998},
                       *ThrustCurve::quadratic(34.0, 1.0)};
  BodyRateSetpoint sp;
  sp.rate = {1.0, -2.0, 0.5};  // rad/s: roll right, nose up, yaw left (counter-clockwise)
  sp.collective = 17.0;
  const StickCommand c = body_rate_to_sticks(m, sp);
  EXPECT_GT(c.roll, 0);
  EXPECT_LT(c.pitch, 0);
  EXPECT_LT(c.yaw, 0);  // yaw left = stick left
  EXPECT_NEAR(c.throttle, std::sqrt(0.5), 1e-12);
  const auto back = sticks_to_body_rate(m, c);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(back[static_cast<std::size_t>(i)], sp.rate[static_cast<std::size_t>(i)], 1e-9);
  // 20 rad/s (1146 deg/s) is beyond the default 667 deg/s: full stick.
  sp.rate = {20.0, 0, 0};
  EXPECT_DOUBLE_EQ(body_rate_to_sticks(m, sp).roll, 1.0);
}

}  // namespace
}  // namespace loong::fcu
