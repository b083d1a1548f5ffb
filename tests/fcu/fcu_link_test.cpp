// The safety layer: the setpoint guard and the watchdog on an injected clock, then MspFcuLink
// against a fake Betaflight over real loopback sockets (TCP and UDP). Simulated time drives
// the link; the sockets are real. After every tick the test waits (hang guard only) until the
// fake has received every frame the link reports sent, so each assertion is on the frames of
// a known tick, not on wall-clock timing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fake_betaflight.hpp"
#include "fcu/command_watchdog.hpp"
#include "fcu/msp_link.hpp"
#include "fcu/setpoint_guard.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"

namespace loong::fcu {
namespace {

using namespace std::chrono_literals;
using test::FakeBetaflight;

constexpr int kHangGuardMs = 5000;
constexpr std::size_t kRoll = 0, kPitch = 1, kThrottle = 2, kYaw = 3, kArm = 4, kAngle = 5;

TEST(CommandWatchdog, TripsExactlyAtTheTimeoutAndDisarmsLater) {
  CommandWatchdog w({100ms, 500ms});
  const TimePoint t0{};
  EXPECT_EQ(w.check(t0 + 1s), WatchdogVerdict::kFresh);  // not started
  w.start(t0);
  w.feed(t0 + 30ms);
  EXPECT_EQ(w.check(t0 + 129ms), WatchdogVerdict::kFresh);
  EXPECT_EQ(w.check(t0 + 130ms), WatchdogVerdict::kFailsafe);
  EXPECT_EQ(w.trip_time(), t0 + 130ms);
  w.feed(t0 + 140ms);  // latched: a late setpoint does not clear the trip
  EXPECT_EQ(w.check(t0 + 150ms), WatchdogVerdict::kFailsafe);
  EXPECT_EQ(w.check(t0 + 629ms), WatchdogVerdict::kFailsafe);
  EXPECT_EQ(w.check(t0 + 630ms), WatchdogVerdict::kDisarm);
}

TEST(CommandWatchdog, TripTimeIsTheExpiryEvenWhenCheckedLate) {
  CommandWatchdog w({100ms, 1s});
  const TimePoint t0{};
  w.start(t0);
  EXPECT_EQ(w.check(t0 + 250ms), WatchdogVerdict::kFailsafe);
  EXPECT_EQ(w.trip_time(), t0 + 100ms);
  EXPECT_EQ(w.check(t0 + 1100ms), WatchdogVerdict::kDisarm);
}

TEST(SetpointGuard, RejectsNonFiniteAndClampsOutOfRange) {
  SetpointLimits lim;
  lim.max_body_rate = {10, 10, 5};
  lim.max_collective = 30;
  lim.max_rotor_thrust = 8;
  Setpoint sp = BodyRateSetpoint{{1, 2, 3}, 10};
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kAccepted);
  sp = BodyRateSetpoint{{std::nan(""), 0, 0}, 10};
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kRejectedNonFinite);
  sp = BodyRateSetpoint{{0, 0, 0}, INFINITY};
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kRejectedNonFinite);
  sp = BodyRateSetpoint{{50, -50, 6}, -1};
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kClamped);
  const auto& b = std::get<BodyRateSetpoint>(sp);
  EXPECT_EQ(b.rate[0], 10);
  EXPECT_EQ(b.rate[1], -10);
  EXPECT_EQ(b.rate[2], 5);
  EXPECT_EQ(b.collective, 0);
  RotorThrustSetpoint r;
  r.count = 4;
  r.thrust = {1, 9, -1, 2};
  sp = r;
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kClamped);
  EXPECT_EQ(std::get<RotorThrustSetpoint>(sp).thrust[1], 8);
  EXPECT_EQ(std::get<RotorThrustSetpoint>(sp).thrust[2], 0);
  r.count = 6;
  sp = r;
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kRejectedShape);
  r.count = 4;
  r.thrust[3] = -std::nan("");
  sp = r;
  EXPECT_EQ(guard_setpoint(sp, lim), SetpointStatus::kRejectedNonFinite);
}

