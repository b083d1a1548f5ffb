#include "fcu/command_watchdog.hpp"

namespace loong::fcu {

void CommandWatchdog::start(TimePoint now) {
  running_ = true;
  tripped_ = false;
  last_feed_ = now;
}

void CommandWatchdog::feed(TimePoint now) {
  if (!running_ || tripped_) return;
  if (now > last_feed_) last_feed_ = now;
}

WatchdogVerdict CommandWatchdog::check(TimePoint now) {
  if (!running_) return WatchdogVerdict::kFresh;
  if (!tripped_ && now - last_feed_ >= config_.timeout) {
    tripped_ = true;
    trip_time_ = last_feed_ + config_.timeout;
  }
  if (!tripped_) return WatchdogVerdict::kFresh;
  return now - trip_time_ >= config_.disarm_after ? WatchdogVerdict::kDisarm
                                                  : WatchdogVerdict::kFailsafe;
}

}  // namespace loong::fcu
