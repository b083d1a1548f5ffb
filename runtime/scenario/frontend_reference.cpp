#include "scenario/frontend_reference.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "frontend/cycle_profile.hpp"
#include "loong/mapping/voxel_traversal.hpp"

namespace loong::scenario {
namespace {
constexpr std::size_t kAll = std::numeric_limits<std::size_t>::max();
// Path samples see_along_path checks per frame at most (the reserved room in ray_ends_).
constexpr std::size_t kMaxPathSamples = 4096;
}  // namespace

mapping::LocalMapConfig frontend_map_window(const FrontEndReferenceConfig& config) {
  mapping::LocalMapConfig m = config.map;
  m.window_size.z() =
      config.z_max - config.z_min +
      2.0 * (config.band_margin + config.front_end.corridor.robot_radius + config.map.resolution);
  return m;
}

FrontEndReference::FrontEndReference(FrontEndReferenceConfig config) : config_(std::move(config)) {
  frontend::validate(config_.front_end);
  const double res = config_.map.resolution;
  if (!(config_.band_margin >= 0.0) || !std::isfinite(config_.band_margin))
    throw std::invalid_argument("frontend reference: band_margin must be finite and >= 0");
  if (config_.limit_to_observed &&
      (!(config_.observed_cell > 0.0) || config_.observed_stride < 1 ||
       config_.no_return_stride < 1 || config_.observed_rays_per_frame < 1 ||
       config_.observed_spread_cycles < 0 || !(config_.observed_margin >= 0.0) ||
       !(config_.observed_extent >= 0.0)))
    throw std::invalid_argument(
        "frontend reference: observed_cell > 0, observed_stride >= 1, observed_margin >= 0, "
        "observed_extent >= 0 and observed_spread_cycles >= 0 required");
  if (!std::isfinite(config_.z_min) || !std::isfinite(config_.z_max) ||
      !(config_.z_max - config_.z_min >= 4.0 * res))
    throw std::invalid_argument(
        "frontend reference: flight band z_min " + std::to_string(config_.z_min) + ", z_max " +
        std::to_string(config_.z_max) + " must be finite with z_max - z_min >= 4 map voxels");
  // A window of the band alone left the points between the floor row and the band out of every
  // corridor: low obstacles at 0.8-1.0 m were hit (SUPER map, f_max 25).
  config_.map = frontend_map_window(config_);
  // ... but A* keeps to the band itself: in the wider window it found paths at 0.65 m through
  // low tangles of slanted poles that the corridors then had to squeeze along (SUPER map).
  config_.front_end.astar.z_min = config_.z_min;
  config_.front_end.astar.z_max = config_.z_max;
  if (config_.map_spread_cycles < 1)
    throw std::invalid_argument("frontend reference: map_spread_cycles must be >= 1");
  // Room to stage a frame's points near the window (a generic 360 frame has ~100k returns after
  // the 0.1 m downsampling; beyond the capacity they are inserted at once).
  if (config_.map_spread_cycles > 1) config_.map.staging_capacity = std::size_t{1} << 18;
  if (config_.lidar) lidar_.emplace(*config_.lidar);  // throws naming a bad LiDAR field
  corridor_.faces.reserve(static_cast<std::size_t>(config_.front_end.corridor.max_faces) + 2);
  band_.faces.reserve(2);
  poly_.reserve(static_cast<std::size_t>(config_.front_end.max_segments) + 1);
  poly_arc_.reserve(static_cast<std::size_t>(config_.front_end.max_segments) + 1);
  corners_.reserve(static_cast<std::size_t>(config_.front_end.max_segments) + 1);
  {
    const double cells = std::ceil(2.0 * corner_reach() / config_.map.resolution) + 2.0;
    corner_points_.reserve(static_cast<std::size_t>(cells * cells * cells));
  }
  ray_ends_.reserve(2 * static_cast<std::size_t>(std::max(config_.observed_rays_per_frame, 1)) +
                    kMaxPathSamples);
}

Eigen::Vector3d FrontEndReference::window_centre(const Eigen::Vector3d& p) const {
  return {p.x(), p.y(), 0.5 * (config_.z_min + config_.z_max)};
}

void FrontEndReference::reset(const Mission& mission, const Eigen::VectorXd& x0) {
  goal_ = mission.goal;
  map_ = std::make_unique<mapping::SlidingVoxelMap>(config_.map, window_centre(x0.segment<3>(0)));
  front_end_ = std::make_unique<frontend::FrontEnd>(*map_, config_.front_end);
  plan_ = nullptr;
  offset_ = 0.0;
  have_p_G_ = false;
  have_frame_ = false;
  observed_length_ = std::numeric_limits<double>::infinity();
  ray_ends_.clear();
  rays_traced_ = 0;
  spread_left_ = 0;
  map_spread_left_ = 0;
  frames_ = 0;
  if (config_.limit_to_observed) {
    const Eigen::Vector3d e(config_.observed_extent, config_.observed_extent, 0.0);
    const Eigen::Vector3d lo =
        mission.start.cwiseMin(mission.goal) - e +
        Eigen::Vector3d(
            0, 0, config_.z_min - config_.band_margin - mission.start.cwiseMin(mission.goal).z());
    const Eigen::Vector3d hi =
        mission.start.cwiseMax(mission.goal) + e +
        Eigen::Vector3d(
            0, 0, config_.z_max + config_.band_margin - mission.start.cwiseMax(mission.goal).z());
    observed_.reset(lo, hi, config_.observed_cell);
  }
}

bool FrontEndReference::update(const ControllerInput& in, double theta_0,
                               const Eigen::Vector3d& p_G) {
  const Eigen::VectorXd& x = *in.state;
  // The window follows the vehicle every cycle, frame or not: without frames (no LiDAR) the A*
  // goal stayed clamped to the first window's edge and the vehicle stopped there. With the
  // mapping thread, map() moves it after the step (the cycle plans in a window centred where the
  // vehicle was a cycle ago: 0.5 m at 50 m/s, in a window of 90 m).
  {
    const frontend::PhaseScope timed(frontend::CyclePhase::kMapInsert);
    if (!config_.mapping_thread) map_->recenter(window_centre(x.segment<3>(0)));
    if (in.frame && !config_.mapping_thread) {
      map_->stage(in.frame->points);
      map_spread_left_ = std::max(config_.map_spread_cycles, 1);
    }
    if (map_spread_left_ > 0) {  // an equal share of what is left, over the cycles left
      const std::size_t n = static_cast<std::size_t>(map_spread_left_--);
      map_->insertStaged((map_->stagedCount() + n - 1) / n);
    }
  }
  if (config_.mapping_thread) {
    // map() did this cycle's mapping after the previous step.
  } else if (in.frame) {
    if (config_.limit_to_observed) {
      queue_rays(*in.frame);
      have_frame_ = true;
    }
    if (config_.limit_to_observed && config_.observed_spread_cycles == 0) trace_queued(kAll);
  } else if (config_.limit_to_observed && spread_left_ > 0) {
    // An equal share of what is left, over the cycles left.
    const std::size_t left = ray_ends_.size() - rays_traced_;
    trace_queued((left + spread_left_ - 1) / static_cast<std::size_t>(spread_left_));
    --spread_left_;
  }
  frontend::FrontEndInput fi;
  fi.position = x.segment<3>(0);
  fi.velocity = x.segment<3>(7);
  fi.goal = goal_;
  // p_G (A* start, local corridor seed end) may lie a little outside the band, where the map
  // window ends: A* would fail with "start outside window" every cycle. Its height is clamped
  // into the band (one voxel inside).
  const double res = config_.map.resolution;
  if (have_p_G_)
    fi.previous_p_G = Eigen::Vector3d(
        p_G.x(), p_G.y(), std::clamp(p_G.z(), config_.z_min + res, config_.z_max - res));
  const frontend::FrontEndResult r = front_end_->cycle(fi);
  status_ = r.status;
  plan_ = r.plan;
  // A new plan starts at the current position: its arc length 0 is this cycle's progress. A
  // held plan (this cycle's planning failed) keeps the anchor it was made with: re-anchoring it
  // put its old start, metres behind the vehicle, at the vehicle's progress, and the MPCC turned
  // back towards it (SUPER map: every "corridor failed" collision).
  if (!r.holding_previous) offset_ = theta_0;
  have_p_G_ = true;
  if (plan_ != nullptr) {
    const frontend::PhaseScope timed(frontend::CyclePhase::kObservedLength);
    build_path();
    find_corners();
    limit_to_band(fi.position);
    measure_observed_length();
  }
  return plan_ != nullptr;
}

void FrontEndReference::map(const ControllerInput& in) {
  if (!config_.mapping_thread || !map_) return;
  {
    const frontend::PhaseScope timed(frontend::CyclePhase::kMapInsert);
    if (in.state != nullptr) map_->recenter(window_centre(in.state->segment<3>(0)));
    if (!in.frame) return;
    map_->insert(in.frame->points);
  }
  if (config_.limit_to_observed) {
    queue_rays(*in.frame);  // traces what is left of the previous frame first
    trace_queued(kAll);     // a frame period is the budget here: no spreading over cycles
    have_frame_ = true;
  }
}

void FrontEndReference::queue_rays(const sim::LidarFrame& f) {
  trace_queued(kAll);  // the previous frame's rays first
  const frontend::PhaseScope timed(frontend::CyclePhase::kRayQueue);
  ray_ends_.clear();
  rays_traced_ = 0;
  spread_left_ = config_.observed_spread_cycles;
  ray_origin_ = f.origin;
  if (!f.origin.allFinite()) return;
  // Rays are traced from where the frame was taken (the LiDAR at the body origin then). At most
  // observed_rays_per_frame rays of each kind are traced: a dense sensor (the generic 360 deg
  // LiDAR casts ~700k rays a frame) would otherwise cost tens of ms a frame, while a cell of
  // observed_cell is crossed by many rays at the ranges that matter. The first traced ray of a
  // kind rotates from frame to frame (golden-ratio steps over the stride), so consecutive frames
  // trace different rays.
  const std::size_t cap = static_cast<std::size_t>(config_.observed_rays_per_frame);
  const auto stride_for = [&](std::size_t n, int configured) {
    return std::max<std::size_t>(static_cast<std::size_t>(configured), (n + cap - 1) / cap) | 1;
  };
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  const double phase = static_cast<double>(frames_ % 1000003) * golden;
  const auto first_of = [&](std::size_t stride) {
    return std::min(stride - 1,
                    static_cast<std::size_t>((phase - std::floor(phase)) * double(stride)));
  };
  ++frames_;
  // Returns: free space up to observed_cell before the return (its own cell is surface).
  const std::size_t stride = stride_for(f.points.size(), config_.observed_stride);
  for (std::size_t k = first_of(stride); k < f.points.size(); k += stride) {
    const Eigen::Vector3d d = f.points[k] - f.origin;
    const double norm = d.norm(), len = norm - config_.observed_cell;
    if (len > 0.0) ray_ends_.push_back(f.origin + (len / norm) * d);
  }
  if (!lidar_) return;
  // Rays without a return: nothing within the range, free up to no_return_range. A ray stopped
  // in the blind zone is not one of them: a surface closer than min_range hides everything
  // behind it (tracing it to 25 m marked the space behind a wall as seen); nor is a ray whose
  // return the downsampling dropped.
  const std::size_t n_rays = lidar_->rays_per_frame();
  const Eigen::Matrix3d R = f.orientation.normalized().toRotationMatrix();
  const double range = std::min(config_.no_return_range, lidar_->config().max_range);
  const std::size_t no_return_stride = stride_for(n_rays, config_.no_return_stride);
  const std::array<const std::vector<std::uint32_t>*, 3> lists{&f.ray, &f.blind_ray,
                                                               &f.dropped_ray};
  // The lists are strictly ascending (LidarFrame, tested in test_lidar): a selected ray is
  // looked up in each list from where the previous one was found, within the next `stride`
  // entries (the whole frame has ~700k stopped rays to mark otherwise, 6000 are needed). The
  // search stays inside each list whatever its order.
  std::array<std::size_t, 3> at{0, 0, 0};
  for (std::size_t r = first_of(no_return_stride); r < n_rays; r += no_return_stride) {
    bool stopped = false;
    for (int l = 0; l < 3; ++l) {
      const std::vector<std::uint32_t>& v = *lists[l];
      const auto from = v.begin() + static_cast<std::ptrdiff_t>(at[l]);
      const auto to =
          v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size(), at[l] + no_return_stride + 1));
      const auto it = std::lower_bound(from, to, r);
      at[l] = static_cast<std::size_t>(it - v.begin());
      stopped = stopped || (it != v.end() && *it == r);
    }
    if (!stopped) ray_ends_.push_back(f.origin + range * (R * lidar_->ray(f.frame, r)));
  }
  see_along_path(f);
}