MspLinkConfig test_config() {
  MspLinkConfig c;
  c.sticks = {{1.0, 0.7, 0.0, 1998},
              {1.0, 0.7, 0.0, 1998},
              {1.0, 0.5, 0.0, 1998},
              *ThrustCurve::quadratic(34.0, 1.0)};
  c.limits.max_body_rate = {10, 10, 5};
  c.limits.max_collective = 34;
  c.failsafe_collective = 15.0;
  c.watchdog = {100ms, 500ms};
  c.throttle_low_time = 200ms;
  c.arm_confirm_timeout = 300ms;
  return c;
}

// Throttle channel for collective T on the test curve (quadratic, k = 1, 34 N): 1050 +
// 950 sqrt(T / 34), worked by hand: 17 N -> 1721.75 -> 1722; 15 N -> 1681.0006 -> 1681.
constexpr int kThrottle17N = 1722;
constexpr int kThrottle15N = 1681;
// Roll 1 rad/s = 57.2958 deg/s; with expo 0 the curve 200 d / (1 - 0.7 d) inverts in closed
// form, d = r / (200 + 0.7 r) = 0.238626, so 1500 + 500 d = 1619.3 -> 1619.
constexpr int kRoll1RadS = 1619;

class LinkOverSocket : public ::testing::TestWithParam<bool> {  // true: TCP, false: UDP
 protected:
  void SetUp() override { open(test_config()); }

  void open(const MspLinkConfig& config) {
    std::string err;
    if (GetParam()) {
      auto listener = TcpListener::listen("127.0.0.1", 0, &err);
      ASSERT_TRUE(listener) << err;
      link_side_ = TcpTransport::connect("127.0.0.1", listener->port(), kHangGuardMs, &err);
      ASSERT_TRUE(link_side_) << err;
      ASSERT_TRUE(listener->wait_acceptable(kHangGuardMs));
      fcu_side_ = listener->accept();
    } else {
      auto fcu = UdpTransport::open({"127.0.0.1", 0, "", 0}, &err);
      ASSERT_TRUE(fcu) << err;
      link_side_ = UdpTransport::open({"127.0.0.1", 0, "127.0.0.1", fcu->local_port()}, &err);
      ASSERT_TRUE(link_side_) << err;
      fcu_side_ = std::move(fcu);
    }
    ASSERT_TRUE(fcu_side_);
    fake_ = std::make_unique<FakeBetaflight>(*fcu_side_);
    link_ = MspFcuLink::create(config, *link_side_, &err);
    ASSERT_TRUE(link_) << err;
  }

  // One control tick of `dt` simulated time; returns after the fake has taken every frame.
  void tick(std::chrono::milliseconds dt = 10ms) {
    now_ += dt;
    link_->update(now_);
    pump();
  }

  void pump() {
    const auto sent = link_->counters().frames_sent;
    ASSERT_TRUE(fake_->pump_until([&] { return fake_->frames_received() >= sent; }));
    if (fake_->replies_sent() > replies_seen_) {
      replies_seen_ = fake_->replies_sent();
      ASSERT_TRUE(link_side_->wait_readable(kHangGuardMs));
    }
  }

  void arm() {
    link_->request_arm(now_);
    for (int i = 0; i < 100 && link_->state().phase != LinkPhase::kArmed; ++i) tick();
    ASSERT_EQ(link_->state().phase, LinkPhase::kArmed);
  }

  static Setpoint hover_roll() { return BodyRateSetpoint{{1.0, 0, 0}, 17.0}; }

  std::unique_ptr<Transport> link_side_, fcu_side_;
  std::unique_ptr<FakeBetaflight> fake_;
  std::unique_ptr<MspFcuLink> link_;
  TimePoint now_{};
  std::size_t replies_seen_ = 0;
};

