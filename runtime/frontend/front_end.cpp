#include "frontend/front_end.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "corridor/segment_clearance.hpp"
#include "frontend/cpu_timer.hpp"
#include "frontend/cycle_profile.hpp"
#include "trajectory/heuristic_time_allocation.hpp"
#include "trajectory/time_allocation_weights.hpp"

namespace loong::frontend {

namespace {

// Initial capacity of the cropped point buffer: a 2.5 m margin box around a few-metre segment
// holds ~10k points on the SUPER map; queryBox grows it only if a box holds more.
constexpr std::size_t kCropCapacity = 1 << 17;
// Consecutive path vertices closer than this are merged (zero-length segments have no corridor
// seed direction and no time allocation).
constexpr double kMinSegmentLength = 1e-3;

bool usable_search(mapping::SearchStatus s) {
  using mapping::SearchStatus;
  return s == SearchStatus::kFound || s == SearchStatus::kStartOccupied ||
         s == SearchStatus::kGoalOccupied || s == SearchStatus::kBudgetExhausted;
}

const FrontEndConfig& validated(const FrontEndConfig& c) {
  validate(c);
  return c;
}

}  // namespace

const char* to_string(FrontEndStatus s) {
  switch (s) {
    case FrontEndStatus::kOk:
      return "ok";
    case FrontEndStatus::kInvalidInput:
      return "invalid input (NaN/Inf)";
    case FrontEndStatus::kGoalInObstacle:
      return "goal in obstacle";
    case FrontEndStatus::kStartOutsideWindow:
      return "start outside map window";
    case FrontEndStatus::kNoPath:
      return "no path";
    case FrontEndStatus::kCorridorFailed:
      return "corridor failed";
    case FrontEndStatus::kTrajectoryFailed:
      return "trajectory failed";
  }
  return "unknown";
}

const char* to_string(AllocationSource s) {
  switch (s) {
    case AllocationSource::kHeuristic:
      return "heuristic";
    case AllocationSource::kMlp:
      return "mlp";
    case AllocationSource::kMlpFallback:
      return "heuristic (mlp fallback)";
  }
  return "unknown";
}

FrontEnd::FrontEnd(const mapping::SlidingVoxelMap& map, const FrontEndConfig& config)
    : map_(map),
      config_(validated(config)),
      astar_(map, config.astar),
      shortener_(config.astar.node_budget),
      minco_(config.max_segments),
      limits_(config.limits, trajectory::FlatnessMap(), config.mlp_check_samples),
      plans_{FrontEndPlan(config.max_segments, config.horizon_N, config.astar.node_budget),
             FrontEndPlan(config.max_segments, config.horizon_N, config.astar.node_budget)},
      last_finite_position_(0.5 * (map.windowMinCorner() + map.windowMaxCorner())) {
  crop_.reserve(kCropCapacity);
  reuse_taken_.assign(static_cast<std::size_t>(config_.max_segments) + 1, 0);
  if (!config_.time_allocation_weights.empty()) {
    mlp_.emplace(trajectory::load_time_allocation_weights(config_.time_allocation_weights));
    mlp_features_.setZero(mlp_->num_inputs());
    mlp_rel_.setZero(3, mlp_->max_segments());
  }
}

namespace {

// Statuses of a reuse-seeded plan that a plan from p_c alone may not have.
bool reuse_failed(FrontEndStatus s) {
  return s == FrontEndStatus::kCorridorFailed || s == FrontEndStatus::kNoPath ||
         s == FrontEndStatus::kStartOutsideWindow;
}

// Below this clearance of the vehicle's own seed no corridor is rebuilt from where it is.
constexpr double kMinRebuildClearance = 0.02;  // m

// The vehicle stops, at the front end's own acceleration bound, within the clearance margin
// (corridor radius less the fallback radius): the distance the margin keeps for tracking error.
bool can_stop_within_margin(const FrontEndConfig& c, const Eigen::Vector3d& velocity) {
  const double margin = c.corridor.robot_radius - c.fallback_robot_radius;
  const double a = c.allocation.max_acceleration;
  return a > 0.0 && velocity.squaredNorm() <= 2.0 * a * margin;
}

// The per-module lap times of FrontEndTimings (total_ms is the cycle's own clock).
constexpr std::array<double FrontEndTimings::*, 7> kModuleLaps{
    &FrontEndTimings::astar_ms,     &FrontEndTimings::shorten_ms,    &FrontEndTimings::corridors_ms,
    &FrontEndTimings::waypoints_ms, &FrontEndTimings::allocation_ms, &FrontEndTimings::minco_ms,
    &FrontEndTimings::reference_ms};

}  // namespace

FrontEndResult FrontEnd::cycle(const FrontEndInput& in) {
  LapTimer clock;
  FrontEndResult result;
  FrontEndPlan& work = plans_[1 - current_];

  const bool finite = in.position.allFinite() && in.velocity.allFinite() &&
                      in.acceleration.allFinite() && in.goal.allFinite() &&
                      (!in.previous_p_G || in.previous_p_G->allFinite());
  result.status =
      finite ? plan_into(in, work, clock, result.timings, result) : FrontEndStatus::kInvalidInput;
  // Trajectory reuse starts A* at p_G, the previous plan's stage-G point, and seeds the first
  // corridor with p_c -> p_G. Once the vehicle has strayed from that plan (newly sensed
  // obstacles, tracking error at speed) the seed can pass closer to an obstacle than the
  // corridor radius: the first corridor fails every cycle and the stale plan, held, flew the
  // vehicle into the obstacle. Then the cycle is planned again from p_c alone (as without reuse).
  if (finite && reuse_failed(result.status) && config_.trajectory_reuse &&
      in.previous_p_G.has_value()) {
    FrontEndInput fresh = in;
    fresh.previous_p_G.reset();
    const FrontEndTimings first = result.timings;
    result.timings = FrontEndTimings{};
    result.status = plan_into(fresh, work, clock, result.timings, result);
    result.reuse_dropped = true;
    for (double FrontEndTimings::*lap : kModuleLaps) result.timings.*lap += first.*lap;
  }

  if (result.status == FrontEndStatus::kOk) {
    current_ = 1 - current_;
    have_plan_ = !work.braking;
    last_finite_position_ = in.position;
  } else if (have_plan_) {
    result.holding_previous = true;
  } else {
    // Nothing to hold: brake at the current position (or the last finite one seen).
    const Eigen::Vector3d hold = in.position.allFinite() ? in.position : last_finite_position_;
    clock.lap();
    build_braking_plan(hold, in.velocity.allFinite() ? in.velocity : Eigen::Vector3d::Zero(), work);
    result.timings.corridors_ms += clock.lap();
    current_ = 1 - current_;
  }
  result.plan = &plans_[current_];
  const LapTimer::Totals totals = clock.finish();
  FrontEndTimings& t = result.timings;
  if (CycleProfile* c = active_cycle_profile) {  // unscaled laps: the runner scales the cycle
    c->ms[std::size_t(CyclePhase::kAstar)] += t.astar_ms;
    c->ms[std::size_t(CyclePhase::kShorten)] += t.shorten_ms;
    c->ms[std::size_t(CyclePhase::kCorridors)] += t.corridors_ms;
    c->ms[std::size_t(CyclePhase::kWaypoints)] += t.waypoints_ms;
    c->ms[std::size_t(CyclePhase::kAllocation)] += t.allocation_ms;
    c->ms[std::size_t(CyclePhase::kMinco)] += t.minco_ms;
    c->ms[std::size_t(CyclePhase::kReference)] += t.reference_ms;
    c->astar_expansions += result.astar_expansions;
  }
  for (double FrontEndTimings::*lap : kModuleLaps) t.*lap *= totals.lap_to_cpu;
  t.total_ms = totals.cpu_ms;
  return result;
}

FrontEndStatus FrontEnd::plan_into(const FrontEndInput& in, FrontEndPlan& plan, LapTimer& clock,
                                   FrontEndTimings& t, FrontEndResult& result) {
  const Eigen::Vector3d& pc = in.position;
  const bool reuse = config_.trajectory_reuse && in.previous_p_G.has_value();
  const Eigen::Vector3d start = reuse ? *in.previous_p_G : pc;
  if (map_.inflatedAt(in.goal)) return FrontEndStatus::kGoalInObstacle;

  // --- A* and shortening (each module's time is the lap since the previous one; A*'s includes
  // the input checks above) ---------------------------------------------------------------------
  const mapping::AStarResult search = astar_.search(start, in.goal);
  t.astar_ms = clock.lap();
  result.astar_status = search.status;
  result.astar_expansions = search.expansions;
  if (search.status == mapping::SearchStatus::kStartOutsideWindow)
    return FrontEndStatus::kStartOutsideWindow;
  if (search.status == mapping::SearchStatus::kInvalidInput) return FrontEndStatus::kInvalidInput;
  if (!usable_search(search.status) || search.path.empty()) return FrontEndStatus::kNoPath;
  plan.astar_path.assign(search.path.begin(), search.path.end());

  std::span<const Eigen::Vector3d> shortened;
  try {
    shortened = shortener_.shorten(map_, search.path);
  } catch (const std::invalid_argument&) {
    return FrontEndStatus::kNoPath;  // cannot happen with capacity = node budget; no throw in cycle
  }
  // The plan starts at p_c; with trajectory reuse the path continues from p_G's A* start.
  plan.path.clear();
  plan.path.push_back(pc);
  const std::size_t max_vertices = static_cast<std::size_t>(config_.max_segments) + 1;
  for (const Eigen::Vector3d& v : shortened) {
    if (plan.path.size() >= max_vertices) break;
    if ((v - plan.path.back()).norm() > kMinSegmentLength) plan.path.push_back(v);
  }
  t.shorten_ms = clock.lap();
  plan.braking = false;
  plan.p_c = pc;
  if (plan.path.size() < 2) {  // already at the goal: hold there
    build_braking_plan(pc, Eigen::Vector3d::Zero(), plan);
    return FrontEndStatus::kOk;
  }

  // --- corridors: one per segment; a failing segment ends the planning horizon ------------------
  plan.reused_corridors = 0;
  std::fill(reuse_taken_.begin(), reuse_taken_.end(), 0);
  int segments = static_cast<int>(plan.path.size()) - 1;
  for (int i = 0; i < segments; ++i) {
    const corridor::CorridorStatus st =
        build_corridor(plan.path[i], plan.path[i + 1], plan.corridors[i], plan.corridor_boxes[i],
                       plan.corridor_stamps[i], &plan.reused_corridors);
    if (!corridor::usable(st) && i == 0 && config_.fallback_robot_radius > 0.0) {
      const bool at_rest = can_stop_within_margin(config_, in.velocity);
      const double r = config_.corridor.robot_radius;
      config_.corridor.robot_radius = config_.fallback_robot_radius;
      const corridor::CorridorStatus retry =
          build_corridor(plan.path[0], plan.path[1], plan.corridors[0], plan.corridor_boxes[0],
                         plan.corridor_stamps[0]);
      if (!corridor::usable(retry) && at_rest) {
        // A vehicle at rest closer to a point than even the fallback radius allows (a start
        // beside a trunk): the corridor is rebuilt from where it is, at 90 % of the seed's own
        // clearance, so that the plan can only move away. Without it the first segment failed
        // every cycle and the vehicle, holding a plan made before the first LiDAR frame, flew
        // into the trunk. Only at rest: in flight the tracking error at speed eats what the
        // smaller radius gives away (between poles the plan then skimmed them).
        const double d = corridor::segment_clearance(crop_, plan.path[0], plan.path[1]);
        if (d > kMinRebuildClearance && d < config_.fallback_robot_radius) {
          config_.corridor.robot_radius = 0.9 * d;
          const corridor::CorridorStatus from_here =
              build_corridor(plan.path[0], plan.path[1], plan.corridors[0], plan.corridor_boxes[0],
                             plan.corridor_stamps[0]);
          config_.corridor.robot_radius = r;
          if (corridor::usable(from_here)) {
            plan.corridor_stamps[0] = 0;
            continue;
          }
        }
      }
      config_.corridor.robot_radius = r;
      if (corridor::usable(retry)) {
        // Certified at the smaller radius only: stamp 0 makes a reuse re-check every point of
        // its box at the full radius (reuse_corridor), which it fails near the obstacle.
        plan.corridor_stamps[0] = 0;
        continue;
      }
    }
    if (!corridor::usable(st)) {
      if (i == 0) {
        t.corridors_ms = clock.lap();
        return FrontEndStatus::kCorridorFailed;
      }
      segments = i;
      break;
    }
  }
  plan.num_segments = segments;
  plan.path.resize(static_cast<std::size_t>(segments) + 1);
  t.corridors_ms = clock.lap();

  // --- waypoints in the overlaps ----------------------------------------------------------------
  plan.waypoint_fallbacks = 0;
  plan.waypoints.col(0) = pc;
  plan.waypoints.col(segments) = plan.path[segments];
  for (int i = 1; i < segments; ++i) {
    const corridor::OverlapWaypoint w =
        waypoint_finder_.find(plan.corridors[i - 1].full, plan.corridors[i].full, plan.path[i - 1],
                              plan.path[i], plan.path[i + 1], config_.waypoint_mode);
    if (w.status == corridor::WaypointStatus::kOk &&
        (w.point - plan.waypoints.col(i - 1)).norm() > kMinSegmentLength) {
      plan.waypoints.col(i) = w.point;
    } else {
      // The shared seed vertex lies in both corridors (each contains its seed segment); also
      // used when the overlap's centre coincides with the previous waypoint.
      plan.waypoints.col(i) = plan.path[i];
      ++plan.waypoint_fallbacks;
    }
  }
  t.waypoints_ms = clock.lap();

  // --- time allocation and MINCO -----------------------------------------------------------------
  if (!allocate_and_solve(in, segments, plan, clock, t, result))
    return FrontEndStatus::kTrajectoryFailed;

  // --- MPCC reference ----------------------------------------------------------------------------
  if (plan.arc_length.build(plan.trajectory) != trajectory::Status::kOk) {
    t.reference_ms = clock.lap();
    return FrontEndStatus::kTrajectoryFailed;
  }
  const double T = plan.trajectory.total_duration();
  for (int k = 0; k <= config_.horizon_N; ++k) {
    // Progress values follow the planned timing: theta_k = s(k dt).
    double s = 0.0;
    plan.arc_length.length_at(std::min(k * config_.stage_dt, T), &s);
    if (plan.arc_length.sample(s, &plan.stages[k]) != trajectory::Status::kOk) {
      t.reference_ms = clock.lap();
      return FrontEndStatus::kTrajectoryFailed;
    }
  }
  t.reference_ms = clock.lap();

  // --- local corridor of stages 1..G, seeded by p_c -> p_G ---------------------------------------
  const Eigen::Vector3d p_G_new = plan.stages[config_.corridor_G].position;
  std::fill(reuse_taken_.begin(), reuse_taken_.end(), 0);  // the local one may be any
  plan.p_G = reuse ? *in.previous_p_G : p_G_new;
  plan.local_corridor_status =
      build_corridor(pc, plan.p_G, plan.local_corridor, plan.local_corridor_box,
                     plan.local_corridor_stamp, &plan.reused_corridors);
  if (!corridor::usable(plan.local_corridor_status) && reuse) {
    plan.p_G = p_G_new;  // the old p_G is no longer reachable in a straight line: use the new one
    plan.local_corridor_status =
        build_corridor(pc, plan.p_G, plan.local_corridor, plan.local_corridor_box,
                       plan.local_corridor_stamp, &plan.reused_corridors);
  }
  if (!corridor::usable(plan.local_corridor_status)) {
    // The first path corridor contains p_c: the safe fallback for the first G stages.
    plan.p_G = plan.path[1];
    plan.local_corridor.full.faces = plan.corridors[0].full.faces;
    plan.local_corridor.mpcc.faces = plan.corridors[0].mpcc.faces;
    plan.local_corridor_box = plan.corridor_boxes[0];  // where those faces are certified
    plan.local_corridor_stamp = plan.corridor_stamps[0];
  }
  t.corridors_ms += clock.lap();
  return FrontEndStatus::kOk;
}

bool FrontEnd::allocate_and_solve(const FrontEndInput& in, int segments, FrontEndPlan& plan,
                                  LapTimer& clock, FrontEndTimings& t, FrontEndResult& result) {
  // Two laps: the inference, then everything after it (MINCO, the limit check, the fallback).
  const auto wps = plan.waypoints.leftCols(segments + 1);
  auto durations = plan.durations.head(segments);
  const auto solve = [&] {
    return minco_.solve(wps, durations, in.velocity, in.acceleration, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d::Zero()) == trajectory::Status::kOk;
  };

  result.allocation = AllocationSource::kHeuristic;
  if (mlp_ && segments <= mlp_->max_segments()) {
    result.allocation = AllocationSource::kMlpFallback;
    auto rel = mlp_rel_.leftCols(segments);
    rel = wps.rightCols(segments).colwise() - wps.col(0);
    const bool predicted =
        mlp_->features(in.velocity, in.acceleration, rel, mlp_features_) ==
            trajectory::Status::kOk &&
        mlp_->predict(mlp_features_, segments, durations) == trajectory::Status::kOk &&
        durations.allFinite();
    t.allocation_ms += clock.lap();
    // The network is not a certificate: check the limits it was trained for along its MINCO.
    if (predicted && solve() &&
        limits_.max_violation(minco_.trajectory(), &result.mlp_violation) ==
            trajectory::Status::kOk &&
        result.mlp_violation <= config_.mlp_max_violation) {
      result.allocation = AllocationSource::kMlp;
    }
  }
  bool ok = true;
  if (result.allocation != AllocationSource::kMlp) {
    ok = trajectory::heuristic_durations(wps, config_.allocation, durations) ==
             trajectory::Status::kOk &&
         solve();
  }
  ok = ok && plan.trajectory.set(segments, plan.durations.data(),
                                 &minco_.trajectory().coefficients(0)) == trajectory::Status::kOk;
  t.minco_ms += clock.lap();
  return ok;
}

corridor::CorridorStatus FrontEnd::build_corridor(const Eigen::Vector3d& a,
                                                  const Eigen::Vector3d& b, corridor::Corridor& out,
                                                  Eigen::AlignedBox3d& box, std::uint32_t& stamp,
                                                  int* reused) {
  if (reuse_corridor(a, b, out, box, stamp)) {
    if (reused != nullptr) ++*reused;
    return out.status;
  }
  if (CycleProfile* c = active_cycle_profile) ++c->corridors_built;
  const Eigen::Vector3d margin(config_.corridor_margin, config_.corridor_margin,
                               config_.corridor_margin_z);
  const Eigen::Vector3d lo = a.cwiseMin(b) - margin;
  const Eigen::Vector3d hi = a.cwiseMax(b) + margin;
  box = Eigen::AlignedBox3d(lo, hi);
  // Points up to r outside the box are not separated by its faces: pass them too, so the
  // certificate covers every map point, not only those inside the box.
  const double r = config_.corridor.robot_radius;
  map_.queryBox(lo.array() - r, hi.array() + r, crop_);  // finite: checked by cycle()
  stamp = map_.changeStamp();
  return corridor_builder_.build(a, b, crop_, lo, hi, config_.corridor, out);
}

namespace {

bool contains_segment(const corridor::Polytope& p, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b) {
  for (const corridor::Halfspace& h : p.faces)
    if (h.a.dot(a) > h.b || h.a.dot(b) > h.b) return false;
  return true;
}

// The CIRI certificate: some face keeps the ball B(o, r) outside, for every point o (same
// rounding allowance as the construction).
bool certifies(const corridor::Polytope& p, const std::vector<Eigen::Vector3d>& points, double r) {
  const double need = r - 1e-12;
  for (const Eigen::Vector3d& o : points) {
    bool separated = false;
    for (const corridor::Halfspace& h : p.faces) {
      if (h.a.dot(o) - h.b >= need) {
        separated = true;
        break;
      }
    }
    if (!separated) return false;
  }
  return true;
}

void copy_corridor(const corridor::Corridor& from, corridor::Corridor& to) {
  to.status = from.status;
  to.full.faces = from.full.faces;  // capacity reserved: no allocation
  to.mpcc.faces = from.mpcc.faces;
  to.ellipsoid = from.ellipsoid;
  to.rounds = 0;  // nothing was inflated this cycle
  to.mvie_newton_steps = 0;
}

}  // namespace

bool FrontEnd::reuse_corridor(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              corridor::Corridor& out, Eigen::AlignedBox3d& box,
                              std::uint32_t& stamp) {
  if (!config_.corridor_reuse || !have_plan_) return false;
  const FrontEndPlan& prev = plans_[current_];
  if (prev.braking) return false;
  const auto candidate = [&](const corridor::Corridor& c, int index) {
    return reuse_taken_[static_cast<std::size_t>(index)] == 0 && corridor::usable(c.status) &&
           c.mpcc.size() > 0 && contains_segment(c.full, a, b) && contains_segment(c.mpcc, a, b);
  };
  const corridor::Corridor* pick = nullptr;
  const Eigen::AlignedBox3d* pick_box = nullptr;
  std::uint32_t pick_stamp = 0;
  int pick_index = -1;
  for (int i = 0; i < prev.num_segments && pick == nullptr; ++i) {
    if (candidate(prev.corridors[i], i)) {
      pick = &prev.corridors[i];
      pick_box = &prev.corridor_boxes[i];
      pick_stamp = prev.corridor_stamps[i];
      pick_index = i;
    }
  }
  if (pick == nullptr && candidate(prev.local_corridor, config_.max_segments)) {
    pick = &prev.local_corridor;
    pick_box = &prev.local_corridor_box;
    pick_stamp = prev.local_corridor_stamp;
    pick_index = config_.max_segments;
  }
  if (pick == nullptr) return false;
  // Re-certify on the current map: the points a fresh build of the old seed would get (its crop
  // box + r), so new obstacles since the last cycle are seen. Only the points of blocks changed
  // since the last certificate need checking: the others were certified then and forgetting
  // voxels only removes points.
  const double r = config_.corridor.robot_radius;
  const Eigen::Vector3d lo = pick_box->min().array() - r, hi = pick_box->max().array() + r;
  map_.queryChangedSince(lo, hi, pick_stamp, crop_);  // one walk of the box's block stamps
  if (!certifies(pick->mpcc, crop_, r) || !certifies(pick->full, crop_, r)) return false;
  pick_stamp = map_.changeStamp();
  copy_corridor(*pick, out);
  box = *pick_box;
  stamp = pick_stamp;
  reuse_taken_[static_cast<std::size_t>(pick_index)] = 1;
  return true;
}

void FrontEnd::build_braking_plan(const Eigen::Vector3d& hold, const Eigen::Vector3d& velocity,
                                  FrontEndPlan& plan) {
  plan.braking = true;
  plan.p_c = hold;
  plan.p_G = hold;
  plan.astar_path.clear();
  plan.path.clear();
  plan.path.push_back(hold);
  plan.num_segments = 0;
  plan.waypoint_fallbacks = 0;
  // A resting one-segment curve at the hold point, so that consumers always find a valid curve.
  trajectory::PiecewiseQuintic::Coeffs c = trajectory::PiecewiseQuintic::Coeffs::Zero();
  c.col(0) = hold;
  const double one = 1.0;
  plan.trajectory.set(1, &one, &c);
  plan.waypoints.col(0) = hold;
  plan.waypoints.col(1) = hold;
  plan.durations(0) = one;
  // Every stage at the hold point; the tangent keeps the direction of flight (the MPCC lag error
  // then brakes along it).
  const double speed = velocity.norm();
  const Eigen::Vector3d tangent =
      speed > 1e-6 ? Eigen::Vector3d(velocity / speed) : Eigen::Vector3d::UnitX();
  for (trajectory::PathSample& s : plan.stages) {
    s.theta = 0.0;
    s.time = 0.0;
    s.position = hold;
    s.tangent = tangent;
    s.curvature = 0.0;
  }
  plan.reused_corridors = 0;
  plan.local_corridor_status =
      build_corridor(hold, hold + config_.braking_box_half_width * 0.5 * tangent,
                     plan.local_corridor, plan.local_corridor_box, plan.local_corridor_stamp);
  if (!corridor::usable(plan.local_corridor_status)) {
    // No certified corridor around the hold point: a small box (the MPCC rows stay finite).
    plan.local_corridor.full.clear();
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(config_.braking_box_half_width);
    corridor::add_box_faces(hold - h, hold + h, plan.local_corridor.full);
    plan.local_corridor.mpcc.faces = plan.local_corridor.full.faces;
  }
}

}  // namespace loong::frontend
