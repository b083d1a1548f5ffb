// The planning front end as the MPCC's reference source: every cycle the sensed frame goes into
// the front end's sliding voxel map (re-centred on the vehicle), FrontEnd::cycle plans from the
// current state to the goal (A*, shortening, corridors, MINCO, arc-length table) and its local
// corridor bounds stages 1..G. The MPCC's progress theta is mapped onto each new plan by the
// offset theta_0 of the cycle it was made in (the plan starts at the current position), so the
// progress states never jump. The goal is "reached by the path" when the plan ends within
// `goal_tolerance` of it; only then does the controller's terminal braking see a finite
// remaining distance.
//
// Flight band [z_min, z_max] of the robot centre (a virtual ground and ceiling, as planners on
// the SUPER benchmark use): the Mid-360 looks down only 7 degrees, so it sees the ground 12 m and
// more away, sparsely, and the ground under the vehicle is mostly unsensed free space. Without
// the band, A* paths dipped to 0.4 m, the corridor box (seed +- 1 m vertically) reached below
// the ground and the MPCC flew into it (SUPER map, collision at 8.41 s). The map window spans the
// band vertically (A* and line of sight stay inside the window), and the corridor handed to the
// MPCC gets floor and ceiling rows (never cutting off the current position).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "frontend/front_end.hpp"
#include "loong/mapping/local_map_config.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"
#include "loong_solver_interface.h"
#include "scenario/observed_space.hpp"
#include "scenario/reference_source.hpp"
#include "sim/lidar.hpp"

