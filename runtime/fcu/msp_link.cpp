#include "fcu/msp_link.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace loong::fcu {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

}  // namespace

const char* to_string(LinkPhase p) {
  switch (p) {
    case LinkPhase::kDisarmed:
      return "disarmed";
    case LinkPhase::kArmingThrottleLow:
      return "arming (throttle low)";
    case LinkPhase::kArmingSwitch:
      return "arming (switch)";
    case LinkPhase::kArmed:
      return "armed";
    case LinkPhase::kFailsafe:
      return "failsafe";
    case LinkPhase::kShutdown:
      return "shutdown";
  }
  return "?";
}

const char* to_string(SetpointStatus s) {
  switch (s) {
    case SetpointStatus::kAccepted:
      return "accepted";
    case SetpointStatus::kClamped:
      return "clamped";
    case SetpointStatus::kRejectedNonFinite:
      return "not finite";
    case SetpointStatus::kRejectedShape:
      return "wrong rotor count";
    case SetpointStatus::kRejectedNotArmed:
      return "not armed";
    case SetpointStatus::kRejectedUnsupported:
      return "setpoint kind not supported by this FCU";
  }
  return "?";
}

std::unique_ptr<MspFcuLink> MspFcuLink::create(const MspLinkConfig& config, Transport& transport,
                                               std::string* error) {
  const auto fail = [&](const std::string& why) -> std::unique_ptr<MspFcuLink> {
    if (error) *error = "msp link: " + why;
    return nullptr;
  };
  std::string map_error;
  const auto map = RcMap::make(config.rc, &map_error);
  if (!map) return fail(map_error);
  if (!config.sticks.roll.valid() || !config.sticks.pitch.valid() || !config.sticks.yaw.valid()) {
    return fail("rate profile out of range");
  }
  if (!config.sticks.thrust.valid()) return fail("no collective thrust curve");
  if (config.allow_set_motor && !config.limits.rotor_count) return fail("rotor_count is 0");
  if (config.allow_set_motor && config.limits.rotor_count > msp::kMotorCount)
    return fail("SET_MOTOR carries at most 8 motors");
  if (config.allow_set_motor && !config.rotor_thrust.valid()) return fail("no rotor thrust curve");
  if (!std::isfinite(config.failsafe_collective) || config.failsafe_collective < 0) {
    return fail("failsafe_collective must be finite and >= 0");
  }
  if (config.send_period.count() <= 0 || config.poll_period.count() <= 0 ||
      config.watchdog.timeout.count() <= 0) {
    return fail("periods and the watchdog timeout must be > 0");
  }
  return std::unique_ptr<MspFcuLink>(new MspFcuLink(config, *map, transport));
}

MspFcuLink::MspFcuLink(const MspLinkConfig& config, const RcMap& map, Transport& transport)
    : config_(config), map_(map), transport_(transport), watchdog_(config.watchdog) {}

SetpointStatus MspFcuLink::send(const Setpoint& setpoint, TimePoint now) {
  const auto reject = [&](SetpointStatus s) {
    ++counters_.setpoints_rejected;
    return s;
  };
  if (state_.phase != LinkPhase::kArmed) return reject(SetpointStatus::kRejectedNotArmed);
  if (std::holds_alternative<RotorThrustSetpoint>(setpoint) && !config_.allow_set_motor) {
    return reject(SetpointStatus::kRejectedUnsupported);
  }
  Setpoint sp = setpoint;
  const SetpointStatus s = guard_setpoint(sp, config_.limits);
  if (!accepted(s)) return reject(s);
  if (const auto* b = std::get_if<BodyRateSetpoint>(&sp)) {
    flight_command_ = body_rate_to_sticks(config_.sticks, *b);
    have_motor_command_ = false;
  } else {
    const auto& r = std::get<RotorThrustSetpoint>(sp);
    motor_command_ = MspMotors{};
    for (std::size_t i = 0; i < msp::kMotorCount; ++i) motor_command_.values[i] = 1000;
    for (std::size_t i = 0; i < r.count && i < msp::kMotorCount; ++i) {
      const double u = config_.rotor_thrust.throttle(r.thrust[i]);
      motor_command_.values[i] = static_cast<std::uint16_t>(1000 + std::lround(1000 * u));
    }
    have_motor_command_ = true;
    flight_command_ = StickCommand{};
    flight_command_.arm = true;
  }
  watchdog_.feed(now);
  ++(s == SetpointStatus::kClamped ? counters_.setpoints_clamped : counters_.setpoints_accepted);
  return s;
}

