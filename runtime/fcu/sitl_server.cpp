#include "fcu/sitl_server.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace loong::fcu {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr int kArmLowUs = 1700;  // Betaflight's usual ARM range 1700..2100 (the link sends 1900)

std::int16_t clamp_i16(double v) {
  if (!std::isfinite(v)) return 0;
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0, 32767.0)));
}

// A stick channel [us] back to the deflection the link meant (rc_map.hpp's mapping inverted).
double deflection(int us, int deadband) {
  const int v = us - 1500;
  const int mag = std::abs(v) - deadband;
  if (mag <= 0) return 0.0;
  const double d = std::min(1.0, static_cast<double>(mag) / (500 - deadband));
  return v < 0 ? -d : d;
}

}  // namespace

std::unique_ptr<MspSitlServer> MspSitlServer::create(const MspSitlConfig& config,
                                                     std::string* error) {
  std::string why;
  const auto map = RcMap::make(config.rc, &why);
  if (!map) {
    if (error) *error = "msp sitl: " + why;
    return nullptr;
  }
  if (!config.sticks.roll.valid() || !config.sticks.pitch.valid() || !config.sticks.yaw.valid() ||
      !config.sticks.thrust.valid()) {
    if (error) *error = "msp sitl: rate profile out of range or no thrust curve";
    return nullptr;
  }
  auto listener = TcpListener::listen(config.host, config.port, &why);
  if (!listener) {
    if (error) *error = "msp sitl: " + why;
    return nullptr;
  }
  return std::unique_ptr<MspSitlServer>(new MspSitlServer(config, *map, std::move(listener)));
}

MspSitlServer::MspSitlServer(const MspSitlConfig& config, const RcMap& map,
                             std::unique_ptr<TcpListener> listener)
    : config_(config), map_(map), listener_(std::move(listener)) {}

bool MspSitlServer::pump(int hang_guard_ms) {
  if (!client_) {
    if (!listener_->wait_acceptable(hang_guard_ms)) return false;
    client_ = listener_->accept();
    if (!client_) return false;
  }
  bool got = false;
  while (!got) {
    if (!client_->wait_readable(hang_guard_ms)) return false;
    std::uint8_t buf[512];
    const IoResult r = client_->read(buf);
    if (r.status == IoStatus::kWouldBlock) continue;
    if (r.status != IoStatus::kOk) {
      client_.reset();  // the link went away: wait for the next one
      parser_ = MspParser{};
      return false;
    }
    parser_.feed(std::span(buf, r.bytes), [&](const MspFrameView& f) { handle(f, got); });
  }
  client_->flush();
  return true;
}

void MspSitlServer::reply(const MspFrameView& f, std::span<const std::uint8_t> payload,
                          bool error) {
  std::uint8_t frame[kMspMaxFrameSize];
  const std::size_t n = encode_msp_frame(
      f.version, error ? MspDirection::kError : MspDirection::kReply, f.command, payload, frame);
  if (n && client_) client_->write(std::span(frame, n));
  ++counters_.replies;
}

void MspSitlServer::apply_rc(const MspRc& rc) {
  const auto ch = [&](std::size_t i) { return i < rc.count ? int(rc.channels[i]) : 1500; };
  const RcMapConfig& c = config_.rc;
  const int throttle_us = ch(map_.channel_of(RcFunction::kThrottle));
  const bool arm_high = ch(map_.arm_channel()) >= kArmLowUs;
  if (!arm_high) {
    command_.armed = false;
  } else if (!command_.armed && throttle_us < c.min_check_us) {
    command_.armed = true;  // Betaflight arms only with the throttle low
  }
  command_.level = map_.has_angle_channel() && ch(map_.angle_channel()) >= kArmLowUs;
  StickCommand s;
  s.roll = deflection(ch(map_.channel_of(RcFunction::kRoll)), c.deadband_us);
  s.pitch = deflection(ch(map_.channel_of(RcFunction::kPitch)), c.deadband_us);
  s.yaw = deflection(ch(map_.channel_of(RcFunction::kYaw)), c.yaw_deadband_us);
  const double u = std::clamp(
      static_cast<double>(throttle_us - c.min_check_us) / (2000 - c.min_check_us), 0.0, 1.0);
  command_.setpoint = BodyRateSetpoint{};
  if (command_.armed) {
    command_.setpoint.rate = sticks_to_body_rate(config_.sticks, s);
    command_.setpoint.collective =
        throttle_us < c.min_check_us ? 0.0 : config_.sticks.thrust.thrust(u);
  }
}