namespace loong::scenario {

struct FrontEndReferenceConfig {
  frontend::FrontEndConfig front_end;
  mapping::LocalMapConfig map;  // window, resolution, inflation (>= robot radius + voxel)
  double goal_tolerance = 0.5;  // m
  // Flight band of the robot centre for A* (the map window) [m]. The corridor rows allow
  // band_margin more on either side: room for the MPCC to track a path that runs along the band
  // edge (the default 0.3 m floor = a ground voxel's top at 0.1 m + the 0.2 m robot radius).
  double z_min = 1.0, z_max = 3.5;
  double band_margin = 0.2;
  // Observed-space limit (observed_space.hpp): the path the MPCC may use ends observed_margin
  // before its first point in a cell no ray has crossed; remaining() reports that end, so the
  // controller's terminal braking stops short of unseen space. The grid covers the start-goal
  // box grown by observed_extent horizontally and the band (+ margin) vertically.
  bool limit_to_observed = true;
  double observed_cell = 0.4;     // m
  int observed_stride = 4;        // every stride-th return of a frame is traced
  double observed_margin = 1.0;   // m
  double observed_extent = 40.0;  // m
  // The LiDAR model the frames come from: its ray pattern gives the rays without a return, free
  // up to no_return_range. Without it only returns are traced (open sky/horizon stays unseen).
  std::optional<sim::LidarConfig> lidar;
  // The MPCC's path: the plan's shortened A* path (p_c, then the search from p_G on: each
  // segment seeds, and lies in, its corridor), or the plan's MINCO curve. The MINCO starts with
  // the vehicle's velocity, so its first metres point wherever the vehicle goes, a dive
  // included: the contour error of a diving vehicle was zero and the reference followed it into
  // the ground (empty world, 3 s). The corridor-overlap waypoints are no path either: the
  // overlap of two reused corridors can lie behind the vehicle (seen at 44 m/s).
  bool minco_path = false;
  double no_return_range = 30.0;  // m, beyond the map window's reach (20 m ahead)
  int no_return_stride = 8;       // every stride-th ray without a return is traced
  // Cap of each kind (returns, no-return rays), odd strides. 6000 leaves gaps between the rays
  // at the plan's far end (45 m): the empty-world flight brakes for "unobserved" space there
  // (5.5 s; 4.2 s at 40000). At 40000 the SUPER-map flights are faster and collide more (6/10
  // vs 9/10, docs/notes/2026-12-18-closed-loop.md): the coverage acts as a speed limit, which
  // a clearance- and curvature-aware speed limit should replace.
  int observed_rays_per_frame = 6000;
  // A frame's rays are traced over the observed_spread_cycles update() calls after the frame's
  // (an equal share each; the frame's own cycle only inserts it into the map and queues its
  // rays): the frame cycle also pays the map insertion and the front end's re-certification,
  // and tracing all rays there made it the slowest cycle (SUPER map, generic 360: 2.5 of 5.5 ms).
  // The observed-space limit therefore sees a frame's rays completely observed_spread_cycles
  // cycles after it (90 ms at 100 Hz); until then it is more conservative (cells only get marked
  // later, never wrongly). A new frame first traces what is left of the previous one. 0: all in
  // the frame's cycle. Consecutive frames trace different rays of the same pattern (the first
  // traced ray rotates by the golden ratio of the stride): over a second the no-return rays
  // cover ~10x the directions of one frame.
  int observed_spread_cycles = 9;
  // Visibility along the path: on each frame, every not yet observed sample of the current path
  // (every observed_cell / 2) within the sensor's range and elevation limits whose segment from
  // the sensor crosses no inflated map voxel is queued as a ray end too. The map holds the
  // frame's returns by then, so a surface the LiDAR hit on the way blocks the segment: the path
  // is observed where the sensor saw through to it, whichever rays of the pattern the sampled
  // subset picked (the subset alone left gaps at 40 m that the braking stopped for). Inflated,
  // not occupied: a sparse sensor leaves gaps between the returns on a thin pole wider than a
  // voxel, and a sight line through such a gap is no evidence of free space; the inflation (the
  // corridor radius and more) closes gaps up to twice its radius.
  // Needs map_spread_cycles == 1 (a staged frame is not in the map yet). On by default: without
  // it the observed length depends on which rays the subset happened to pick, so the flight
  // time does too (empty world, front end against the straight reference: 1.005 x at 1.5 m but
  // 1.17-1.45 x at other heights and directions; with it 0.99-1.01 x everywhere,
  // scripts/campaigns.sh row empty_unseen).
  bool path_visibility = true;
  // A frame's points go into the map over map_spread_cycles update() calls, starting with the
  // frame's own (an equal share each, in the frame's order; SlidingVoxelMap::stage): inserting
  // ~100k points of a generic 360 frame at once, with the corridor re-builds the new points
  // cause, made the frame's cycle the slowest (SUPER map: 47 of the 48 cycles at or above p99
  // were frame cycles). The last points of a frame reach the map (map_spread_cycles - 1)
  // cycles after it (20 ms at 3); the map only ever holds returns, so until then it is a subset.
  // 1 (default): the whole frame in its own cycle, as before. 3 with the map's keep_first_point:
  // SUPER map p99 5.0 -> 3.7 ms, forest high-speed p99 10-18 -> 6-9 ms; successes SUPER 9 -> 10
  // (seed 1) and 4 -> 5 (seed 2) of 10, forest high-speed 9 -> 7 of 10: not yet shown not to
  // hurt, so off (docs/notes/2026-12-18-cycle-compute.md).
  int map_spread_cycles = 1;
  // The map as the vehicle runs it: on its own thread. A frame is inserted, and its rays traced
  // (all of them, not spread), by map() after the cycle's control step, off the control cycle's
  // time; the next cycle plans on it (10 ms after the frame at 100 Hz, where the frame's own
  // cycle planned on it before). map_spread_cycles and observed_spread_cycles then do not apply.
  // On by default: the frame's map insertion leaves the control cycle (its p99), and the
  // observed space is up to date one cycle after the frame instead of 90 ms after it.
  bool mapping_thread = true;
};

// The map window the front end plans in for `config`: config.map with its height spanning the
// band and, beyond it, the corridor rows' band_margin plus one corridor radius and a voxel (the
// corridor may let the robot centre band_margin outside the band, so its certificate must cover
// the obstacles there).
mapping::LocalMapConfig frontend_map_window(const FrontEndReferenceConfig& config);

class FrontEndReference final : public ReferenceSource {
 public:
  // Throws std::invalid_argument naming a bad field (front-end config, flight band).
  explicit FrontEndReference(FrontEndReferenceConfig config);