void FrontEndReference::see_along_path(const sim::LidarFrame& f) {
  if (!config_.path_visibility || config_.map_spread_cycles != 1 || !lidar_ || plan_ == nullptr ||
      plan_->braking || !f.origin.allFinite())
    return;
  const double range = std::min(config_.no_return_range, lidar_->config().max_range);
  const double sin_lo = std::sin(lidar_->config().elevation_min_deg * std::numbers::pi / 180.0);
  const double sin_hi = std::sin(lidar_->config().elevation_max_deg * std::numbers::pi / 180.0);
  const Eigen::Matrix3d Rt = f.orientation.normalized().toRotationMatrix().transpose();
  const double res = config_.map.resolution;
  const double len = path_length();
  Eigen::Vector3d q;
  const double step = 0.5 * config_.observed_cell;
  for (std::size_t i = 0; i < kMaxPathSamples && i * step <= len; ++i) {
    if (!observed_space_sample(static_cast<double>(i) * step, q)) return;
    if (observed_.observed(q)) continue;
    const Eigen::Vector3d d = q - f.origin;
    const double dist = d.norm();
    if (!(dist > lidar_->config().min_range) || dist > range) continue;
    const double s = (Rt * d).z() / dist;  // sine of the elevation in the sensor frame
    if (s < sin_lo || s > sin_hi) continue;
    const bool clear = mapping::traverseVoxels(f.origin, q, res, [&](const mapping::Voxel& v) {
      return map_->inWindow(v) && !map_->inflated(v);
    });
    if (clear) ray_ends_.push_back(q);
  }
}

