#pragma once
// The FCU side of a software-in-the-loop flight: the simulator plays a flight controller behind
// a real local socket, so the runtime's own link (MspFcuLink, MavlinkFcuLink) flies the vehicle
// over the wire exactly as it would fly Betaflight's or PX4's SITL build.
//
//   MspSitlServer      Betaflight over MSP on a TCP listener (Betaflight SITL serves 5761):
//                      SET_RAW_RC through the FCU's rcmap, rate profile and thrust curve back
//                      to body rates + collective; arms when the arm channel goes high with the
//                      throttle low; answers STATUS (ARM flag), ATTITUDE, RAW_IMU, API_VERSION;
//                      the angle-mode channel asks the vehicle to level itself.
//   MavlinkSitlServer  PX4 over MAVLink 2 on UDP: offboard on DO_SET_MODE once setpoints
//                      stream, ARM only in offboard, COMMAND_ACK for every command, a HEARTBEAT
//                      (armed flag, main mode) and ATTITUDE after setpoints; SET_ATTITUDE_TARGET
//                      body rates (FRD -> loong's FLU) and normalised thrust through the thrust
//                      curve; an attitude target (the link's failsafe) asks to level.
//
// Lock step, no clock: pump() reads and answers until one setpoint frame (SET_RAW_RC /
// SET_ATTITUDE_TARGET) has been handled or the hang guard expires, so a simulator can step its
// plant once per setpoint frame at any speed. Bytes from the wire never crash (the parsers of
// msp_frame / mavlink_frame); a malformed payload is counted and answered like the firmware.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "fcu/mavlink_frame.hpp"
#include "fcu/mavlink_messages.hpp"
#include "fcu/msp_frame.hpp"
#include "fcu/msp_messages.hpp"
#include "fcu/rc_map.hpp"
#include "fcu/setpoint.hpp"
#include "fcu/stick_mapping.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"

namespace loong::fcu {

// What the emulated FCU's rate loop is asked to do.
struct SitlCommand {
  bool armed = false;
  bool level = false;         // angle mode / attitude target: hold the vehicle level
  BodyRateSetpoint setpoint;  // loong body frame, collective [N]; zero while disarmed
};

// The vehicle as the emulated FCU's estimator sees it (from the simulator's plant).
struct SitlVehicleState {
  std::array<double, 3> attitude{};   // roll, pitch, yaw [rad], Z-Y-X, loong frame (FLU, ENU)
  std::array<double, 3> body_rate{};  // rad/s, loong body frame
};

struct SitlCounters {
  std::uint64_t setpoint_frames = 0;
  std::uint64_t replies = 0;
  std::uint64_t bad_payloads = 0;
  std::uint64_t frames_received = 0;
};

class SitlServer {
 public:
  virtual ~SitlServer() = default;
  // Reads and answers until one setpoint frame was handled (true) or hang_guard_ms passed with
  // no byte (false).
  virtual bool pump(int hang_guard_ms) = 0;
  virtual void set_vehicle(const SitlVehicleState& s) = 0;
  virtual const SitlCommand& command() const = 0;
  virtual const SitlCounters& counters() const = 0;
  virtual std::uint16_t port() const = 0;
};

struct MspSitlConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 5761;  // Betaflight SITL's MSP port; 0: the kernel picks one
  RcMapConfig rc;             // must match the link's (the FCU's `map`, AUX ranges)
  StickMapping sticks;        // the FCU's rate profile and thrust curve
};

class MspSitlServer final : public SitlServer {
 public:
  // Listens at once; nullptr and `error` when the port is taken or the map/profile is invalid.
  static std::unique_ptr<MspSitlServer> create(const MspSitlConfig& config, std::string* error);
  bool pump(int hang_guard_ms) override;
  void set_vehicle(const SitlVehicleState& s) override { vehicle_ = s; }
  const SitlCommand& command() const override { return command_; }
  const SitlCounters& counters() const override { return counters_; }
  std::uint16_t port() const override { return listener_->port(); }
  bool connected() const { return client_ != nullptr; }

 private:
  MspSitlServer(const MspSitlConfig& config, const RcMap& map,
                std::unique_ptr<TcpListener> listener);
  void handle(const MspFrameView& f, bool& got_setpoint);
  void reply(const MspFrameView& f, std::span<const std::uint8_t> payload, bool error = false);
  void apply_rc(const MspRc& rc);

  MspSitlConfig config_;
  RcMap map_;
  std::unique_ptr<TcpListener> listener_;
  std::unique_ptr<TcpTransport> client_;
  MspParser parser_;
  SitlCommand command_;
  SitlVehicleState vehicle_;
  SitlCounters counters_;
};

struct MavlinkSitlConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 14540;  // PX4 SITL's offboard API port; 0: the kernel picks one
  ThrustCurve thrust;          // PX4's normalised thrust -> N (the link's curve)
  std::uint8_t sysid = 1, compid = 1;
  int heartbeat_every = 10;  // setpoint frames per HEARTBEAT
};

class MavlinkSitlServer final : public SitlServer {
 public:
  static std::unique_ptr<MavlinkSitlServer> create(const MavlinkSitlConfig& config,
                                                   std::string* error);
  bool pump(int hang_guard_ms) override;
  void set_vehicle(const SitlVehicleState& s) override { vehicle_ = s; }
  const SitlCommand& command() const override { return command_; }
  const SitlCounters& counters() const override { return counters_; }
  std::uint16_t port() const override { return udp_->local_port(); }
  bool offboard() const { return offboard_; }

 private:
  MavlinkSitlServer(const MavlinkSitlConfig& config, std::unique_ptr<UdpTransport> udp);
  void handle(const MavlinkFrameView& f, bool& got_setpoint);
  template <class M>
  void send(const M& m);
  void send_heartbeat();

  MavlinkSitlConfig config_;
  std::unique_ptr<UdpTransport> udp_;
  MavlinkParser parser_;
  MavlinkSender sender_;
  SitlCommand command_;
  SitlVehicleState vehicle_;
  SitlCounters counters_;
  bool offboard_ = false;
  bool streamed_ = false;
  std::uint64_t since_heartbeat_ = 0;
};

}  // namespace loong::fcu
