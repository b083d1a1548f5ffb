#pragma once
// Software in the loop: the simulator plays the FCU behind a real local socket and the runtime's
// own wire link flies it. Per control tick:
//
//   controller setpoint -> MspFcuLink / MavlinkFcuLink (guard, sticks or SET_ATTITUDE_TARGET,
//   integer microseconds or float32 on the wire) -> TCP (MSP, like Betaflight SITL on 5761) or
//   UDP (MAVLink, like PX4 SITL) -> MspSitlServer / MavlinkSitlServer (fcu/sitl_server.hpp:
//   the FCU's rcmap, rate curve and thrust curve back to body rates + collective) -> the plant's
//   rate-loop FCU model (PlantFcu, kBodyRate) for one tick -> the vehicle's attitude and gyro
//   back to the server, which the link reads as the FCU's state.
//
// Lock step: the simulated FCU steps its plant once per setpoint frame the link sends (one per
// 10 ms tick), so the flight runs as fast as the machine allows and its result does not depend
// on the load; a link that sends nothing for hang_guard_ms ends the tick as a plant failure.
// reset() connects a fresh link, runs the whole arming sequence over the wire (throttle low,
// arm switch, ARM in STATUS; or offboard stream, DO_SET_MODE, ARM, HEARTBEAT) with the plant
// held, and starts the trial's clock once the link reports kArmed.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "fcu/fcu_link.hpp"
#include "fcu/rc_map.hpp"
#include "fcu/setpoint_guard.hpp"
#include "fcu/sitl_server.hpp"
#include "fcu/stick_mapping.hpp"
#include "fcu/transport.hpp"
#include "plant/plant_fcu.hpp"

namespace loong::plant {

enum class SitlProtocol { kMsp, kMavlink };

struct SitlConfig {
  SitlProtocol protocol = SitlProtocol::kMsp;
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;  // 0: the kernel picks one (tests); 5761 (MSP) / 14540 (MAVLink)
  fcu::MspVersion msp_version = fcu::MspVersion::kV2;
  // The FCU's rate profile and thrust curve, the same on both ends of the wire (a real setup
  // copies the FCU's settings into the link's). Empty thrust curve: quadratic, k = 1, T_max the
  // airframe's summed thrust_max.
  fcu::StickMapping sticks = default_sticks();
  fcu::RcMapConfig rc;
  // The link's setpoint guard: rates within the rate profile's reach; max_collective 0: T_max.
  fcu::SetpointLimits limits{.max_body_rate = {20.0, 20.0, 5.0}, .max_collective = 0.0};
  int hang_guard_ms = 2000;
  double level_gain = 5.0;  // 1/s: the FCU's angle mode, body rates = -gain * (roll, pitch)

  // A racing profile that reaches the MPCC's rates: roll/pitch rc_rate 1.0, super 0.83
  // (1176 deg/s = 20.5 rad/s at full stick), yaw super 0.4 (333 deg/s).
  static fcu::StickMapping default_sticks();
};

class SitlFcu final : public SimulatedFcu {
 public:
  // Throws std::invalid_argument for a bad plant configuration and std::runtime_error when the
  // socket cannot be opened (port taken) or the link configuration is invalid.
  SitlFcu(SitlConfig config, PlantConfig plant,
          GeneratedModelFunctions model = defaultGeneratedModel());
  ~SitlFcu() override;

  // Throws std::runtime_error when the arming over the wire fails.
  void reset(const Eigen::VectorXd& state) override;
  fcu::SetpointStatus send(const fcu::Setpoint& setpoint, fcu::TimePoint now) override;
  void update(fcu::TimePoint now) override;
  void request_arm(fcu::TimePoint now) override;
  void request_disarm(fcu::TimePoint now) override;
  void shutdown() override;
  // The FCU's state as the link reads it from the wire.
  const fcu::FcuState& state() const override;
  const fcu::FcuLinkCounters& counters() const override;
  const PlantStep& last_step() const override { return last_; }
  const Plant& plant() const override { return inner_.plant(); }

  std::uint16_t port() const { return server_->port(); }
  const fcu::SitlServer& server() const { return *server_; }
  // What the FCU's rate loop got on the last tick (after the wire).
  const PlantCommand& applied_command() const { return inner_.command(); }
  double arming_time() const { return arming_ticks_ * inner_.plant().tick(); }

 private:
  void connect();
  void wire_tick();  // one link update, one frame, one plant tick
  fcu::TimePoint link_now() const;

  SitlConfig config_;
  PlantFcu inner_;
  std::unique_ptr<fcu::SitlServer> server_;
  std::unique_ptr<fcu::Transport> transport_;
  std::unique_ptr<fcu::FcuLink> link_;
  PlantStep last_;
  long arming_ticks_ = 0;  // link clock ticks spent arming (before the trial's t = 0)
  long ticks_ = 0;         // plant ticks of this trial
  long link_ticks_ = 0;    // link clock ticks in all
};

}  // namespace loong::plant