TEST_P(LinkOverSocket, ArmingSequenceHoldsThrottleLowThenWaitsForTheFcu) {
  tick();
  EXPECT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kRejectedNotArmed);
  const TimePoint asked = now_;
  const std::size_t first = fake_->rc_frames().size();
  std::vector<TimePoint> times;
  link_->request_arm(now_);
  while (link_->state().phase != LinkPhase::kArmed && now_ - asked < 2s) {
    tick();
    times.push_back(now_);
  }
  ASSERT_EQ(link_->state().phase, LinkPhase::kArmed);
  EXPECT_TRUE(link_->state().fcu_reports_armed);
  const auto& rc = fake_->rc_frames();
  ASSERT_EQ(rc.size() - first, times.size());
  bool seen_arm = false;
  for (std::size_t i = first; i < rc.size(); ++i) {
    const TimePoint t = times[i - first];
    EXPECT_EQ(rc[i].channels[kThrottle], 1000) << "throttle must stay low while arming";
    EXPECT_EQ(rc[i].channels[kRoll], 1500);
    if (rc[i].channels[kArm] >= 1700) {
      if (!seen_arm) {
        EXPECT_GE(t - asked, 200ms) << "arm switch before the throttle-low time";
      }
      seen_arm = true;
    } else {
      EXPECT_FALSE(seen_arm) << "arm switch dropped during the sequence";
    }
  }
  EXPECT_TRUE(seen_arm);
  EXPECT_TRUE(fake_->armed);
  EXPECT_EQ(link_->api_version().minor, 45);  // the API_VERSION reply was parsed
  EXPECT_TRUE(link_->state().have_attitude);
  EXPECT_NEAR(link_->state().attitude[0], 1.5 * std::numbers::pi / 180, 1e-12);
}

TEST_P(LinkOverSocket, WatchdogReachesFailsafeWithin100msOfTheLastSetpoint) {
  arm();
  for (int i = 0; i < 30; ++i) {
    ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
    tick();
  }
  // The last setpoint, then silence from the controller.
  ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
  const TimePoint last = now_;
  std::size_t index = fake_->rc_frames().size();
  tick();
  const MspRc flying = fake_->rc_frames()[index];
  EXPECT_EQ(flying.channels[kRoll], kRoll1RadS);
  EXPECT_EQ(flying.channels[kThrottle], kThrottle17N);
  EXPECT_EQ(flying.channels[kArm], 1900);
  EXPECT_EQ(flying.channels[kAngle], 1000);

  TimePoint first_failsafe{};
  while (now_ - last < 2s && link_->state().phase != LinkPhase::kDisarmed) {
    index = fake_->rc_frames().size();
    tick();
    const MspRc& rc = fake_->rc_frames()[index];
    const bool failsafe_frame = rc.channels[kAngle] == 1900;
    if (now_ - last < 100ms) {
      EXPECT_FALSE(failsafe_frame)
          << "failsafe before the timeout at +" << (now_ - last) / 1ms << " ms";
      EXPECT_EQ(rc.channels[kThrottle], kThrottle17N);
      continue;
    }
    if (first_failsafe == TimePoint{} && failsafe_frame) {
      first_failsafe = now_;
      EXPECT_EQ(link_->state().phase, LinkPhase::kFailsafe);
      EXPECT_EQ(rc.channels[kRoll], 1500);  // sticks centred: the FCU's ANGLE mode levels
      EXPECT_EQ(rc.channels[kPitch], 1500);
      EXPECT_EQ(rc.channels[kYaw], 1500);
      EXPECT_EQ(rc.channels[kThrottle], kThrottle15N);
      EXPECT_EQ(rc.channels[kArm], 1900);
    }
  }
  ASSERT_NE(first_failsafe, TimePoint{});
  EXPECT_LE(first_failsafe - last, 100ms);
  EXPECT_EQ(link_->watchdog().trip_time(), last + 100ms);
  EXPECT_EQ(link_->counters().watchdog_trips, 1u);
  // Disarm 500 ms after the trip: arm low, throttle low, and the FCU disarmed.
  ASSERT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(now_, last + 600ms);
  const MspRc& end = fake_->rc_frames().back();
  EXPECT_EQ(end.channels[kArm], 1000);
  EXPECT_EQ(end.channels[kThrottle], 1000);
  EXPECT_FALSE(fake_->armed);
  EXPECT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kRejectedNotArmed);
}