void MspSitlServer::handle(const MspFrameView& f, bool& got_setpoint) {
  ++counters_.frames_received;
  if (f.direction != MspDirection::kRequest) return;
  std::uint8_t out[64];
  switch (f.command) {
    case msp::kSetRawRc: {
      MspRc rc;
      if (!decode_rc_channels(f.payload, rc)) {
        ++counters_.bad_payloads;
        reply(f, {}, true);
        return;
      }
      apply_rc(rc);
      ++counters_.setpoint_frames;
      got_setpoint = true;
      reply(f, {});
      return;
    }
    case msp::kStatus: {
      MspStatus s;
      s.cycle_time_us = 125;
      s.sensors = 0x21;
      s.mode_flags = command_.armed ? msp::kModeArm : 0;
      s.has_extended = true;
      reply(f, std::span(out, encode_status(s, out)));
      return;
    }
    case msp::kAttitude: {
      // Betaflight's axes (FRD body, NED heading): pitch nose up and yaw clockwise are positive.
      MspAttitude a;
      a.roll_decideg = clamp_i16(vehicle_.attitude[0] * kDegPerRad * 10.0);
      a.pitch_decideg = clamp_i16(-vehicle_.attitude[1] * kDegPerRad * 10.0);
      double heading = std::fmod(-vehicle_.attitude[2] * kDegPerRad, 360.0);
      if (heading < 0) heading += 360.0;
      a.yaw_deg = clamp_i16(heading);
      reply(f, std::span(out, encode_attitude(a, out)));
      return;
    }
    case msp::kRawImu: {
      MspRawImu m;  // gyro in deg/s, in the link's (loong's) body axes
      for (int i = 0; i < 3; ++i) m.gyro[i] = clamp_i16(vehicle_.body_rate[i] * kDegPerRad);
      reply(f, std::span(out, encode_raw_imu(m, out)));
      return;
    }
    case msp::kApiVersion:
      reply(f, std::span(out, encode_api_version({0, 1, 46}, out)));
      return;
    default:
      reply(f, {}, true);  // "$M!": unknown command
  }
}

std::unique_ptr<MavlinkSitlServer> MavlinkSitlServer::create(const MavlinkSitlConfig& config,
                                                             std::string* error) {
  if (!config.thrust.valid() || config.heartbeat_every < 1) {
    if (error) *error = "mavlink sitl: no thrust curve or heartbeat_every < 1";
    return nullptr;
  }
  UdpConfig u;
  u.local_host = config.host;
  u.local_port = config.port;
  std::string why;
  auto udp = UdpTransport::open(u, &why);
  if (!udp) {
    if (error) *error = "mavlink sitl: " + why;
    return nullptr;
  }
  return std::unique_ptr<MavlinkSitlServer>(new MavlinkSitlServer(config, std::move(udp)));
}

MavlinkSitlServer::MavlinkSitlServer(const MavlinkSitlConfig& config,
                                     std::unique_ptr<UdpTransport> udp)
    : config_(config), udp_(std::move(udp)), sender_(config.sysid, config.compid) {}

template <class M>
void MavlinkSitlServer::send(const M& m) {
  std::uint8_t frame[kMavlinkMaxFrameSize];
  const std::size_t n = sender_.pack(m, frame);
  if (n) udp_->write(std::span(frame, n));
  ++counters_.replies;
}

