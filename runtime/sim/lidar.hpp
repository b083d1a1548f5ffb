// LiDAR model: a scan pattern of ray directions in the sensor frame, cast against a World from
// a sensor pose; returns hit points in the world frame.
//
// Patterns
//  - mid360: Livox Mid-360-like non-repetitive scan. Livox's real pattern is proprietary, so we
//    model its observable properties: 360 deg azimuth x [-7, 52] deg elevation, 200,000
//    points/s, 10 Hz frames. Four emitters, 90 deg apart in azimuth, share the point rate; the
//    head turns at one revolution per frame, and each emitter sweeps elevation with a triangle
//    wave at f_el = f_frame * (150 + (sqrt(5) - 1) / 2) Hz. Because f_el / f_frame is
//    irrational, consecutive frames interleave instead of repeating: coverage of the field of
//    view grows with integration time as on the real sensor, and over one second the elevation
//    histogram is flat (triangle wave) and the azimuth histogram uniform.
//  - uniform360: a spinning-LiDAR grid, `rings` elevations evenly spaced over the field of view
//    (both ends included) times `columns` azimuths; the same rays every frame.
//
// Ranges: a ray whose first hit lies closer than min_range (the blind zone) or farther than
// max_range returns nothing; the blind zone still occludes (the beam stops at the first
// surface). A frame is taken at one pose (no motion distortion within the 100 ms frame).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/world.hpp"

namespace loong::sim {

enum class LidarPattern { mid360, uniform360 };

struct LidarConfig {
  LidarPattern pattern = LidarPattern::mid360;
  double frame_rate = 10.0;           // Hz
  double points_per_second = 200000;  // mid360 only
  double elevation_min_deg = -7.0;
  double elevation_max_deg = 52.0;
  int rings = 40, columns = 500;  // uniform360 only
  double min_range = 0.1;         // blind zone, m
  double max_range = 70.0;        // m
  // Voxel edge of the frame's downsampling (one return per voxel, as SUPER's simulator
  // publishes its clouds at downsample_res 0.1 m); 0 = every return.
  double downsample = 0.0;  // m
};

// A frame says where it was taken and which pattern it used, so that a consumer can tell the
// rays without a return (nothing within max_range: free space along them) from the returns and
// from the blind-zone rays (stopped by a surface closer than min_range: nothing behind is seen).
// ray, blind_ray and dropped_ray are strictly ascending pattern indices, pairwise disjoint.
struct LidarFrame {
  std::vector<Eigen::Vector3d> points;     // world frame
  std::vector<std::uint32_t> ray;          // index into the frame's pattern, one per point
  std::vector<std::uint32_t> blind_ray;    // pattern indices of the rays stopped in the blind zone
  std::vector<std::uint32_t> dropped_ray;  // rays with a return the downsampling dropped
  std::size_t rays = 0;                    // rays cast
  std::uint64_t frame = 0;                 // pattern number (Lidar::pattern(frame))
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                 // sensor position, world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // sensor to world
};

class Lidar {
 public:
  // Throws std::invalid_argument naming the bad field.
  explicit Lidar(const LidarConfig& config);

  const LidarConfig& config() const { return config_; }
  std::size_t rays_per_frame() const;

  // Unit ray directions in the sensor frame (x forward, z up) of frame number `frame`.
  std::vector<Eigen::Vector3d> pattern(std::uint64_t frame) const;
  // Ray `index` (< rays_per_frame()) of pattern(frame), without building the whole pattern.
  Eigen::Vector3d ray(std::uint64_t frame, std::size_t index) const;

  // Casts frame `frame` from a sensor at `position` with orientation `orientation` (sensor to
  // world; must be a unit quaternion to 1e-6). Throws std::invalid_argument on bad pose.
  LidarFrame scan(const World& world, const Eigen::Vector3d& position,
                  const Eigen::Quaterniond& orientation, std::uint64_t frame) const;

 private:
  LidarConfig config_;
  std::vector<Eigen::Vector3d> uniform_;  // cached uniform360 pattern
};

}  // namespace loong::sim