void FrontEndReference::trace_queued(std::size_t count) {
  const std::size_t end =
      ray_ends_.size() - rays_traced_ <= count ? ray_ends_.size() : rays_traced_ + count;
  const frontend::PhaseScope timed(frontend::CyclePhase::kRayTrace);
  if (frontend::CycleProfile* c = frontend::active_cycle_profile)
    c->rays_traced += static_cast<int>(end - rays_traced_);
  for (; rays_traced_ < end; ++rays_traced_)
    observed_.add_segment(ray_origin_, ray_ends_[rays_traced_]);
}

void FrontEndReference::build_path() {
  poly_.clear();
  poly_arc_.clear();
  if (plan_->braking || config_.minco_path) return;
  // Vertices within a voxel diagonal of the previous one are dropped (the last one kept): the
  // A* start is the voxel centre next to p_G, and a p_G at the vehicle made a first segment of a
  // few cm whose direction was the voxel's diagonal, not the path's.
  const double merge = config_.map.resolution * std::sqrt(3.0);
  const std::size_t n = plan_->path.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& w = plan_->path[i];
    if (!poly_.empty() && (w - poly_.back()).norm() < (i + 1 < n ? merge : 1e-6)) continue;
    poly_arc_.push_back(poly_.empty() ? 0.0 : poly_arc_.back() + (w - poly_.back()).norm());
    poly_.push_back(w);
  }
}

