#pragma once
// The FCU seam: "send a typed setpoint, read the FCU's state". One implementation per wire
// protocol (MspFcuLink for Betaflight; a simulated plant can implement the same interface).
//
// Time is passed in, never read inside: the caller's loop owns the clock, so the watchdog and
// the arming sequence are deterministic under test and the same code runs at any rate.
//
// Life cycle (LinkPhase): kDisarmed -> request_arm() -> kArming (throttle low, then the arm
// switch, until the FCU itself reports ARM) -> kArmed (setpoints accepted, watchdog running)
// -> kFailsafe (no fresh setpoint for the watchdog timeout: the FCU is told to level and the
// throttle is set to hover-or-descend; latched) -> kDisarmed (after the failsafe's disarm
// time, on request_disarm(), or when the FCU reports it disarmed itself). shutdown() sends a
// burst of disarm frames and ends in kShutdown, from which nothing is sent again.
#include <array>
#include <chrono>
#include <cstdint>

#include "fcu/setpoint.hpp"

namespace loong::fcu {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;

enum class LinkPhase : std::uint8_t {
  kDisarmed,
  kArmingThrottleLow,
  kArmingSwitch,
  kArmed,
  kFailsafe,
  kShutdown,
};

const char* to_string(LinkPhase p);

enum class SetpointStatus : std::uint8_t {
  kAccepted,
  kClamped,             // accepted after limiting to the configured ranges
  kRejectedNonFinite,   // NaN or infinity anywhere: nothing of it is used
  kRejectedShape,       // e.g. a rotor count the link cannot send
  kRejectedNotArmed,    // only kArmed takes setpoints (failsafe is latched)
  kRejectedUnsupported  // this link or firmware cannot send that setpoint type
};

const char* to_string(SetpointStatus s);

inline bool accepted(SetpointStatus s) {
  return s == SetpointStatus::kAccepted || s == SetpointStatus::kClamped;
}

struct FcuState {
  LinkPhase phase = LinkPhase::kDisarmed;
  bool fcu_reports_armed = false;  // from the FCU's own status message
  bool have_status = false;
  bool have_attitude = false;
  std::array<double, 3> attitude{};  // roll, pitch, yaw [rad] as the FCU reports them
  bool have_body_rate = false;
  std::array<double, 3> body_rate{};  // [rad/s], loong body frame (x fwd, y left, z up)
  TimePoint last_rx{};                // last valid frame from the FCU
  // A valid frame from the FCU within the link's fcu_timeout. A dead link cannot be made safe
  // from this side (nothing reaches the FCU either; its own receiver failsafe takes over):
  // this tells the runtime to stop flying on the FCU's stale state.
  bool fcu_alive = false;
};

struct FcuLinkCounters {
  std::uint64_t setpoints_accepted = 0;
  std::uint64_t setpoints_clamped = 0;
  std::uint64_t setpoints_rejected = 0;
  std::uint64_t watchdog_trips = 0;
  std::uint64_t arm_failures = 0;  // the FCU did not confirm ARM in time
  std::uint64_t fcu_disarms = 0;   // the FCU reported disarmed while we were armed
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;  // transport refused (full or no peer)
  std::uint64_t transport_errors = 0;
  std::uint64_t error_replies = 0;     // the FCU answered "unknown command"
  std::uint64_t invalid_messages = 0;  // well-framed but unusable (e.g. a NaN attitude)
};

class FcuLink {
 public:
  virtual ~FcuLink() = default;

  // Validates, clamps and stores a setpoint; it goes out on the next update(). Only a
  // non-rejected setpoint feeds the watchdog.
  virtual SetpointStatus send(const Setpoint& setpoint, TimePoint now) = 0;
  // Reads what the FCU sent, runs the arming sequence and the watchdog, sends the periodic
  // frames. Call at least as often as the configured send period.
  virtual void update(TimePoint now) = 0;
  virtual void request_arm(TimePoint now) = 0;
  virtual void request_disarm(TimePoint now) = 0;
  // Disarm burst; afterwards the link sends nothing.
  virtual void shutdown() = 0;

  virtual const FcuState& state() const = 0;
  virtual const FcuLinkCounters& counters() const = 0;
};

}  // namespace loong::fcu
