// The trial loop of the reference simulator (issue 5): at the control rate (100 Hz) the
// controller gets the estimated state and the sensed points, its command drives the CVODE plant
// for one tick; LiDAR frames (10 Hz) are cast against the world from the true pose and
// accumulated into the SensedCloud. A trial ends at the goal (within goal_radius and slower than
// goal_speed), on collision (world truth, swept between ticks, robot radius), on solver failure
// (kFailed, or more than max_fallback_cycles consecutive kFallback cycles), on CVODE failure, or
// at the time limit. The runner knows nothing about the planner behind the Controller.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "models/quadrotor.hpp"
#include "plant/plant.hpp"
#include "plant/plant_fcu.hpp"
#include "scenario/controller.hpp"
#include "scenario/failure_analysis.hpp"
#include "scenario/flight_metrics.hpp"
#include "scenario/mission.hpp"
#include "scenario/trial_log.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace loong::scenario {

struct RunnerConfig {
  // Plant: params, integrator tolerances, motor lag, rate-loop gains, delay, noise, wind. Its
  // tick_rate_hz is the control rate; input_mode is taken from the controller.
  plant::PlantConfig plant;
  plant::GeneratedModelFunctions model = plant::defaultGeneratedModel();
  // The simulated FCU a trial flies through, for the controller's setpoint kind; empty: the
  // plant directly (plant::PlantFcu). plant::SitlFcu puts a real socket and wire link between.
  std::function<std::unique_ptr<plant::SimulatedFcu>(fcu::SetpointKind, const plant::PlantConfig&,
                                                     const plant::GeneratedModelFunctions&)>
      fcu;
  Eigen::Vector3d body_rate_max{10.0, 10.0, 0.3};  // rad/s, for the metrics (airframe limits)
  double time_limit = 30.0;                        // s
  double goal_radius = 1.0;                        // m
  double goal_speed = 1.0;    // m/s: arrival means being in the goal region this slowly
  double robot_radius = 0.2;  // m, collision truth
  bool lidar_enabled = true;
  sim::LidarConfig lidar;            // frame_rate must divide the control rate
  double sensed_voxel = 0.1;         // m, de-duplication of the sensed points
  int max_fallback_cycles = 20;      // consecutive kFallback cycles before a solver failure
  double corridor_tolerance = 0.01;  // m
  FailureConfig failure;             // the cause rule of a failed trial (failure_analysis.hpp)
  std::size_t snapshot_cycles = 50;  // last cycles whose plan and corridor the log keeps
  double failure_sensed_box = 16.0;  // m, half side of the sensed points kept around a failure
  // The log's corridor trace (corridor_trace.hpp): one issued corridor per this many metres
  // flown (0: none), at most this many (the spacing doubles when full).
  double corridor_trace_spacing = 2.0;
  std::size_t corridor_trace_capacity = 64;
};

struct TrialResult {
  Mission mission;
  TrialLog log;
  TrialMetrics metrics;
  double wall_seconds = 0.0, cpu_seconds = 0.0;  // of the whole trial (plant, LiDAR, controller)
  std::size_t lidar_frames = 0, sensed_points = 0;
  std::optional<TrialFailure> failure;  // nullopt for a success
  // Sensed points within failure_sensed_box of the failure position (for the pictures).
  std::vector<Eigen::Vector3d> sensed_near_failure;
};

struct CampaignResult {
  std::vector<TrialResult> trials;
  CampaignMetrics metrics;
  double wall_seconds = 0.0, cpu_seconds = 0.0;
  // Simulated time / wall (and / process CPU) time: > 1 means faster than real time.
  double real_time_ratio = 0.0, real_time_ratio_cpu = 0.0;
};

// Initial state for a mission: at rest at start, yawed, rotors at the least-norm hover thrusts.
Eigen::VectorXd hover_state(const models::QuadrotorParams& params, const Mission& mission);

// The metric limits of a plant configuration (mass, summed thrust_max, body-rate limits).
MetricLimits metric_limits(const RunnerConfig& config);

class ScenarioRunner {
 public:
  // Keeps a reference to the world. Throws std::invalid_argument naming the bad field.
  ScenarioRunner(const sim::World& world, RunnerConfig config);

  // One trial; validates the mission against the world first (start/goal inside an obstacle).
  TrialResult run_trial(Controller& controller, const Mission& mission) const;
  // Every trial of make_trials(nominal, trials, seed, ...); `progress` (optional) is called after
  // each trial with its index.
  CampaignResult run_campaign(
      Controller& controller, const Mission& nominal, int trials, std::uint64_t seed,
      const StartPerturbation& perturbation = {},
      const std::function<void(int, const TrialResult&)>& progress = {}) const;

  const RunnerConfig& config() const { return config_; }

 private:
  const sim::World& world_;
  RunnerConfig config_;
  int ticks_per_frame_ = 10;
};

}  // namespace loong::scenario
