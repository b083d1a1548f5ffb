#pragma once
// FcuLink over MSP to Betaflight, through its MSP receiver (Betaflight's `serialrx`/receiver
// set to MSP): the link sends SET_RAW_RC at a fixed rate in every phase (the FCU's receiver
// failsafe would trip if the frames stopped), polls STATUS, ATTITUDE and RAW_IMU, and drives
// the life cycle of fcu_link.hpp.
//
//   phase               sticks                        throttle              arm  angle
//   kDisarmed           centred                       1000 us (low)         low  low
//   kArmingThrottleLow  centred                       low, throttle_low_time  low  low
//   kArmingSwitch       centred                       low                   high low   until
//                                                     STATUS reports ARM (else arm_failures)
//   kArmed              body_rate_to_sticks(setpoint) thrust curve          high low
//   kFailsafe           centred                       failsafe_collective   high high
//   kShutdown           disarm burst, then nothing
//
// Failsafe levelling uses the FCU's own ANGLE mode (rc.aux_angle, AUX2 by default, must be
// set up on the FCU): the FCU's estimator levels the vehicle, which needs no assumption about
// the signs of the attitude it reports. With aux_angle = 0 the failsafe holds zero body rates.
//
// Rotor-thrust setpoints go out as SET_MOTOR only with allow_set_motor (stock Betaflight
// applies SET_MOTOR only while disarmed, as its motor test); otherwise they are rejected.
#include <memory>
#include <string>

#include "fcu/command_watchdog.hpp"
#include "fcu/fcu_link.hpp"
#include "fcu/msp_frame.hpp"
#include "fcu/msp_messages.hpp"
#include "fcu/rc_map.hpp"
#include "fcu/setpoint_guard.hpp"
#include "fcu/stick_mapping.hpp"
#include "fcu/transport.hpp"

namespace loong::fcu {

struct MspLinkConfig {
  MspVersion version = MspVersion::kV1;
  RcMapConfig rc;
  StickMapping sticks;  // the FCU's rate profile and the collective thrust curve
  SetpointLimits limits;
  WatchdogConfig watchdog;
  std::chrono::nanoseconds send_period = std::chrono::milliseconds(10);  // SET_RAW_RC, 100 Hz
  std::chrono::nanoseconds poll_period = std::chrono::milliseconds(50);  // requests, 20 Hz
  std::chrono::nanoseconds throttle_low_time = std::chrono::milliseconds(500);
  std::chrono::nanoseconds arm_confirm_timeout = std::chrono::seconds(1);
  std::chrono::nanoseconds rx_stale = std::chrono::milliseconds(20);      // quiet line: abandon
  std::chrono::nanoseconds fcu_timeout = std::chrono::milliseconds(500);  // FcuState::fcu_alive
  double failsafe_collective = 0;  // N: hover, or a little below it to descend
  int disarm_burst_frames = 10;
  bool allow_set_motor = false;
  ThrustCurve rotor_thrust;  // per rotor: SET_MOTOR value 1000 + 1000 u
};

class MspFcuLink : public FcuLink {
 public:
  // nullptr and `error` for an invalid rcmap, rate profile or thrust curve. `transport` must
  // outlive the link.
  static std::unique_ptr<MspFcuLink> create(const MspLinkConfig& config, Transport& transport,
                                            std::string* error);

  SetpointStatus send(const Setpoint& setpoint, TimePoint now) override;
  void update(TimePoint now) override;
  void request_arm(TimePoint now) override;
  void request_disarm(TimePoint now) override;
  void shutdown() override;
  const FcuState& state() const override { return state_; }
  const FcuLinkCounters& counters() const override { return counters_; }

  const MspParserCounters& parser_counters() const { return parser_.counters(); }
  const CommandWatchdog& watchdog() const { return watchdog_; }
  // The channels of the last SET_RAW_RC frame sent.
  const MspRc& last_rc() const { return last_rc_; }
  const MspApiVersion& api_version() const { return api_; }
  // The last STATUS: its arming_disable_flags say why an arm request was not confirmed.
  const MspStatus& last_status() const { return status_; }

 private:
  MspFcuLink(const MspLinkConfig& config, const RcMap& map, Transport& transport);

  void receive(TimePoint now);
  void handle(const MspFrameView& f, TimePoint now);
  void advance(TimePoint now);
  void enter(LinkPhase p, TimePoint now);
  StickCommand command_for_phase() const;
  void send_rc(const StickCommand& c);
  void send_request(std::uint16_t command);
  void write_frame(std::uint16_t command, std::span<const std::uint8_t> payload);

  MspLinkConfig config_;
  RcMap map_;
  Transport& transport_;
  MspParser parser_;
  CommandWatchdog watchdog_;
  FcuState state_;
  FcuLinkCounters counters_;
  MspApiVersion api_;
  MspStatus status_;
  MspRc last_rc_;
  TimePoint phase_since_{};
  bool status_since_phase_ = false;  // a STATUS arrived after entering the current phase
  StickCommand flight_command_;      // from the last accepted body-rate setpoint
  bool have_motor_command_ = false;
  MspMotors motor_command_;
  bool rc_sent_ = false, polled_ = false;
  TimePoint last_rc_time_{}, last_poll_time_{}, last_byte_time_{};
};

}  // namespace loong::fcu
