#include "sim/lidar.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace loong::sim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("LidarConfig: " + what);
}

Eigen::Vector3d direction(double azimuth, double elevation) {
  const double ce = std::cos(elevation);
  return {ce * std::cos(azimuth), ce * std::sin(azimuth), std::sin(elevation)};
}

double frac(double u) {
  return u - std::floor(u);
}

}  // namespace

Lidar::Lidar(const LidarConfig& c) : config_(c) {
  require(std::isfinite(c.frame_rate) && c.frame_rate > 0.0 && c.frame_rate <= 1000.0,
          "frame_rate must be in (0, 1000] Hz");
  require(std::isfinite(c.elevation_min_deg) && std::isfinite(c.elevation_max_deg) &&
              c.elevation_min_deg >= -90.0 && c.elevation_max_deg <= 90.0 &&
              c.elevation_min_deg < c.elevation_max_deg,
          "elevation range must satisfy -90 <= min < max <= 90 deg");
  require(std::isfinite(c.min_range) && c.min_range >= 0.0, "min_range must be >= 0");
  require(std::isfinite(c.max_range) && c.max_range > c.min_range,
          "max_range must exceed min_range");
  require(std::isfinite(c.downsample) && (c.downsample == 0.0 || c.downsample >= 1e-3),
          "downsample must be 0 (off) or a voxel edge >= 1 mm");
  if (c.pattern == LidarPattern::mid360) {
    require(std::isfinite(c.points_per_second) && c.points_per_second >= 4.0 * c.frame_rate &&
                c.points_per_second / c.frame_rate <= 1e7,
            "points_per_second must give between 4 and 1e7 points per frame");
  } else {
    require(c.rings >= 1 && c.columns >= 1 && double(c.rings) * c.columns <= 1e7,
            "rings and columns must be >= 1 with at most 1e7 rays");
    const double lo = c.elevation_min_deg * std::numbers::pi / 180.0;
    const double hi = c.elevation_max_deg * std::numbers::pi / 180.0;
    uniform_.reserve(static_cast<std::size_t>(c.rings) * static_cast<std::size_t>(c.columns));
    for (int r = 0; r < c.rings; ++r) {
      const double el = c.rings == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * r / (c.rings - 1);
      for (int col = 0; col < c.columns; ++col)
        uniform_.push_back(direction(2.0 * std::numbers::pi * col / c.columns, el));
    }
  }
}

std::size_t Lidar::rays_per_frame() const {
  if (config_.pattern == LidarPattern::uniform360) return uniform_.size();
  // Rounded down to a multiple of the four emitters.
  return 4 * static_cast<std::size_t>(config_.points_per_second / config_.frame_rate / 4.0);
}

namespace {

// Direction of ray i of emitter e (of per_emitter) in mid360 frame `frame`.
Eigen::Vector3d mid360_ray(const LidarConfig& c, std::uint64_t frame, int e, std::size_t i,
                           std::size_t per_emitter) {
  const double pi = std::numbers::pi;
  const double lo = c.elevation_min_deg * pi / 180.0;
  const double span = (c.elevation_max_deg - c.elevation_min_deg) * pi / 180.0;
  const double f_el_per_frame = 150.0 + 0.5 * (std::sqrt(5.0) - 1.0);  // sweeps per frame
  // Phases are kept in "frames" units and reduced with frac() each step so that large frame
  // numbers do not lose precision.
  const double frame_phase_el = frac(static_cast<double>(frame % 1000000007ULL) * f_el_per_frame);
  const double s = static_cast<double>(i) / static_cast<double>(per_emitter);  // in [0, 1)
  const double az = 2.0 * pi * s + 0.5 * pi * e;
  const double u = frac(frame_phase_el + s * f_el_per_frame + 0.25 * e);
  const double tri = 1.0 - std::abs(2.0 * u - 1.0);
  return direction(az, lo + span * tri);
}

}  // namespace

std::vector<Eigen::Vector3d> Lidar::pattern(std::uint64_t frame) const {
  if (config_.pattern == LidarPattern::uniform360) return uniform_;
  const std::size_t n = rays_per_frame();
  const std::size_t per_emitter = n / 4;
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(n);
  // Emitter-major order: consecutive rays are neighbours in space, which keeps the world's
  // acceleration structures in cache (casting in firing order is about 2x slower).
  for (int e = 0; e < 4; ++e)
    for (std::size_t i = 0; i < per_emitter; ++i)
      dirs.push_back(mid360_ray(config_, frame, e, i, per_emitter));
  return dirs;
}

Eigen::Vector3d Lidar::ray(std::uint64_t frame, std::size_t index) const {
  if (config_.pattern == LidarPattern::uniform360) return uniform_[index];
  const std::size_t per_emitter = rays_per_frame() / 4;
  return mid360_ray(config_, frame, static_cast<int>(index / per_emitter), index % per_emitter,
                    per_emitter);
}

LidarFrame Lidar::scan(const World& world, const Eigen::Vector3d& position,
                       const Eigen::Quaterniond& orientation, std::uint64_t frame) const {
  if (!position.allFinite()) throw std::invalid_argument("Lidar::scan: position is not finite");
  if (!orientation.coeffs().allFinite() || std::abs(orientation.norm() - 1.0) > 1e-6)
    throw std::invalid_argument("Lidar::scan: orientation must be a finite unit quaternion");
  const Eigen::Matrix3d R = orientation.toRotationMatrix();
  const std::vector<Eigen::Vector3d> dirs = pattern(frame);
  LidarFrame out;
  out.rays = dirs.size();
  out.frame = frame;
  out.origin = position;
  out.orientation = orientation;
  out.points.reserve(dirs.size());
  out.ray.reserve(dirs.size());
  std::unordered_set<std::uint64_t> occupied;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    Eigen::Vector3d d = R * dirs[k];
    d.normalize();  // removes rounding so World's unit check never trips
    const auto t = world.raycast(position, d, config_.max_range);
    if (!t) continue;
    if (*t < config_.min_range) {
      out.blind_ray.push_back(static_cast<std::uint32_t>(k));
      continue;
    }
    const Eigen::Vector3d hit = position + *t * d;
    if (config_.downsample > 0.0) {
      // One return per voxel of the frame (packed 21-bit cell coordinates: +-100 km at 0.1 m).
      const Eigen::Array3d c = (hit.array() / config_.downsample).floor();
      const auto key = [&](int i) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(c[i]) + (1 << 20)) & 0x1FFFFF;
      };
      if (!occupied.insert((key(0) << 42) | (key(1) << 21) | key(2)).second) {
        out.dropped_ray.push_back(static_cast<std::uint32_t>(k));
        continue;
      }
    }
    out.points.push_back(hit);
    out.ray.push_back(static_cast<std::uint32_t>(k));
  }
  return out;
}

}  // namespace loong::sim
