#pragma once
// The command watchdog: fed with the time of each accepted setpoint, it trips when the newest
// is `timeout` old (100 ms by default: ten missed cycles of a 100 Hz controller), and asks for
// a disarm `disarm_after` later. The trip is latched until reset(): a controller that comes
// back after a failure does not silently take over a vehicle that is already descending.
#include <chrono>

#include "fcu/fcu_link.hpp"

namespace loong::fcu {

struct WatchdogConfig {
  std::chrono::nanoseconds timeout = std::chrono::milliseconds(100);
  std::chrono::nanoseconds disarm_after = std::chrono::seconds(3);  // after the trip
};

enum class WatchdogVerdict : std::uint8_t { kFresh, kFailsafe, kDisarm };

class CommandWatchdog {
 public:
  explicit CommandWatchdog(const WatchdogConfig& config = {}) : config_(config) {}

  // Starts watching at `now` (as if a setpoint had just arrived).
  void start(TimePoint now);
  void feed(TimePoint now);
  // kFresh until now - last feed >= timeout; then kFailsafe (latched, trip time = the moment
  // the timeout expired, not the moment of the check); kDisarm from trip + disarm_after.
  WatchdogVerdict check(TimePoint now);
  void reset() { running_ = tripped_ = false; }

  bool tripped() const { return tripped_; }
  TimePoint trip_time() const { return trip_time_; }
  TimePoint last_feed() const { return last_feed_; }
  const WatchdogConfig& config() const { return config_; }

 private:
  WatchdogConfig config_;
  bool running_ = false;
  bool tripped_ = false;
  TimePoint last_feed_{};
  TimePoint trip_time_{};
};

}  // namespace loong::fcu