TEST_P(LinkOverSocket, NanIsRejectedAndNeverReachesTheWireAndRangesAreClamped) {
  arm();
  ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
  tick();
  const std::size_t n = fake_->rc_frames().size();
  EXPECT_EQ(link_->send(BodyRateSetpoint{{std::nan(""), 0, 0}, 17}, now_),
            SetpointStatus::kRejectedNonFinite);
  EXPECT_EQ(link_->send(BodyRateSetpoint{{0, 0, 0}, -INFINITY}, now_),
            SetpointStatus::kRejectedNonFinite);
  tick();
  // The frame after the rejected setpoints still carries the last valid one.
  EXPECT_EQ(fake_->rc_frames()[n].channels[kRoll], kRoll1RadS);
  EXPECT_EQ(fake_->rc_frames()[n].channels[kThrottle], kThrottle17N);
  // 1e6 rad/s and 1e6 N are clamped to 10 rad/s (573 deg/s) and 34 N (full throttle).
  EXPECT_EQ(link_->send(BodyRateSetpoint{{1e6, 0, 0}, 1e6}, now_), SetpointStatus::kClamped);
  tick();
  const MspRc& rc = fake_->rc_frames().back();
  // 10 rad/s = 572.958 deg/s: d = 572.958 / (200 + 0.7 * 572.958) = 0.953229 -> 1976.6 -> 1977.
  EXPECT_EQ(rc.channels[kRoll], 1977);
  EXPECT_EQ(rc.channels[kThrottle], 2000);
  EXPECT_EQ(link_->counters().setpoints_rejected, 2u);
  EXPECT_EQ(link_->counters().setpoints_clamped, 1u);
  // NaN setpoints do not feed the watchdog: a controller stuck on NaN gets the failsafe.
  for (int i = 0; i < 12; ++i) {
    link_->send(BodyRateSetpoint{{std::nan(""), 0, 0}, 17}, now_);
    tick();
  }
  EXPECT_EQ(link_->state().phase, LinkPhase::kFailsafe);
}

TEST_P(LinkOverSocket, ShutdownSendsADisarmBurstAndThenNothing) {
  arm();
  ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
  tick();
  const std::size_t before = fake_->rc_frames().size();
  link_->shutdown();
  pump();
  const auto& rc = fake_->rc_frames();
  ASSERT_EQ(rc.size() - before, 10u);
  for (std::size_t i = before; i < rc.size(); ++i) {
    EXPECT_EQ(rc[i].channels[kArm], 1000);
    EXPECT_EQ(rc[i].channels[kThrottle], 1000);
  }
  EXPECT_FALSE(fake_->armed);
  EXPECT_EQ(link_->state().phase, LinkPhase::kShutdown);
  const auto sent = link_->counters().frames_sent;
  tick();
  EXPECT_EQ(link_->counters().frames_sent, sent);
}

TEST_P(LinkOverSocket, ArmNotConfirmedByTheFcuGivesUp) {
  fake_->accept_arm = false;
  link_->request_arm(now_);
  for (int i = 0; i < 80; ++i) tick();
  EXPECT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(link_->counters().arm_failures, 1u);
  EXPECT_EQ(fake_->rc_frames().back().channels[kArm], 1000);
  EXPECT_TRUE(link_->last_status().has_extended);
  EXPECT_EQ(link_->last_status().arming_disable_count, 26);
}

TEST_P(LinkOverSocket, FcuSideDisarmIsFollowed) {
  arm();
  ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
  tick();
  fake_->accept_arm = false;
  fake_->armed = false;  // e.g. the FCU's own crash detection
  for (int i = 0; i < 10 && link_->state().phase == LinkPhase::kArmed; ++i) {
    link_->send(hover_roll(), now_);
    tick();
  }
  EXPECT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(link_->counters().fcu_disarms, 1u);
}