void MavlinkSitlServer::send_heartbeat() {
  MavHeartbeat hb;
  hb.type = mavlink::kMavTypeQuadrotor;
  hb.autopilot = mavlink::kMavAutopilotPx4;
  hb.base_mode = static_cast<std::uint8_t>(mavlink::kMavModeFlagCustomModeEnabled |
                                           (command_.armed ? mavlink::kMavModeFlagSafetyArmed : 0));
  hb.custom_mode = (offboard_ ? mavlink::kPx4MainModeOffboard : 1u) << 16;
  hb.system_status = mavlink::kMavStateActive;
  send(hb);
  since_heartbeat_ = 0;
}

bool MavlinkSitlServer::pump(int hang_guard_ms) {
  bool got = false;
  while (!got) {
    if (!udp_->wait_readable(hang_guard_ms)) return false;
    std::uint8_t buf[2048];
    const IoResult r = udp_->read(buf);
    if (r.status == IoStatus::kWouldBlock) continue;
    if (r.status != IoStatus::kOk) return false;
    parser_.feed(std::span(buf, r.bytes), [&](const MavlinkFrameView& f) { handle(f, got); });
  }
  return true;
}

void MavlinkSitlServer::handle(const MavlinkFrameView& f, bool& got_setpoint) {
  ++counters_.frames_received;
  if (f.header.msgid == MavSetAttitudeTarget::kId) {
    MavSetAttitudeTarget t;
    if (!decode_payload(f.payload, t)) {
      ++counters_.bad_payloads;
      return;
    }
    streamed_ = true;
    ++counters_.setpoint_frames;
    got_setpoint = true;
    const bool rates = (t.type_mask & mavlink::kIgnoreAttitude) != 0;
    const bool finite = std::isfinite(t.body_roll_rate) && std::isfinite(t.body_pitch_rate) &&
                        std::isfinite(t.body_yaw_rate) && std::isfinite(t.thrust);
    command_.setpoint = BodyRateSetpoint{};
    command_.level = command_.armed && offboard_ && !rates;
    if (!finite) ++counters_.bad_payloads;  // PX4 drops such a setpoint: zero rates, no thrust
    if (command_.armed && offboard_ && finite) {
      if (rates)  // FRD -> loong's FLU body axes
        command_.setpoint.rate = {t.body_roll_rate, -double(t.body_pitch_rate),
                                  -double(t.body_yaw_rate)};
      command_.setpoint.collective = config_.thrust.thrust(std::clamp(double(t.thrust), 0.0, 1.0));
    }
    MavAttitude a;  // FRD / NED
    a.roll = static_cast<float>(vehicle_.attitude[0]);
    a.pitch = static_cast<float>(-vehicle_.attitude[1]);
    a.yaw = static_cast<float>(-vehicle_.attitude[2]);
    a.rollspeed = static_cast<float>(vehicle_.body_rate[0]);
    a.pitchspeed = static_cast<float>(-vehicle_.body_rate[1]);
    a.yawspeed = static_cast<float>(-vehicle_.body_rate[2]);
    send(a);
    if (++since_heartbeat_ >= static_cast<std::uint64_t>(config_.heartbeat_every)) send_heartbeat();
  } else if (f.header.msgid == MavCommandLong::kId) {
    MavCommandLong c;
    if (!decode_payload(f.payload, c)) {
      ++counters_.bad_payloads;
      return;
    }
    std::uint8_t result = mavlink::kMavResultAccepted;
    if (c.command == mavlink::kCmdDoSetMode) {
      if (streamed_ && c.param[1] == float(mavlink::kPx4MainModeOffboard))
        offboard_ = true;
      else
        result = 1;  // MAV_RESULT_TEMPORARILY_REJECTED: offboard needs a setpoint stream first
    } else if (c.command == mavlink::kCmdComponentArmDisarm) {
      if (c.param[0] == 1.0f) {
        if (offboard_)
          command_.armed = true;
        else
          result = 1;
      } else {
        command_.armed = false;
        command_.setpoint = BodyRateSetpoint{};
      }
    } else {
      result = 3;  // MAV_RESULT_UNSUPPORTED
    }
    send(MavCommandAck{c.command, result, 0, 0, f.header.sysid, f.header.compid});
    send_heartbeat();  // the new state at once (PX4 reports it in its next HEARTBEAT)
  }
}

}  // namespace loong::fcu