double FrontEndReference::corner_reach() const {
  // The free distance around a vertex is measured up to 1 m beyond the robot: past it the arc's
  // speed limit is far above the vehicle's (a 30 deg turn with 1 m: 29 m/s at 30 m/s^2), and the
  // box query stays small (26^3 voxels at 0.1 m).
  return 1.0 + config_.front_end.fallback_robot_radius;
}

void FrontEndReference::find_corners() {
  corners_.clear();
  if (config_.minco_path || poly_.size() < 3) return;
  constexpr double kMinAngle = 5.0 * std::numbers::pi / 180.0;
  const double robot = config_.front_end.fallback_robot_radius;  // robot + half a voxel diagonal
  const double reach = corner_reach();
  for (std::size_t i = 1; i + 1 < poly_.size(); ++i) {
    const Eigen::Vector3d in = (poly_[i] - poly_[i - 1]).normalized();
    const Eigen::Vector3d out = (poly_[i + 1] - poly_[i]).normalized();
    const double angle = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
    if (!(angle >= kMinAngle)) continue;
    double nearest = reach;
    map_->queryBox(poly_[i].array() - reach, poly_[i].array() + reach, corner_points_);
    for (const Eigen::Vector3d& o : corner_points_)
      nearest = std::min(nearest, (o - poly_[i]).norm());
    corners_.push_back({offset_ + poly_arc_[i], angle, std::max(0.0, nearest - robot)});
  }
}

