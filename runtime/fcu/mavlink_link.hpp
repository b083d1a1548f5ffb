#pragma once
// FcuLink over MAVLink 2 to PX4 in offboard mode, the life cycle of fcu_link.hpp mapped onto
// PX4's rules: offboard needs a setpoint stream before it can be entered and keeps needing it
// (> 2 Hz), the mode change and ARM are COMMAND_LONGs, and the vehicle's HEARTBEAT reports
// armed (base_mode bit 7) and the PX4 main mode (custom_mode bits 16..23).
//
//   phase               SET_ATTITUDE_TARGET at send_period             commands
//   kDisarmed           rates 0, thrust 0                              -
//   kArmingThrottleLow  rates 0, thrust 0, for offboard_prestream      then DO_SET_MODE offboard
//   kArmingSwitch       rates 0, thrust 0                              ARM, every command_retry,
//   until
//                                                                      HEARTBEAT says armed +
//                                                                      offboard
//   kArmed              body rates (FRD) + normalised thrust           -
//   kFailsafe           level attitude (FCU yaw kept), rates ignored,  -
//                       failsafe thrust
//   -> kDisarmed        after disarm_after: DISARM (forced: the vehicle is descending in air)
//   kShutdown           disarm_burst_frames forced DISARMs, then nothing
//
// Frames: loong's body frame is FLU (x forward, y left, z up), MAVLink's FRD: rates go out as
// (wx, -wy, -wz); the level quaternion is NED yaw-only. Thrust is PX4's normalised collective,
// thrust_curve.throttle(collective N): give it PX4's model (quadratic with k = THR_MDL_FAC).
// A HEARTBEAT goes out every heartbeat_period (MAV_TYPE_ONBOARD_CONTROLLER).
#include <memory>
#include <string>

#include "fcu/command_watchdog.hpp"
#include "fcu/fcu_link.hpp"
#include "fcu/mavlink_frame.hpp"
#include "fcu/mavlink_messages.hpp"
#include "fcu/setpoint_guard.hpp"
#include "fcu/thrust_curve.hpp"
#include "fcu/transport.hpp"

namespace loong::fcu {

struct MavlinkLinkConfig {
  std::uint8_t sysid = 1;
  std::uint8_t compid = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;  // MAV_COMP_ID_AUTOPILOT1
  ThrustCurve thrust;
  SetpointLimits limits;
  WatchdogConfig watchdog;
  std::chrono::nanoseconds send_period = std::chrono::milliseconds(10);
  std::chrono::nanoseconds heartbeat_period = std::chrono::seconds(1);
  std::chrono::nanoseconds offboard_prestream = std::chrono::milliseconds(500);
  std::chrono::nanoseconds command_retry = std::chrono::milliseconds(200);
  std::chrono::nanoseconds arm_confirm_timeout = std::chrono::seconds(2);
  std::chrono::nanoseconds rx_stale = std::chrono::milliseconds(20);
  // FcuState::fcu_alive: PX4 heartbeats at 1 Hz, so more than one heartbeat period.
  std::chrono::nanoseconds fcu_timeout = std::chrono::milliseconds(1500);
  double failsafe_collective = 0;  // N
  int disarm_burst_frames = 5;
};

class MavlinkFcuLink : public FcuLink {
 public:
  static std::unique_ptr<MavlinkFcuLink> create(const MavlinkLinkConfig& config,
                                                Transport& transport, std::string* error);

  SetpointStatus send(const Setpoint& setpoint, TimePoint now) override;
  void update(TimePoint now) override;
  void request_arm(TimePoint now) override;
  void request_disarm(TimePoint now) override;
  void shutdown() override;
  const FcuState& state() const override { return state_; }
  const FcuLinkCounters& counters() const override { return counters_; }

  const MavlinkParserCounters& parser_counters() const { return parser_.counters(); }
  const CommandWatchdog& watchdog() const { return watchdog_; }
  bool fcu_in_offboard() const { return offboard_; }
  const MavSetAttitudeTarget& last_target() const { return last_target_; }

 private:
  MavlinkFcuLink(const MavlinkLinkConfig& config, Transport& transport);

  void receive(TimePoint now);
  void handle(const MavlinkFrameView& f, TimePoint now);
  void advance(TimePoint now);
  void enter(LinkPhase p, TimePoint now);
  MavSetAttitudeTarget target_for_phase() const;
  void command(std::uint16_t id, float p1, float p2);
  template <class M>
  void write(const M& m);

  MavlinkLinkConfig config_;
  Transport& transport_;
  MavlinkSender sender_;
  MavlinkParser parser_;
  CommandWatchdog watchdog_;
  FcuState state_;
  FcuLinkCounters counters_;
  TimePoint phase_since_{};
  bool heartbeat_since_phase_ = false;
  bool offboard_ = false;
  bool mode_requested_ = false;
  BodyRateSetpoint flight_{};
  MavSetAttitudeTarget last_target_;
  bool sent_ = false, heartbeat_sent_ = false;
  TimePoint last_send_{}, last_heartbeat_{}, last_command_{}, last_byte_time_{};
};

}  // namespace loong::fcu
