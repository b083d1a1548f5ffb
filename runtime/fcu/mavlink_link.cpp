#include "fcu/mavlink_link.hpp"

#include <array>
#include <cmath>

namespace loong::fcu {
namespace {

std::uint32_t px4_main_mode(std::uint32_t custom_mode) {
  return (custom_mode >> 16) & 0xFF;
}

}  // namespace

std::unique_ptr<MavlinkFcuLink> MavlinkFcuLink::create(const MavlinkLinkConfig& config,
                                                       Transport& transport, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::unique_ptr<MavlinkFcuLink> {
    if (error) *error = "mavlink link: " + why;
    return nullptr;
  };
  if (!config.thrust.valid()) return fail("no thrust curve");
  if (!std::isfinite(config.failsafe_collective) || config.failsafe_collective < 0) {
    return fail("failsafe_collective must be finite and >= 0");
  }
  if (config.send_period.count() <= 0 || config.heartbeat_period.count() <= 0 ||
      config.command_retry.count() <= 0 || config.watchdog.timeout.count() <= 0) {
    return fail("periods and the watchdog timeout must be > 0");
  }
  return std::unique_ptr<MavlinkFcuLink>(new MavlinkFcuLink(config, transport));
}

MavlinkFcuLink::MavlinkFcuLink(const MavlinkLinkConfig& config, Transport& transport)
    : config_(config),
      transport_(transport),
      sender_(config.sysid, config.compid),
      watchdog_(config.watchdog) {}

SetpointStatus MavlinkFcuLink::send(const Setpoint& setpoint, TimePoint now) {
  const auto reject = [&](SetpointStatus s) {
    ++counters_.setpoints_rejected;
    return s;
  };
  if (state_.phase != LinkPhase::kArmed) return reject(SetpointStatus::kRejectedNotArmed);
  // PX4 offboard takes actuator setpoints only through its own mixer messages; this link
  // speaks the rate interface.
  if (!std::holds_alternative<BodyRateSetpoint>(setpoint)) {
    return reject(SetpointStatus::kRejectedUnsupported);
  }
  Setpoint sp = setpoint;
  const SetpointStatus s = guard_setpoint(sp, config_.limits);
  if (!accepted(s)) return reject(s);
  flight_ = std::get<BodyRateSetpoint>(sp);
  watchdog_.feed(now);
  ++(s == SetpointStatus::kClamped ? counters_.setpoints_clamped : counters_.setpoints_accepted);
  return s;
}

void MavlinkFcuLink::request_arm(TimePoint now) {
  if (state_.phase == LinkPhase::kDisarmed) enter(LinkPhase::kArmingThrottleLow, now);
}

void MavlinkFcuLink::request_disarm(TimePoint now) {
  if (state_.phase == LinkPhase::kShutdown) return;
  if (state_.phase != LinkPhase::kDisarmed) command(mavlink::kCmdComponentArmDisarm, 0, 0);
  enter(LinkPhase::kDisarmed, now);
}

void MavlinkFcuLink::enter(LinkPhase p, TimePoint now) {
  state_.phase = p;
  phase_since_ = now;
  heartbeat_since_phase_ = false;
  mode_requested_ = false;
  last_command_ = TimePoint{};
  if (p == LinkPhase::kArmed) {
    watchdog_.start(now);
    flight_ = BodyRateSetpoint{};
  } else if (p != LinkPhase::kFailsafe) {
    watchdog_.reset();
  }
}

void MavlinkFcuLink::update(TimePoint now) {
  if (state_.phase == LinkPhase::kShutdown) return;
  receive(now);
  state_.fcu_alive = state_.last_rx != TimePoint{} && now - state_.last_rx < config_.fcu_timeout;
  advance(now);
  if (!heartbeat_sent_ || now - last_heartbeat_ >= config_.heartbeat_period) {
    MavHeartbeat hb;
    hb.type = mavlink::kMavTypeOnboardController;
    hb.autopilot = mavlink::kMavAutopilotInvalid;
    hb.system_status = mavlink::kMavStateActive;
    write(hb);
    heartbeat_sent_ = true;
    last_heartbeat_ = now;
  }
  if (!sent_ || now - last_send_ >= config_.send_period) {
    last_target_ = target_for_phase();
    last_target_.time_boot_ms = static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count());
    write(last_target_);
    sent_ = true;
    last_send_ = now;
  }
}