double FrontEndReference::path_length() const {
  if (!config_.minco_path) return poly_arc_.empty() ? 0.0 : poly_arc_.back();
  return plan_->arc_length.total_length();
}

bool FrontEndReference::path_sample(double a, Eigen::Vector3d& point,
                                    Eigen::Vector3d& tangent) const {
  if (config_.minco_path) {
    trajectory::PathSample s;
    if (plan_->arc_length.sample(a, &s) != trajectory::Status::kOk) return false;
    point = s.position;
    tangent = s.tangent;
    return true;
  }
  if (poly_.size() < 2 || !std::isfinite(a)) return false;
  a = std::clamp(a, 0.0, poly_arc_.back());
  const auto it = std::upper_bound(poly_arc_.begin(), poly_arc_.end(), a);
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - poly_arc_.begin(), 1)) - 1,
               poly_.size() - 2);
  tangent = (poly_[i + 1] - poly_[i]) / (poly_arc_[i + 1] - poly_arc_[i]);
  point = poly_[i] + (a - poly_arc_[i]) * tangent;
  return true;
}

bool FrontEndReference::observed_space_sample(double a, Eigen::Vector3d& q) const {
  Eigen::Vector3d tangent;
  if (!path_sample(a, q, tangent)) return false;
  // Heights are judged inside the band: the observed grid ends at band -+ margin, and a curve
  // that starts or dips below it (the vehicle on the corridor floor, 0.8 m) was "unobserved"
  // there: the usable length stayed 0 and the vehicle hovered for 15 s (SUPER map).
  q.z() = std::clamp(q.z(), config_.z_min, config_.z_max);
  return true;
}

void FrontEndReference::measure_observed_length() {
  observed_length_ = std::numeric_limits<double>::infinity();
  // Before the first frame nothing is known either way: the first cycle has a frame.
  if (!config_.limit_to_observed || !have_frame_ || plan_->braking) return;
  const double len = path_length();
  const double step = 0.5 * config_.observed_cell;
  Eigen::Vector3d q;
  for (double a = 0.0; a <= len; a += step) {
    if (!observed_space_sample(a, q)) return;
    if (!observed_.observed(q)) {
      observed_length_ = std::max(0.0, a - config_.observed_margin);
      return;
    }
  }
}

void FrontEndReference::limit_to_band(const Eigen::Vector3d& p_c) {
  corridor_.faces = plan_->local_corridor.mpcc.faces;  // capacity reserved: no allocation
  // Never cut off the current position: its stage is not constrained, the next ones must be
  // reachable from it.
  const double lo = std::min(config_.z_min - config_.band_margin, p_c.z());
  const double hi = std::max(config_.z_max + config_.band_margin, p_c.z());
  band_.faces.clear();  // capacity reserved: no allocation
  band_.add({Eigen::Vector3d(0, 0, -1), -lo});
  band_.add({Eigen::Vector3d(0, 0, 1), hi});
  constexpr double kAxis = 1.0 - 1e-9;  // box faces are exactly axis-aligned
  bool floor = false, ceiling = false;
  for (corridor::Halfspace& h : corridor_.faces) {
    if (h.a.z() <= -kAxis) {
      h.b = std::min(h.b, -lo);  // -z <= b
      floor = true;
    } else if (h.a.z() >= kAxis) {
      h.b = std::min(h.b, hi);
      ceiling = true;
    }
  }
  // Tightening keeps the corridor's certificate (it only shrinks); missing rows are added while
  // the solver's row budget allows (the face selection keeps the seed's nearest faces first).
  const int budget = config_.front_end.corridor.max_faces;
  if (!floor && corridor_.size() < budget) corridor_.add({Eigen::Vector3d(0, 0, -1), -lo});
  if (!ceiling && corridor_.size() < budget) corridor_.add({Eigen::Vector3d(0, 0, 1), hi});
}

