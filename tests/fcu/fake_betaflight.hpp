#pragma once
// A fake Betaflight on the other end of a real socket, for the link tests: it parses the MSP
// requests, records every SET_RAW_RC channel list, arms when the arm channel goes high while
// the throttle is low (as Betaflight's arming checks demand) and answers STATUS with the ARM
// flag, ATTITUDE, RAW_IMU and API_VERSION like the firmware does.
#include <functional>
#include <vector>

#include "fcu/msp_frame.hpp"
#include "fcu/msp_messages.hpp"
#include "fcu/transport.hpp"

namespace loong::fcu::test {

class FakeBetaflight {
 public:
  explicit FakeBetaflight(Transport& t) : t_(t) {}

  bool accept_arm = true;
  std::size_t arm_channel = 4, throttle_channel = 2;
  bool armed = false;
  MspAttitude attitude{15, -20, 90};

  // Reads and answers until `done()` holds; false if the hang guard expired first.
  bool pump_until(const std::function<bool()>& done, int hang_guard_ms = 5000) {
    while (!done()) {
      if (!t_.wait_readable(hang_guard_ms)) return false;
      std::uint8_t buf[1024];
      const IoResult r = t_.read(buf);
      if (r.status != IoStatus::kOk) return false;
      parser_.feed(std::span(buf, r.bytes), [&](const MspFrameView& f) { handle(f); });
    }
    return true;
  }

  void send_raw(std::span<const std::uint8_t> bytes) { t_.write(bytes); }

  const std::vector<MspRc>& rc_frames() const { return rc_; }
  std::size_t frames_received() const { return received_; }
  std::size_t replies_sent() const { return replies_; }
  std::size_t set_motor_frames() const { return motors_.size(); }
  const std::vector<MspMotors>& motor_frames() const { return motors_; }

 private:
  void reply(std::uint16_t cmd, std::span<const std::uint8_t> payload, bool error = false) {
    std::uint8_t frame[kMspMaxFrameSize];
    const std::size_t n = encode_msp_frame(
        version_, error ? MspDirection::kError : MspDirection::kReply, cmd, payload, frame);
    t_.write(std::span(frame, n));
    ++replies_;
  }

  void handle(const MspFrameView& f) {
    ++received_;
    version_ = f.version;
    std::uint8_t out[64];
    switch (f.command) {
      case msp::kSetRawRc: {
        MspRc rc;
        if (!decode_rc_channels(f.payload, rc)) {
          reply(f.command, {}, true);
          return;
        }
        rc_.push_back(rc);
        const bool arm_high = rc.channels[arm_channel] >= 1700;
        if (!arm_high) {
          armed = false;
        } else if (!armed && accept_arm && rc.channels[throttle_channel] < 1050) {
          armed = true;
        }
        reply(f.command, {});
        return;
      }
      case msp::kSetMotor: {
        MspMotors m;
        if (decode_set_motor(f.payload, m)) motors_.push_back(m);
        reply(f.command, {});
        return;
      }
      case msp::kStatus: {
        MspStatus s;
        s.cycle_time_us = 125;
        s.sensors = 0x21;
        s.mode_flags = armed ? msp::kModeArm : 0;
        s.has_extended = true;
        s.arming_disable_count = 26;
        reply(f.command, std::span(out, encode_status(s, out)));
        return;
      }
      case msp::kAttitude:
        reply(f.command, std::span(out, encode_attitude(attitude, out)));
        return;
      case msp::kRawImu: {
        MspRawImu m;
        m.gyro = {10, -20, 30};
        reply(f.command, std::span(out, encode_raw_imu(m, out)));
        return;
      }
      case msp::kApiVersion:
        reply(f.command, std::span(out, encode_api_version({0, 1, 45}, out)));
        return;
      default:
        reply(f.command, {}, true);  // Betaflight's "$M!" for an unknown command
    }
  }

  Transport& t_;
  MspParser parser_;
  MspVersion version_ = MspVersion::kV1;
  std::vector<MspRc> rc_;
  std::vector<MspMotors> motors_;
  std::size_t received_ = 0, replies_ = 0;
};

}  // namespace loong::fcu::test