void MavlinkFcuLink::receive(TimePoint now) {
  std::array<std::uint8_t, 512> buf;
  bool got = false;
  for (int reads = 0; reads < 64; ++reads) {
    const IoResult r = transport_.read(buf);
    if (r.status == IoStatus::kWouldBlock) break;
    if (r.status != IoStatus::kOk) {
      ++counters_.transport_errors;
      break;
    }
    got = true;
    parser_.feed(std::span(buf).first(r.bytes), [&](const MavlinkFrameView& f) { handle(f, now); });
  }
  if (got) {
    last_byte_time_ = now;
  } else if (now - last_byte_time_ >= config_.rx_stale) {
    parser_.abandon();
    MavlinkFrameView f;
    while (parser_.next(f)) handle(f, now);
  }
}

void MavlinkFcuLink::handle(const MavlinkFrameView& f, TimePoint now) {
  if (f.header.sysid != config_.target_system || f.header.compid != config_.target_component) {
    return;  // another component on the same link (a camera, a GCS)
  }
  state_.last_rx = now;
  switch (f.header.msgid) {
    case MavHeartbeat::kId: {
      MavHeartbeat hb;
      if (!decode_payload(f.payload, hb)) break;
      state_.have_status = true;
      state_.fcu_reports_armed = (hb.base_mode & mavlink::kMavModeFlagSafetyArmed) != 0;
      offboard_ = (hb.base_mode & mavlink::kMavModeFlagCustomModeEnabled) &&
                  px4_main_mode(hb.custom_mode) == mavlink::kPx4MainModeOffboard;
      heartbeat_since_phase_ = true;
      break;
    }
    case MavAttitude::kId: {
      MavAttitude a;
      if (!decode_payload(f.payload, a)) break;
      bool finite = true;
      for (float v : {a.roll, a.pitch, a.yaw, a.rollspeed, a.pitchspeed, a.yawspeed}) {
        finite = finite && std::isfinite(v);
      }
      if (!finite) {  // a NaN from the wire must not reach the controller's state
        ++counters_.invalid_messages;
        break;
      }
      state_.have_attitude = true;
      state_.attitude = {a.roll, a.pitch, a.yaw};
      state_.have_body_rate = true;
      state_.body_rate = {a.rollspeed, -a.pitchspeed, -a.yawspeed};  // FRD -> FLU
      break;
    }
    case MavCommandAck::kId: {
      MavCommandAck ack;
      if (decode_payload(f.payload, ack) && ack.result != mavlink::kMavResultAccepted) {
        ++counters_.error_replies;
      }
      break;
    }
    default:
      break;
  }
}