void FrontEndReference::sample(double theta, Eigen::Vector3d& point,
                               Eigen::Vector3d& tangent) const {
  const double len = path_length();
  const double local = theta - offset_;
  if (plan_->braking || !path_sample(std::min(local, len), point, tangent)) {
    point = plan_->p_c;
    tangent.setZero();
    return;
  }
  if (local >= len) {
    // Past the end of a plan that ends at the goal: a fixed end point (see reference_source.hpp).
    // Past an open end (the map window's edge, 20 m ahead, while the horizon reaches 30 m at top
    // speed): the path goes on along its last direction; the next cycle's plan replaces it, and
    // the observed-space limit and the terminal braking guard what lies there. (Clamping such
    // stages to the vehicle's own position pulled the plan's tail back at high speed.)
    if ((point - goal_).norm() <= config_.goal_tolerance)
      tangent.setZero();
    else
      point += (local - len) * tangent;
  }
}

const corridor::Polytope& FrontEndReference::corridor() const {
  return plan_ ? corridor_ : empty_;
}

double FrontEndReference::project(const Eigen::Vector3d& p) const {
  if (!plan_) return offset_;
  const std::vector<Eigen::Vector3d>& path = config_.minco_path ? plan_->path : poly_;
  if (path.size() < 2) return offset_;
  double best = offset_, best_d2 = std::numeric_limits<double>::infinity(), arc = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d seg = path[i + 1] - path[i];
    const double len2 = seg.squaredNorm();
    const double a = len2 > 0.0 ? std::clamp((p - path[i]).dot(seg) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (path[i] + a * seg - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = offset_ + arc + a * std::sqrt(len2);
    }
    arc += std::sqrt(len2);
  }
  return best;
}

double FrontEndReference::remaining(double theta) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!plan_ || plan_->braking || plan_->path.empty()) return inf;
  const double local = theta - offset_;
  const double to_observed_end = std::max(0.0, observed_length_ - local);  // inf when unlimited
  // Every end of the plan is a place to be able to stop at: the goal, the map window's edge
  // (nothing beyond it is planned) or the observed end. An open end moves on with the vehicle,
  // so braking for it is released as soon as the next plan reaches further.
  return std::min(to_observed_end, std::max(0.0, path_length() - local));
}

FrontEndReferenceConfig frontend_reference_config(const loong_solver_interface& solver,
                                                  double robot_radius, double clearance_margin,
                                                  double window) {
  FrontEndReferenceConfig fc;
  fc.front_end.horizon_N = solver.n;
  fc.front_end.stage_dt = solver.dt;
  fc.front_end.corridor_G = solver.corridor_last;
  // One soft row per stage stays free for the controller's tilt bound (mpcc_controller.hpp).
  fc.front_end.corridor.max_faces = std::max(1, solver.ng - 1);
  // The corridor keeps the robot sphere off the map's points, which are voxel centres (up to
  // half a voxel diagonal from the surface they were sensed on), plus a clearance margin for
  // what the soft corridor rows and the tracking error give away.
  const double robot_and_voxel = robot_radius + 0.5 * fc.map.resolution * std::sqrt(3.0);
  const double corridor_radius = robot_and_voxel + clearance_margin;
  fc.front_end.corridor.robot_radius = corridor_radius;
  fc.front_end.fallback_robot_radius = robot_and_voxel;
  fc.map.inflation_radius = corridor_radius + fc.map.resolution * std::sqrt(3.0);
  // A* prefers voxels farther than 0.3 m from the inflated region (1.5 times the step cost
  // near it): through a tight tangle the MPCC's tracking error at speed eats the clearance, and
  // the open way round costs little more path. A larger penalty (2x) made forest paths worse.
  fc.front_end.astar.clearance_voxels = static_cast<int>(std::lround(0.3 / fc.map.resolution));
  fc.front_end.astar.clearance_penalty = 0.5;
  fc.map.window_size.x() = fc.map.window_size.y() = window;
  // Durations for a fast vehicle: rest-to-rest segments at 5 m/s (the default) are far slower
  // than the vehicle flies. Only p_G of the first cycle comes from the MINCO timing; the MPCC's
  // path is the A* polyline (minco_path off).
  fc.front_end.allocation.max_speed = 20.0;
  fc.front_end.allocation.max_acceleration = 15.0;
  fc.limit_to_observed = false;
  return fc;
}

}  // namespace loong::scenario
