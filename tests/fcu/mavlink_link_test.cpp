// MavlinkFcuLink against a fake PX4 over real loopback sockets (UDP, as PX4's offboard port,
// and TCP), simulated time as in fcu_link_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_px4.hpp"
#include "fcu/mavlink_link.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"

namespace loong::fcu {
namespace {

using namespace std::chrono_literals;
using test::FakePx4;

constexpr int kHangGuardMs = 5000;

MavlinkLinkConfig test_config() {
  MavlinkLinkConfig c;
  c.thrust = *ThrustCurve::quadratic(34.0, 0.0);  // linear: PX4 with THR_MDL_FAC = 0
  c.limits.max_body_rate = {10, 10, 5};
  c.limits.max_collective = 34;
  c.failsafe_collective = 15.3;  // 0.45 normalised
  c.watchdog = {100ms, 500ms};
  c.offboard_prestream = 200ms;
  c.arm_confirm_timeout = 1s;
  return c;
}

class MavlinkLinkOverSocket : public ::testing::TestWithParam<bool> {  // true: TCP
 protected:
  void SetUp() override {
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
    fake_ = std::make_unique<FakePx4>(*fcu_side_);
    link_ = MavlinkFcuLink::create(test_config(), *link_side_, &err);
    ASSERT_TRUE(link_) << err;
  }

  void tick(std::chrono::milliseconds dt = 10ms) {
    now_ += dt;
    link_->update(now_);
    pump();
  }

  void pump() {
    const auto sent = link_->counters().frames_sent;
    ASSERT_TRUE(fake_->pump_until([&] { return fake_->frames_received() >= sent; }));
    if (fake_->frames_sent() > replies_seen_) {
      replies_seen_ = fake_->frames_sent();
      ASSERT_TRUE(link_side_->wait_readable(kHangGuardMs));
    }
  }

  void arm() {
    link_->request_arm(now_);
    for (int i = 0; i < 200 && link_->state().phase != LinkPhase::kArmed; ++i) tick();
    ASSERT_EQ(link_->state().phase, LinkPhase::kArmed);
  }

