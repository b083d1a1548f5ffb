#include "fcu/rc_map.hpp"

#include <algorithm>
#include <cmath>

namespace loong::fcu {
namespace {

constexpr int kMid = 1500, kLow = 1000, kHigh = 2000;

std::uint16_t clamp_us(double us) {
  if (!std::isfinite(us)) return kMid;
  return static_cast<std::uint16_t>(
      std::clamp(std::lround(us), static_cast<long>(kLow), static_cast<long>(kHigh)));
}

std::uint16_t stick_us(double d, int deadband) {
  if (!std::isfinite(d)) return kMid;
  d = std::clamp(d, -1.0, 1.0);
  if (d == 0) return kMid;
  const double mag = deadband + std::abs(d) * (500 - deadband);
  return clamp_us(kMid + (d < 0 ? -mag : mag));
}

}  // namespace

std::optional<RcMap> RcMap::make(const RcMapConfig& config, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<RcMap> {
    if (error) *error = "rcmap '" + config.map + "': " + why;
    return std::nullopt;
  };
  if (config.channel_count < 4 || config.channel_count > msp::kMaxRcChannels) {
    return fail("channel_count must be 4..18");
  }
  if (config.map.size() > config.channel_count) return fail("longer than channel_count");
  if (config.aux_arm < 1 || config.aux_arm > 8) return fail("aux_arm must be 1..8");
  if (config.aux_angle < 0 || config.aux_angle > 8 || config.aux_angle == config.aux_arm) {
    return fail("aux_angle must be 0 (none) or 1..8 and differ from aux_arm");
  }
  if (config.deadband_us < 0 || config.deadband_us > 100 || config.yaw_deadband_us < 0 ||
      config.yaw_deadband_us > 100) {
    return fail("deadbands must be 0..100 us");
  }
  if (config.min_check_us < kLow || config.min_check_us >= kHigh) {
    return fail("min_check must be 1000..1999 us");
  }
  if (config.arm_high_us <= kMid || config.arm_high_us > kHigh) {
    return fail("arm_high must be 1501..2000 us");
  }
  RcMap m;
  m.config_ = config;
  constexpr std::string_view kSticks = "AETR";
  std::array<int, 4> stick_seen{};
  std::array<int, 9> aux_seen{};
  bool arm_found = false;
  for (std::size_t i = 0; i < config.map.size(); ++i) {
    const char c = config.map[i];
    if (const auto pos = kSticks.find(c); pos != std::string_view::npos) {
      if (stick_seen[pos]++) return fail(std::string("letter '") + c + "' twice");
      m.index_[pos] = i;
    } else if (c >= '1' && c <= '8') {
      if (aux_seen[static_cast<std::size_t>(c - '0')]++) {
        return fail(std::string("AUX '") + c + "' twice");
      }
      if (c - '0' == config.aux_arm) {
        m.arm_index_ = i;
        arm_found = true;
      }
      if (c - '0' == config.aux_angle) {
        m.angle_index_ = i;
        m.has_angle_ = true;
      }
    } else {
      return fail(std::string("unknown letter '") + c + "' (AETR and 1..8)");
    }
  }
  for (int seen : stick_seen) {
    if (seen != 1) return fail("A, E, T and R must each appear once");
  }
  if (config.aux_angle != 0 && !m.has_angle_) {
    return fail("the angle channel AUX" + std::to_string(config.aux_angle) + " is not mapped");
  }
  if (!arm_found)
    return fail("the arm channel AUX" + std::to_string(config.aux_arm) + " is not mapped");
  return m;
}

MspRc RcMap::channels(const StickCommand& c) const {
  MspRc rc;
  rc.count = config_.channel_count;
  std::fill(rc.channels.begin(), rc.channels.begin() + static_cast<std::ptrdiff_t>(rc.count),
            static_cast<std::uint16_t>(kMid));
  rc.channels[index_[0]] = stick_us(c.roll, config_.deadband_us);
  rc.channels[index_[1]] = stick_us(c.pitch, config_.deadband_us);
  rc.channels[index_[3]] = stick_us(c.yaw, config_.yaw_deadband_us);
  if (c.throttle_low || !std::isfinite(c.throttle)) {
    rc.channels[index_[2]] = kLow;
  } else {
    const double u = std::clamp(c.throttle, 0.0, 1.0);
    rc.channels[index_[2]] = clamp_us(config_.min_check_us + u * (kHigh - config_.min_check_us));
  }
  if (has_angle_) {
    rc.channels[angle_index_] = c.angle_mode ? static_cast<std::uint16_t>(config_.arm_high_us)
                                             : static_cast<std::uint16_t>(kLow);
  }
  rc.channels[arm_index_] =
      c.arm ? static_cast<std::uint16_t>(config_.arm_high_us) : static_cast<std::uint16_t>(kLow);
  return rc;
}

}  // namespace loong::fcu