void MspFcuLink::request_arm(TimePoint now) {
  if (state_.phase == LinkPhase::kDisarmed) enter(LinkPhase::kArmingThrottleLow, now);
}

void MspFcuLink::request_disarm(TimePoint now) {
  if (state_.phase != LinkPhase::kShutdown) enter(LinkPhase::kDisarmed, now);
}

void MspFcuLink::enter(LinkPhase p, TimePoint now) {
  state_.phase = p;
  phase_since_ = now;
  status_since_phase_ = false;
  if (p == LinkPhase::kArmed) {
    watchdog_.start(now);
    flight_command_ = StickCommand{};
    flight_command_.arm = true;  // armed at idle until the first setpoint
    have_motor_command_ = false;
  } else if (p != LinkPhase::kFailsafe) {
    watchdog_.reset();
    have_motor_command_ = false;
  }
}

void MspFcuLink::update(TimePoint now) {
  if (state_.phase == LinkPhase::kShutdown) return;
  receive(now);
  state_.fcu_alive = state_.last_rx != TimePoint{} && now - state_.last_rx < config_.fcu_timeout;
  advance(now);
  if (!rc_sent_ || now - last_rc_time_ >= config_.send_period) {
    send_rc(command_for_phase());
    if (have_motor_command_ && state_.phase == LinkPhase::kArmed) {
      std::array<std::uint8_t, 2 * msp::kMotorCount> payload{};
      write_frame(msp::kSetMotor,
                  std::span(payload).first(encode_set_motor(motor_command_, payload)));
    }
    rc_sent_ = true;
    last_rc_time_ = now;
  }
  if (!polled_ || now - last_poll_time_ >= config_.poll_period) {
    if (api_.major == 0) send_request(msp::kApiVersion);
    send_request(msp::kStatus);
    send_request(msp::kAttitude);
    send_request(msp::kRawImu);
    polled_ = true;
    last_poll_time_ = now;
  }
}

void MspFcuLink::receive(TimePoint now) {
  std::array<std::uint8_t, 512> buf;
  bool got = false;
  for (int reads = 0; reads < 64; ++reads) {  // bounded: a flooding peer cannot stall the loop
    const IoResult r = transport_.read(buf);
    if (r.status == IoStatus::kWouldBlock) break;
    if (r.status != IoStatus::kOk) {
      ++counters_.transport_errors;
      break;
    }
    got = true;
    parser_.feed(std::span(buf).first(r.bytes), [&](const MspFrameView& f) { handle(f, now); });
  }
  if (got) {
    last_byte_time_ = now;
  } else if (now - last_byte_time_ >= config_.rx_stale) {
    parser_.abandon();  // a frame cut mid-way must not hold the ones behind it
    MspFrameView f;
    while (parser_.next(f)) handle(f, now);
  }
}