void MavlinkFcuLink::advance(TimePoint now) {
  switch (state_.phase) {
    case LinkPhase::kArmingThrottleLow:
      if (now - phase_since_ >= config_.offboard_prestream) {
        command(mavlink::kCmdDoSetMode, mavlink::kMavModeFlagCustomModeEnabled,
                static_cast<float>(mavlink::kPx4MainModeOffboard));
        enter(LinkPhase::kArmingSwitch, now);
        last_command_ = now;  // the mode command just went out
      }
      break;
    case LinkPhase::kArmingSwitch:
      if (heartbeat_since_phase_ && state_.fcu_reports_armed && offboard_) {
        enter(LinkPhase::kArmed, now);
      } else if (now - phase_since_ >= config_.arm_confirm_timeout) {
        ++counters_.arm_failures;
        command(mavlink::kCmdComponentArmDisarm, 0, 0);
        enter(LinkPhase::kDisarmed, now);
      } else if (now - last_command_ >= config_.command_retry) {
        if (!offboard_) {
          command(mavlink::kCmdDoSetMode, mavlink::kMavModeFlagCustomModeEnabled,
                  static_cast<float>(mavlink::kPx4MainModeOffboard));
        }
        command(mavlink::kCmdComponentArmDisarm, 1, 0);
        last_command_ = now;
      }
      break;
    case LinkPhase::kArmed:
    case LinkPhase::kFailsafe: {
      if (heartbeat_since_phase_ && !state_.fcu_reports_armed) {
        ++counters_.fcu_disarms;
        enter(LinkPhase::kDisarmed, now);
        break;
      }
      const WatchdogVerdict v = watchdog_.check(now);
      if (v == WatchdogVerdict::kDisarm) {
        command(mavlink::kCmdComponentArmDisarm, 0, mavlink::kArmDisarmForceMagic);
        enter(LinkPhase::kDisarmed, now);
      } else if (v == WatchdogVerdict::kFailsafe && state_.phase == LinkPhase::kArmed) {
        ++counters_.watchdog_trips;
        state_.phase = LinkPhase::kFailsafe;
      }
      break;
    }
    default:
      break;
  }
}

MavSetAttitudeTarget MavlinkFcuLink::target_for_phase() const {
  MavSetAttitudeTarget t;
  t.target_system = config_.target_system;
  t.target_component = config_.target_component;
  t.type_mask = mavlink::kIgnoreAttitude;
  t.q = {1, 0, 0, 0};
  if (state_.phase == LinkPhase::kArmed) {
    t.body_roll_rate = static_cast<float>(flight_.rate[0]);
    t.body_pitch_rate = static_cast<float>(-flight_.rate[1]);
    t.body_yaw_rate = static_cast<float>(-flight_.rate[2]);
    t.thrust = static_cast<float>(config_.thrust.throttle(flight_.collective));
  } else if (state_.phase == LinkPhase::kFailsafe) {
    // Level, keeping the heading the FCU reports (NED yaw-only quaternion); rates ignored.
    const double yaw =
        state_.have_attitude && std::isfinite(state_.attitude[2]) ? state_.attitude[2] : 0.0;
    t.type_mask = mavlink::kIgnoreRollRate | mavlink::kIgnorePitchRate | mavlink::kIgnoreYawRate;
    t.q = {static_cast<float>(std::cos(yaw / 2)), 0, 0, static_cast<float>(std::sin(yaw / 2))};
    const double collective = std::min(config_.failsafe_collective, config_.limits.max_collective);
    t.thrust = static_cast<float>(config_.thrust.throttle(collective));
  }
  return t;
}

void MavlinkFcuLink::command(std::uint16_t id, float p1, float p2) {
  MavCommandLong c;
  c.command = id;
  c.param[0] = p1;
  c.param[1] = p2;
  c.target_system = config_.target_system;
  c.target_component = config_.target_component;
  write(c);
}

template <class M>
void MavlinkFcuLink::write(const M& m) {
  std::array<std::uint8_t, kMavlinkMaxFrameSize> frame;
  const std::size_t n = sender_.pack(m, frame);
  if (n == 0) {
    ++counters_.transport_errors;
    return;
  }
  const IoResult r = transport_.write(std::span(frame).first(n));
  if (r.status == IoStatus::kOk) {
    ++counters_.frames_sent;
  } else if (r.status == IoStatus::kWouldBlock) {
    ++counters_.frames_dropped;
  } else {
    ++counters_.transport_errors;
  }
}

void MavlinkFcuLink::shutdown() {
  if (state_.phase == LinkPhase::kShutdown) return;
  enter(LinkPhase::kDisarmed, TimePoint{});
  for (int i = 0; i < config_.disarm_burst_frames; ++i) {
    command(mavlink::kCmdComponentArmDisarm, 0, mavlink::kArmDisarmForceMagic);
    write(target_for_phase());  // thrust 0
  }
  transport_.flush();
  state_.phase = LinkPhase::kShutdown;
}

}  // namespace loong::fcu
