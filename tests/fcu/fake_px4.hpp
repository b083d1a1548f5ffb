#pragma once
// A fake PX4 on the other end of a real socket, for the MAVLink link tests: it records the
// SET_ATTITUDE_TARGET and COMMAND_LONG frames, enters offboard only after setpoints have been
// streamed, arms only in offboard (as PX4 does), acknowledges every command, and answers each
// setpoint with its HEARTBEAT (armed flag, PX4 main mode) and ATTITUDE.
#include <functional>
#include <vector>

#include "fcu/mavlink_frame.hpp"
#include "fcu/mavlink_messages.hpp"
#include "fcu/transport.hpp"

namespace loong::fcu::test {

class FakePx4 {
 public:
  explicit FakePx4(Transport& t) : t_(t) {}

  bool accept_arm = true;
  bool armed = false;
  bool offboard = false;
  float yaw = 0.5f;  // rad, NED

  bool pump_until(const std::function<bool()>& done, int hang_guard_ms = 5000) {
    while (!done()) {
      if (!t_.wait_readable(hang_guard_ms)) return false;
      std::uint8_t buf[2048];
      const IoResult r = t_.read(buf);
      if (r.status != IoStatus::kOk) return false;
      parser_.feed(std::span(buf, r.bytes), [&](const MavlinkFrameView& f) { handle(f); });
    }
    return true;
  }

  const std::vector<MavSetAttitudeTarget>& targets() const { return targets_; }
  const std::vector<MavCommandLong>& commands() const { return commands_; }
  std::size_t frames_received() const { return received_; }
  std::size_t frames_sent() const { return sent_; }
  const MavlinkParser& parser() const { return parser_; }

 private:
  template <class M>
  void send(const M& m) {
    std::uint8_t frame[kMavlinkMaxFrameSize];
    t_.write(std::span(frame, sender_.pack(m, frame)));
    ++sent_;
  }

  void handle(const MavlinkFrameView& f) {
    ++received_;
    if (f.header.msgid == MavSetAttitudeTarget::kId) {
      MavSetAttitudeTarget s;
      decode_payload(f.payload, s);
      targets_.push_back(s);
      MavHeartbeat hb;
      hb.type = mavlink::kMavTypeQuadrotor;
      hb.autopilot = mavlink::kMavAutopilotPx4;
      hb.base_mode = static_cast<std::uint8_t>(mavlink::kMavModeFlagCustomModeEnabled |
                                               (armed ? mavlink::kMavModeFlagSafetyArmed : 0));
      hb.custom_mode = (offboard ? mavlink::kPx4MainModeOffboard : 1u) << 16;
      send(hb);
      send(MavAttitude{1000, 0.01f, -0.02f, yaw, 0.1f, 0.2f, 0.3f});
    } else if (f.header.msgid == MavCommandLong::kId) {
      MavCommandLong c;
      decode_payload(f.payload, c);
      commands_.push_back(c);
      std::uint8_t result = 0;
      if (c.command == mavlink::kCmdDoSetMode) {
        if (!targets_.empty() && c.param[1] == mavlink::kPx4MainModeOffboard) {
          offboard = true;
        } else {
          result = 1;  // MAV_RESULT_TEMPORARILY_REJECTED: no setpoint stream yet
        }
      } else if (c.command == mavlink::kCmdComponentArmDisarm) {
        if (c.param[0] == 1.0f) {
          if (offboard && accept_arm) {
            armed = true;
          } else {
            result = 1;
          }
        } else {
          armed = false;
        }
      }
      send(MavCommandAck{c.command, result, 0, 0, 255, 190});
    }
  }

  Transport& t_;
  MavlinkParser parser_;
  MavlinkSender sender_{1, 1};
  std::vector<MavSetAttitudeTarget> targets_;
  std::vector<MavCommandLong> commands_;
  std::size_t received_ = 0, sent_ = 0;
};

}  // namespace loong::fcu::test
