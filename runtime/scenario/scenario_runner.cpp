#include "scenario/scenario_runner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "frontend/cpu_timer.hpp"
#include "plant/plant_fcu.hpp"
#include "scenario/swept_collision.hpp"

namespace loong::scenario {

namespace {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

TrialSample sample_of(const Eigen::VectorXd& x, int n_rotors, double mass, double time,
                      double clearance) {
  TrialSample s;
  s.time = time;
  s.position = x.segment<3>(0);
  s.velocity = x.segment<3>(7);
  s.body_rate = x.segment<3>(10);
  s.thrust_sum = x.segment(13, n_rotors).sum();
  s.collective = s.thrust_sum / mass;
  s.tilt_deg = tilt_deg(x[3], x[4], x[5], x[6]);
  s.clearance = clearance;
  return s;
}

}  // namespace

const char* to_string(ControllerStatus s) {
  switch (s) {
    case ControllerStatus::kOk:
      return "ok";
    case ControllerStatus::kFallback:
      return "fallback";
    case ControllerStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

Eigen::VectorXd hover_state(const models::QuadrotorParams& params, const Mission& mission) {
  const int n = params.n_rotors();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(params.nx());
  x.segment<3>(0) = mission.start;
  x[3] = std::cos(0.5 * mission.yaw);
  x[6] = std::sin(0.5 * mission.yaw);
  // Least-norm rotor thrusts with total m g and zero torque (any rotor layout).
  Eigen::MatrixXd M(4, n);
  M.row(0).setOnes();
  M.bottomRows(3) = params.torque_map();
  const Eigen::Vector4d wrench(params.mass * params.gravity, 0.0, 0.0, 0.0);
  x.segment(13, n) = M.completeOrthogonalDecomposition().solve(wrench);
  return x;
}

MetricLimits metric_limits(const RunnerConfig& c) {
  MetricLimits m;
  m.mass = c.plant.params.mass;
  m.thrust_sum_max = 0.0;
  for (const auto& r : c.plant.params.rotors) m.thrust_sum_max += r.thrust_max;
  m.body_rate_max = c.body_rate_max;
  m.corridor_tolerance = c.corridor_tolerance;
  return m;
}

ScenarioRunner::ScenarioRunner(const sim::World& world, RunnerConfig config)
    : world_(world), config_(std::move(config)) {
  const auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("scenario runner: ") + what);
  };
  need(config_.time_limit > 0.0 && std::isfinite(config_.time_limit), "time_limit must be > 0");
  need(config_.goal_radius > 0.0, "goal_radius must be > 0");
  need(config_.goal_speed > 0.0, "goal_speed must be > 0");
  need(config_.robot_radius >= 0.0, "robot_radius must be >= 0");
  need(config_.sensed_voxel > 0.0, "sensed_voxel must be > 0");
  need(config_.max_fallback_cycles >= 0, "max_fallback_cycles must be >= 0");
  need(config_.body_rate_max.minCoeff() > 0.0, "body_rate_max must be > 0");
  need(config_.plant.tick_rate_hz > 0.0, "plant.tick_rate_hz must be > 0");
  need(config_.failure_sensed_box > 0.0, "failure_sensed_box must be > 0");
  need(config_.failure.ground_band >= 0.0 && config_.failure.sensed_margin >= 0.0,
       "failure.ground_band and failure.sensed_margin must be >= 0");
  if (config_.lidar_enabled) {
    need(config_.lidar.frame_rate > 0.0, "lidar.frame_rate must be > 0");
    const double ratio = config_.plant.tick_rate_hz / config_.lidar.frame_rate;
    need(std::abs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1.0,
         "lidar.frame_rate must divide the control rate (plant.tick_rate_hz)");
    ticks_per_frame_ = static_cast<int>(std::round(ratio));
    sim::Lidar check(config_.lidar);  // throws naming a bad LiDAR field
  }
}

TrialResult ScenarioRunner::run_trial(Controller& controller, const Mission& mission) const {
  validate_mission(mission, world_, config_.robot_radius);
  const double wall0 = wall_seconds(), cpu0 = process_cpu_seconds();
  TrialResult result;
  result.mission = mission;
  TrialLog& log = result.log;

  // The FCU seam: the simulated FCU that takes the controller's setpoint kind (plant_fcu.hpp).
  const std::unique_ptr<plant::SimulatedFcu> sim_fcu =
      config_.fcu ? config_.fcu(controller.setpoint_kind(), config_.plant, config_.model)
                  : std::make_unique<plant::PlantFcu>(controller.setpoint_kind(), config_.plant,
                                                      config_.model);
  plant::SimulatedFcu& fcu = *sim_fcu;
  const plant::Plant& plant = fcu.plant();
  const int n_rotors = config_.plant.params.n_rotors();
  const double mass = config_.plant.params.mass;
  const Eigen::VectorXd x0 = hover_state(config_.plant.params, mission);
  fcu.reset(x0);
  const std::optional<sim::Lidar> lidar =
      config_.lidar_enabled ? std::optional<sim::Lidar>(sim::Lidar(config_.lidar)) : std::nullopt;
  SensedCloud sensed(config_.sensed_voxel, std::max(2.0, config_.sensed_voxel));
  controller.reset(mission, x0);

  const double dt = plant.tick();
  const long max_ticks = static_cast<long>(std::ceil(config_.time_limit / dt - 1e-9));
  Eigen::VectorXd estimate = x0;  // the first cycle sees the exact initial state
  double clearance = world_.distance(mission.start);
  log.samples.reserve(static_cast<std::size_t>(max_ticks) + 1);
  log.samples.push_back(sample_of(x0, n_rotors, mass, 0.0, clearance));
  log.recent = SnapshotRing(config_.snapshot_cycles);
  log.corridors = CorridorTrace(config_.corridor_trace_spacing, config_.corridor_trace_capacity);
  double flown = 0.0;  // m, path length so far (for the corridor trace)
  bool collided = false;
  ControllerOutput out;
  frontend::CycleProfile profile;  // the step's phases (frontend/cycle_profile.hpp)
  sim::LidarFrame frame;
  int fallback_run = 0;
  std::uint64_t frame_index = 0;
  const auto finish = [&](TrialOutcome o, double t, std::string message) {
    log.outcome = o;
    log.end_time = t;
    log.message = std::move(message);
  };

  for (long k = 0;; ++k) {
    const double t = double(k) * dt;
    if (k >= max_ticks) {
      finish(TrialOutcome::kTimeLimit, t, "time limit reached");
      break;
    }
    const Eigen::VectorXd& x = plant.state();
    bool new_frame = false;
    if (lidar && k % ticks_per_frame_ == 0) {
      const Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
      frame = lidar->scan(world_, x.segment<3>(0), q.normalized(), frame_index++);
      sensed.insert(frame.points);
      new_frame = true;
    }
    ControllerInput in;
    in.time = t;
    in.state = &estimate;
    in.sensed = &sensed;
    in.frame = new_frame ? &frame : nullptr;
    out.corridor.clear();
    out.message.clear();
    out.diagnostics.solver_status.clear();
    out.diagnostics.frontend_status.clear();
    out.diagnostics.plan.clear();
    out.diagnostics.reference.clear();
    out.diagnostics.remaining = std::numeric_limits<double>::infinity();
    out.diagnostics.braking = false;
    profile.clear();
    frontend::active_cycle_profile = &profile;
    const double w0 = frontend::monotonic_ms(), c0 = frontend::thread_cpu_ms();
    controller.step(in, out);
    const double compute_ms = frontend::thread_cpu_ms() - c0;
    const double step_wall_ms = frontend::monotonic_ms() - w0;
    frontend::active_cycle_profile = nullptr;
    // The mapping thread's share (Controller::map), apart from the control cycle's.
    const double m0 = frontend::thread_cpu_ms();
    controller.map(in);
    const double mapping_ms = frontend::thread_cpu_ms() - m0;
    if (step_wall_ms > 0.0)
      for (double& v : profile.ms) v *= std::min(1.0, compute_ms / step_wall_ms);
    log.last_solver_status = out.diagnostics.solver_status;
    log.last_frontend_status = out.diagnostics.frontend_status;

    if (out.status == ControllerStatus::kFailed) {
      finish(TrialOutcome::kSolverFailure, t, "controller failed: " + out.message);
      break;
    }
    fallback_run = out.status == ControllerStatus::kFallback ? fallback_run + 1 : 0;
    if (fallback_run > config_.max_fallback_cycles) {
      finish(TrialOutcome::kSolverFailure, t,
             std::to_string(fallback_run) + " consecutive fallback cycles: " + out.message);
      break;
    }
    const fcu::SetpointStatus sent = fcu.send(out.setpoint, plant::sim_time_point(t));
    if (!fcu::accepted(sent)) {
      finish(TrialOutcome::kSolverFailure, t,
             std::string("setpoint rejected: ") + fcu::to_string(sent));
      break;
    }
    fcu.update(plant::sim_time_point(double(k + 1) * dt));  // one tick
    const plant::PlantStep& step = fcu.last_step();
    if (step.status != plant::PlantStatus::kOk) {
      finish(TrialOutcome::kPlantFailure, t, step.message);
      break;
    }
    const Eigen::Vector3d p_prev = log.samples.back().position;
    const Eigen::Vector3d p = step.true_state.segment<3>(0);
    const double clear_new = world_.distance(p);
    TrialSample s = sample_of(step.true_state, n_rotors, mass, step.time, clear_new);
    s.compute_ms = compute_ms;
    s.mapping_ms = mapping_ms;
    s.fallback = out.status == ControllerStatus::kFallback;
    s.remaining = out.diagnostics.remaining;
    s.braking = out.diagnostics.braking;
    s.lidar_frame = new_frame;
    s.profile = profile;
    if (out.corridor.size() > 0) {
      s.has_corridor = true;
      s.corridor_excess = std::max(0.0, out.corridor.max_excess(p));
    }
    const SweepResult sweep =
        swept_collision(world_, p_prev, clearance, p, clear_new, config_.robot_radius);
    s.clearance = std::min(clear_new, sweep.min_clearance);
    log.samples.push_back(s);
    CycleSnapshot& snap = log.recent.push();
    snap.time = t;
    snap.position = p;
    snap.plan = out.diagnostics.plan;
    snap.reference = out.diagnostics.reference;
    snap.corridor.faces = out.corridor.faces;
    flown += (p - p_prev).norm();
    log.corridors.offer(t, flown, p, out.corridor);
    clearance = clear_new;
    estimate = step.measured_state;
    if (sweep.collision) {
      const Eigen::Vector3d c = p_prev + sweep.fraction * (p - p_prev);
      log.end_position = c;
      collided = true;
      finish(TrialOutcome::kCollision, t + sweep.fraction * dt,
             "collision at (" + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
                 std::to_string(c.z()) + ")");
      break;
    }
    if ((p - mission.goal).norm() <= config_.goal_radius &&
        step.true_state.segment<3>(7).norm() <= config_.goal_speed) {
      finish(TrialOutcome::kGoal, step.time, "goal reached");
      break;
    }
  }
  if (!collided) log.end_position = log.samples.back().position;
  log.corridors.close();  // the trace ends with the last corridor issued
  result.failure = analyse_failure(log, config_.robot_radius, sensed, config_.failure, &world_);
  if (result.failure) {
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(config_.failure_sensed_box);
    sensed.query_box(result.failure->position - h, result.failure->position + h,
                     result.sensed_near_failure);
  }
  result.metrics = compute_trial_metrics(log, metric_limits(config_));
  result.lidar_frames = frame_index;
  result.sensed_points = sensed.size();
  result.wall_seconds = wall_seconds() - wall0;
  result.cpu_seconds = process_cpu_seconds() - cpu0;
  return result;
}

CampaignResult ScenarioRunner::run_campaign(
    Controller& controller, const Mission& nominal, int trials, std::uint64_t seed,
    const StartPerturbation& perturbation,
    const std::function<void(int, const TrialResult&)>& progress) const {
  validate_mission(nominal, world_, config_.robot_radius);
  const std::vector<Mission> missions =
      make_trials(nominal, trials, seed, perturbation, world_, config_.robot_radius);
  CampaignResult c;
  std::vector<TrialLog> logs;
  std::vector<TrialMetrics> metrics;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    c.trials.push_back(run_trial(controller, missions[i]));
    logs.push_back(c.trials.back().log);
    metrics.push_back(c.trials.back().metrics);
    c.wall_seconds += c.trials.back().wall_seconds;
    c.cpu_seconds += c.trials.back().cpu_seconds;
    if (progress) progress(static_cast<int>(i), c.trials.back());
  }
  c.metrics = aggregate(logs, metrics);
  if (c.wall_seconds > 0.0) c.real_time_ratio = c.metrics.simulated_time / c.wall_seconds;
  if (c.cpu_seconds > 0.0) c.real_time_ratio_cpu = c.metrics.simulated_time / c.cpu_seconds;
  return c;
}

}  // namespace loong::scenario