  std::unique_ptr<Transport> link_side_, fcu_side_;
  std::unique_ptr<FakePx4> fake_;
  std::unique_ptr<MavlinkFcuLink> link_;
  TimePoint now_{};
  std::size_t replies_seen_ = 0;
};

TEST_P(MavlinkLinkOverSocket, OffboardAfterPrestreamThenArmConfirmedByHeartbeat) {
  const TimePoint asked = now_;
  link_->request_arm(now_);
  for (int i = 0; i < 200 && link_->state().phase != LinkPhase::kArmed; ++i) tick();
  ASSERT_EQ(link_->state().phase, LinkPhase::kArmed);
  EXPECT_TRUE(fake_->offboard);
  EXPECT_TRUE(fake_->armed);
  EXPECT_TRUE(link_->fcu_in_offboard());
  ASSERT_GE(fake_->commands().size(), 2u);
  EXPECT_EQ(fake_->commands()[0].command, mavlink::kCmdDoSetMode);
  EXPECT_EQ(fake_->commands()[0].param[0], 1.0f);  // MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
  EXPECT_EQ(fake_->commands()[0].param[1], 6.0f);  // PX4 offboard
  EXPECT_EQ(fake_->commands().back().command, mavlink::kCmdComponentArmDisarm);
  EXPECT_EQ(fake_->commands().back().param[0], 1.0f);
  // Setpoints streamed for the whole prestream before the mode request, all at zero thrust.
  EXPECT_GE(fake_->targets().size(), 20u);
  for (const auto& t : fake_->targets()) EXPECT_EQ(t.thrust, 0.0f);
  EXPECT_GE(now_ - asked, 200ms);
  EXPECT_EQ(link_->send(BodyRateSetpoint{{0, 0, 0}, 17}, now_), SetpointStatus::kAccepted);
}

TEST_P(MavlinkLinkOverSocket, RatesGoOutInFrdAndThrustNormalised) {
  arm();
  ASSERT_EQ(link_->send(BodyRateSetpoint{{1.0, 0.5, 0.25}, 17.0}, now_), SetpointStatus::kAccepted);
  tick();
  const auto& t = fake_->targets().back();
  EXPECT_EQ(t.body_roll_rate, 1.0f);
  EXPECT_EQ(t.body_pitch_rate, -0.5f);
  EXPECT_EQ(t.body_yaw_rate, -0.25f);
  EXPECT_EQ(t.thrust, 0.5f);  // 17 N of 34 N, linear
  EXPECT_EQ(t.type_mask, mavlink::kIgnoreAttitude);
  EXPECT_EQ(t.target_system, 1);
  EXPECT_EQ(t.target_component, 1);
  // The FCU's ATTITUDE came back converted to loong's body frame (FRD -> FLU).
  EXPECT_TRUE(link_->state().have_body_rate);
  EXPECT_FLOAT_EQ(static_cast<float>(link_->state().body_rate[1]), -0.2f);
  EXPECT_EQ(fake_->parser().counters().crc_errors, 0u);
  // A NaN attitude from the FCU is counted and dropped; the last finite one stays.
  fake_->yaw = std::nanf("");
  link_->send(BodyRateSetpoint{{1.0, 0.5, 0.25}, 17.0}, now_);
  tick();
  tick();
  EXPECT_GE(link_->counters().invalid_messages, 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(link_->state().attitude[2]), 0.5f);
}

TEST_P(MavlinkLinkOverSocket, WatchdogReachesLevelFailsafeWithin100msThenForcesDisarm) {
  arm();
  for (int i = 0; i < 20; ++i) {
    ASSERT_EQ(link_->send(BodyRateSetpoint{{1.0, 0, 0}, 17.0}, now_), SetpointStatus::kAccepted);
    tick();
  }
  ASSERT_EQ(link_->send(BodyRateSetpoint{{1.0, 0, 0}, 17.0}, now_), SetpointStatus::kAccepted);
  const TimePoint last = now_;
  TimePoint first_failsafe{};
  while (now_ - last < 2s && link_->state().phase != LinkPhase::kDisarmed) {
    const std::size_t index = fake_->targets().size();
    tick();
    ASSERT_GT(fake_->targets().size(), index);
    const auto& t = fake_->targets()[index];
    const bool level = (t.type_mask & mavlink::kIgnoreAttitude) == 0;
    if (now_ - last < 100ms) {
      EXPECT_FALSE(level) << "+" << (now_ - last) / 1ms << " ms";
      EXPECT_EQ(t.body_roll_rate, 1.0f);
    } else if (first_failsafe == TimePoint{} && level) {
      first_failsafe = now_;
      EXPECT_EQ(t.type_mask,
                mavlink::kIgnoreRollRate | mavlink::kIgnorePitchRate | mavlink::kIgnoreYawRate);
      EXPECT_FLOAT_EQ(t.thrust, 0.45f);
      // Level at the FCU's heading (yaw 0.5 rad): q = (cos 0.25, 0, 0, sin 0.25).
      EXPECT_FLOAT_EQ(t.q[0], std::cos(0.25f));
      EXPECT_EQ(t.q[1], 0.0f);
      EXPECT_EQ(t.q[2], 0.0f);
      EXPECT_FLOAT_EQ(t.q[3], std::sin(0.25f));
    }
  }
  ASSERT_NE(first_failsafe, TimePoint{});
  EXPECT_LE(first_failsafe - last, 100ms);
  EXPECT_EQ(link_->watchdog().trip_time(), last + 100ms);
  ASSERT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(now_, last + 600ms);
  const auto& c = fake_->commands().back();
  EXPECT_EQ(c.command, mavlink::kCmdComponentArmDisarm);
  EXPECT_EQ(c.param[0], 0.0f);
  EXPECT_EQ(c.param[1], mavlink::kArmDisarmForceMagic);
  EXPECT_FALSE(fake_->armed);
}

TEST_P(MavlinkLinkOverSocket, NanRejectedRotorThrustUnsupportedShutdownBurst) {
  arm();
  ASSERT_EQ(link_->send(BodyRateSetpoint{{0.5, 0, 0}, 17.0}, now_), SetpointStatus::kAccepted);
  EXPECT_EQ(link_->send(BodyRateSetpoint{{0, std::nan(""), 0}, 17.0}, now_),
            SetpointStatus::kRejectedNonFinite);
  EXPECT_EQ(link_->send(RotorThrustSetpoint{}, now_), SetpointStatus::kRejectedUnsupported);
  tick();
  EXPECT_EQ(fake_->targets().back().body_roll_rate, 0.5f);
  EXPECT_FALSE(std::isnan(fake_->targets().back().body_pitch_rate));
  const std::size_t commands = fake_->commands().size();
  link_->shutdown();
  pump();
  ASSERT_EQ(fake_->commands().size() - commands, 5u);
  for (std::size_t i = commands; i < fake_->commands().size(); ++i) {
    EXPECT_EQ(fake_->commands()[i].command, mavlink::kCmdComponentArmDisarm);
    EXPECT_EQ(fake_->commands()[i].param[0], 0.0f);
  }
  EXPECT_EQ(fake_->targets().back().thrust, 0.0f);
  EXPECT_FALSE(fake_->armed);
  const auto sent = link_->counters().frames_sent;
  tick();
  EXPECT_EQ(link_->counters().frames_sent, sent);
}

TEST_P(MavlinkLinkOverSocket, ArmRefusedGivesUpAndFcuDisarmIsFollowed) {
  fake_->accept_arm = false;
  link_->request_arm(now_);
  for (int i = 0; i < 150; ++i) tick();
  EXPECT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(link_->counters().arm_failures, 1u);
  EXPECT_GT(link_->counters().error_replies, 0u);  // the refused ARMs were acknowledged so
  fake_->accept_arm = true;
  arm();
  link_->send(BodyRateSetpoint{{0, 0, 0}, 17.0}, now_);
  tick();
  fake_->armed = false;  // PX4's land detector or a kill switch
  for (int i = 0; i < 5 && link_->state().phase == LinkPhase::kArmed; ++i) {
    link_->send(BodyRateSetpoint{{0, 0, 0}, 17.0}, now_);
    tick();
  }
  EXPECT_EQ(link_->state().phase, LinkPhase::kDisarmed);
  EXPECT_EQ(link_->counters().fcu_disarms, 1u);
}

INSTANTIATE_TEST_SUITE_P(Transports, MavlinkLinkOverSocket, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Tcp" : "Udp"; });

}  // namespace
}  // namespace loong::fcu