  std::string name() const override { return "frontend"; }
  void reset(const Mission& mission, const Eigen::VectorXd& initial_state) override;
  bool update(const ControllerInput& in, double theta_0, const Eigen::Vector3d& p_G) override;
  void sample(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const override;
  const corridor::Polytope& corridor() const override;
  // The flight band's floor and ceiling (never cutting off the current position).
  const corridor::Polytope& horizon_rows() const override { return band_; }
  double project(const Eigen::Vector3d& p) const override;
  double remaining(double theta) const override;
  std::span<const PathCorner> corners() const override { return corners_; }

  frontend::FrontEndStatus last_status() const { return status_; }
  std::string status() const override { return frontend::to_string(status_); }
  void map(const ControllerInput& in) override;
  // Cells some ray of the frames so far has crossed (empty grid when limit_to_observed is off).
  const ObservedSpace& observed_space() const { return observed_; }
  // The front end's map (nullptr before the first reset).
  const mapping::SlidingVoxelMap* map() const { return map_.get(); }

 private:
  FrontEndReferenceConfig config_;
  std::unique_ptr<mapping::SlidingVoxelMap> map_;
  std::unique_ptr<frontend::FrontEnd> front_end_;
  const frontend::FrontEndPlan* plan_ = nullptr;
  frontend::FrontEndStatus status_ = frontend::FrontEndStatus::kInvalidInput;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  double offset_ = 0.0;
  bool have_p_G_ = false;
  // The plan's local MPCC corridor with the band's floor and ceiling rows.
  void limit_to_band(const Eigen::Vector3d& p_c);
  // Window centre for a vehicle at p: its x, y and the band's middle height.
  Eigen::Vector3d window_centre(const Eigen::Vector3d& p) const;
  // Arc length of the plan from its start to observed_margin before its first unobserved point
  // (+inf when all of it is observed or the limit is off).
  void measure_observed_length();
  ObservedSpace observed_;
  std::optional<sim::Lidar> lidar_;
  // Queues the rays of frame f to trace (observed_spread_cycles), tracing first what is left of
  // the previous frame.
  void queue_rays(const sim::LidarFrame& f);
  // Traces the next `count` queued rays (at most all that are left).
  void trace_queued(std::size_t count);
  // Queues the path samples the frame f saw through to (path_visibility).
  void see_along_path(const sim::LidarFrame& f);
  Eigen::Vector3d ray_origin_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> ray_ends_;  // queued rays origin -> end (reserved: no allocation)
  std::size_t rays_traced_ = 0;            // of ray_ends_
  int spread_left_ = 0;                    // cycles left to trace ray_ends_ in
  int map_spread_left_ = 0;                // cycles left to insert the staged frame in
  std::uint64_t frames_ = 0;               // frames since reset (the rotation of the ray subset)
  bool have_frame_ = false;
  double observed_length_ = std::numeric_limits<double>::infinity();
  // The MPCC path (polyline through the waypoints, or the MINCO when minco_path).
  std::vector<Eigen::Vector3d> poly_;
  std::vector<double> poly_arc_;
  // The turning vertices of poly_ with their clearance (find_corners; reserved, no allocation).
  std::vector<PathCorner> corners_;
  std::vector<Eigen::Vector3d> corner_points_;  // map points around a vertex (reserved)
  void build_path();
  void find_corners();
  double corner_reach() const;
  double path_length() const;
  // Point and unit tangent at local arc length a in [0, path_length()]; false if not sampled.
  bool path_sample(double a, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const;
  // The path point at local arc length a with its height clamped into the band, where the
  // observed-space grid judges it; false if not sampled.
  bool observed_space_sample(double a, Eigen::Vector3d& q) const;
  corridor::Polytope corridor_;
  corridor::Polytope band_;
  corridor::Polytope empty_;
};

// The front-end reference for a solver (horizon, dt, G, corridor rows) as `loong sim` flies it:
// corridor radius = robot radius + half a map voxel's diagonal (the map's points are voxel
// centres) + clearance_margin; the map inflated one voxel diagonal beyond it; a square window
// of `window` metres (the plan reaches half of it: the vehicle must be able to stop at the plan's
// end, ~40 m from the paper's peak speeds); heuristic durations for a fast vehicle. No LiDAR and
// no observed-space limit: the caller sets both.
FrontEndReferenceConfig frontend_reference_config(const loong_solver_interface& solver,
                                                  double robot_radius, double clearance_margin,
                                                  double window);

}  // namespace loong::scenario