TEST_P(LinkOverSocket, GarbageFromTheFcuIsCountedAndSurvived) {
  arm();
  std::vector<std::uint8_t> junk(3000);
  std::uint32_t x = 12345;
  for (auto& b : junk) {
    x = x * 1103515245u + 12345u;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  for (std::size_t i = 0; i < junk.size(); i += 500) {
    fake_->send_raw(std::span(junk).subspan(i, 500));
  }
  ASSERT_TRUE(link_side_->wait_readable(kHangGuardMs));
  for (int i = 0; i < 20; ++i) {
    link_->send(hover_roll(), now_);
    tick();
  }
  EXPECT_EQ(link_->state().phase, LinkPhase::kArmed);
  const auto& pc = link_->parser_counters();
  EXPECT_GT(pc.discarded_bytes + pc.bad_header + pc.checksum_errors + pc.oversize, 100u);
  EXPECT_GT(pc.frames, 20u);  // the replies behind the junk still came through
}

TEST_P(LinkOverSocket, RotorThrustsNeedSetMotorEnabled) {
  arm();
  RotorThrustSetpoint r;
  r.thrust = {4, 4, 4, 4};
  EXPECT_EQ(link_->send(r, now_), SetpointStatus::kRejectedUnsupported);
}

TEST_P(LinkOverSocket, FcuSilenceClearsFcuAlive) {
  arm();
  EXPECT_TRUE(link_->state().fcu_alive);
  // The fake stops answering (its socket is not read): 500 ms after the last reply the link
  // says so.
  const TimePoint quiet = now_;
  bool alive_at_490 = false;
  for (int i = 1; i <= 60; ++i) {
    now_ += 10ms;
    link_->update(now_);
    if (now_ - quiet == 490ms) alive_at_490 = link_->state().fcu_alive;
  }
  EXPECT_TRUE(alive_at_490);
  EXPECT_FALSE(link_->state().fcu_alive);
  EXPECT_LE(now_ - link_->state().last_rx, 600ms);
}

TEST_P(LinkOverSocket, RotorThrustsGoOutAsSetMotorWhenEnabled) {
  MspLinkConfig c = test_config();
  c.allow_set_motor = true;
  c.rotor_thrust = *ThrustCurve::quadratic(8.5, 1.0);
  c.limits.max_rotor_thrust = 8.5;
  open(c);
  arm();
  RotorThrustSetpoint r;
  r.thrust = {4.25, 0.0, 8.5, 20.0};  // the last is clamped to 8.5 N
  EXPECT_EQ(link_->send(r, now_), SetpointStatus::kClamped);
  tick();
  ASSERT_GE(fake_->set_motor_frames(), 1u);
  const MspMotors& m = fake_->motor_frames().back();
  // 1000 + 1000 sqrt(T / 8.5): 4.25 N -> 1707.1 -> 1707, 0 -> 1000, 8.5 N -> 2000.
  EXPECT_EQ(m.values[0], 1707);
  EXPECT_EQ(m.values[1], 1000);
  EXPECT_EQ(m.values[2], 2000);
  EXPECT_EQ(m.values[3], 2000);
  EXPECT_EQ(m.values[4], 1000);  // unused motor outputs stay at the minimum
  EXPECT_EQ(fake_->rc_frames().back().channels[kArm], 1900);  // RC keeps the FCU armed
  // The watchdog stops SET_MOTOR with the failsafe.
  for (int i = 0; i < 12; ++i) tick();
  EXPECT_EQ(link_->state().phase, LinkPhase::kFailsafe);
  const std::size_t motors = fake_->set_motor_frames();
  tick();
  EXPECT_EQ(fake_->set_motor_frames(), motors);
}

TEST_P(LinkOverSocket, MspV2FramesWorkTheSame) {
  MspLinkConfig c = test_config();
  c.version = MspVersion::kV2;
  open(c);
  arm();
  ASSERT_EQ(link_->send(hover_roll(), now_), SetpointStatus::kAccepted);
  tick();
  EXPECT_EQ(fake_->rc_frames().back().channels[kRoll], kRoll1RadS);
  EXPECT_EQ(fake_->rc_frames().back().channels[kThrottle], kThrottle17N);
  EXPECT_EQ(link_->parser_counters().checksum_errors, 0u);
  EXPECT_GT(link_->parser_counters().frames, 10u);
}

INSTANTIATE_TEST_SUITE_P(Transports, LinkOverSocket, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Tcp" : "Udp"; });

TEST(MspLink, CreateRejectsBadConfig) {
  auto udp = UdpTransport::open({}, nullptr);
  ASSERT_TRUE(udp);
  std::string err;
  MspLinkConfig c = test_config();
  c.rc.map = "AETX1234";
  EXPECT_FALSE(MspFcuLink::create(c, *udp, &err));
  EXPECT_NE(err.find("rcmap"), std::string::npos);
  c = test_config();
  c.sticks.thrust = ThrustCurve{};
  EXPECT_FALSE(MspFcuLink::create(c, *udp, &err));
  c = test_config();
  c.failsafe_collective = std::nan("");
  EXPECT_FALSE(MspFcuLink::create(c, *udp, &err));
  c = test_config();
  c.sticks.roll.super_rate = 2;
  EXPECT_FALSE(MspFcuLink::create(c, *udp, &err));
}

}  // namespace
}  // namespace loong::fcu