void MspFcuLink::handle(const MspFrameView& f, TimePoint now) {
  if (f.direction == MspDirection::kRequest) return;  // our own echo or a confused peer
  state_.last_rx = now;
  if (f.direction == MspDirection::kError) {
    ++counters_.error_replies;
    return;
  }
  switch (f.command) {
    case msp::kApiVersion:
      decode_api_version(f.payload, api_);
      break;
    case msp::kStatus: {
      MspStatus s;
      if (!decode_status(f.payload, s)) break;
      status_ = s;
      state_.have_status = true;
      state_.fcu_reports_armed = s.armed();
      status_since_phase_ = true;
      break;
    }
    case msp::kAttitude: {
      MspAttitude a;
      if (!decode_attitude(f.payload, a)) break;
      state_.have_attitude = true;
      state_.attitude = {a.roll_decideg * 0.1 * kRadPerDeg, a.pitch_decideg * 0.1 * kRadPerDeg,
                         a.yaw_deg * kRadPerDeg};
      break;
    }
    case msp::kRawImu: {
      MspRawImu m;
      if (!decode_raw_imu(f.payload, m)) break;
      state_.have_body_rate = true;
      state_.body_rate = {m.gyro[0] * kRadPerDeg, m.gyro[1] * kRadPerDeg, m.gyro[2] * kRadPerDeg};
      break;
    }
    default:
      break;  // acknowledgements of SET_RAW_RC / SET_MOTOR
  }
}

void MspFcuLink::advance(TimePoint now) {
  switch (state_.phase) {
    case LinkPhase::kArmingThrottleLow:
      if (now - phase_since_ >= config_.throttle_low_time) enter(LinkPhase::kArmingSwitch, now);
      break;
    case LinkPhase::kArmingSwitch:
      if (status_since_phase_ && state_.fcu_reports_armed) {
        enter(LinkPhase::kArmed, now);
      } else if (now - phase_since_ >= config_.arm_confirm_timeout) {
        ++counters_.arm_failures;
        enter(LinkPhase::kDisarmed, now);
      }
      break;
    case LinkPhase::kArmed:
    case LinkPhase::kFailsafe: {
      if (status_since_phase_ && !state_.fcu_reports_armed) {
        ++counters_.fcu_disarms;
        enter(LinkPhase::kDisarmed, now);
        break;
      }
      const WatchdogVerdict v = watchdog_.check(now);
      if (v == WatchdogVerdict::kDisarm) {
        enter(LinkPhase::kDisarmed, now);
      } else if (v == WatchdogVerdict::kFailsafe && state_.phase == LinkPhase::kArmed) {
        ++counters_.watchdog_trips;
        state_.phase = LinkPhase::kFailsafe;  // same phase clock: keep the STATUS tracking
        have_motor_command_ = false;
      }
      break;
    }
    default:
      break;
  }
}

StickCommand MspFcuLink::command_for_phase() const {
  StickCommand c;  // centred, throttle low, disarmed
  switch (state_.phase) {
    case LinkPhase::kArmingSwitch:
      c.arm = true;
      break;
    case LinkPhase::kArmed:
      c = flight_command_;
      break;
    case LinkPhase::kFailsafe: {
      c.arm = true;
      c.angle_mode = true;
      c.throttle_low = false;
      const double collective =
          std::min(config_.failsafe_collective, config_.limits.max_collective);
      c.throttle = config_.sticks.thrust.throttle(collective);
      break;
    }
    default:
      break;
  }
  return c;
}

void MspFcuLink::send_rc(const StickCommand& c) {
  last_rc_ = map_.channels(c);
  std::array<std::uint8_t, 2 * msp::kMaxRcChannels> payload{};
  write_frame(msp::kSetRawRc, std::span(payload).first(encode_rc_channels(last_rc_, payload)));
}

void MspFcuLink::send_request(std::uint16_t command) {
  write_frame(command, {});
}

void MspFcuLink::write_frame(std::uint16_t command, std::span<const std::uint8_t> payload) {
  std::array<std::uint8_t, kMspV2HeaderSize + 64 + 1> frame;
  const std::size_t n =
      encode_msp_frame(config_.version, MspDirection::kRequest, command, payload, frame);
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

void MspFcuLink::shutdown() {
  if (state_.phase == LinkPhase::kShutdown) return;
  enter(LinkPhase::kDisarmed, TimePoint{});
  for (int i = 0; i < config_.disarm_burst_frames; ++i) send_rc(StickCommand{});
  transport_.flush();
  state_.phase = LinkPhase::kShutdown;
}

}  // namespace loong::fcu
