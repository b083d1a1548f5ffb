// `loong sim`: closed-loop flights in the reference simulator (CVODE plant, LiDAR, world truth):
// one or more trials start -> goal, the paper's metrics as a summary, JSON and a report folder.
#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "airframe/airframe.hpp"
#include "campaign/corridor_slice.hpp"
#include "cli_io.hpp"
#include "commands.hpp"
#include "config/closed_loop_config.hpp"
#include "config/frontend_config_json.hpp"
#include "config/runtime_config.hpp"
#include "plant/sitl_fcu.hpp"
#include "plot/atomic_file.hpp"
#include "scenario/collective_floor.hpp"
#include "scenario/cycle_profile_csv.hpp"
#include "scenario/flight_report.hpp"
#include "scenario/frontend_reference.hpp"
#include "scenario/level_flight_bound.hpp"
#include "scenario/mpcc_controller.hpp"
#include "scenario/point_mass_bound.hpp"
#include "scenario/polyline_reference.hpp"
#include "scenario/scenario_runner.hpp"
#include "scenario/tracking_controller.hpp"
#include "shipped_files.hpp"
#include "sim/world_spec.hpp"
#include "solver/mpcc_solver.hpp"

namespace loong::cli {

namespace {

struct SimArgs {
  std::string world, start, goal, airframe, json, report, waypoints, profile;
  std::string controller = "mpcc";
  std::string reference = "straight";
  std::string lidar = "generic360";
  // The simulated FCU: rotor-thrust (the plant's rotors take the MPCC's thrusts) or rate-loop
  // (body rates + collective through the rate-loop FCU model, plant/rate_controller.hpp).
  std::string fcu = "rotor-thrust";
  int fcu_delay_ticks = 0;  // rate-loop: control ticks from setpoint to the FCU's rate loop
  // rate-loop: how the body-rate setpoint inverts the rate loop (setpoint_shaper.hpp):
  // feedforward (w + w'/k), deadbeat (on the measured w), none (the plan's w as it is).
  std::string rate_shaper = "feedforward";
  // Software in the loop (`loong fcu-bridge --sitl`): the simulator plays the FCU behind a real
  // socket and the runtime's wire link flies it; empty: in process.
  std::optional<plant::SitlConfig> sitl;
  double lidar_resolution = 0.3;        // deg, generic360 only
  std::string flight_band = "1.0,3.5";  // frontend reference: z_min,z_max of the robot centre
  int trials = 1;
  // >= 0: fly only this trial (0-based) of the --trials N campaign of --seed S (the same start
  // perturbation as trial I of the whole campaign): one job of `loong campaign`.
  int trial_index = -1;
  std::uint64_t seed = 1;
  double time_limit = 30.0, goal_radius = 1.0, goal_speed = 1.0, robot_radius = 0.2;
  double cruise_speed = 5.0;      // tracking controller only
  double window = 90.0;           // m, horizontal map window of the front end
  double braking_eta = 0.95;      // fraction of the level-flight deceleration braking plans with
  double tilt_max_deg = 85.0;     // MPCC tilt bound on every soft-row stage (180: none)
  double clearance_margin = 0.1;  // m, front-end corridor radius beyond robot + voxel
  bool quiet = false;
  bool no_observed_limit = false;  // frontend reference: fly into unobserved space (ablation)
  // --config: the runtime configuration file (empty: the built-in defaults, which equal the
  // flag defaults above). apply_config_file fills every flag not given from it.
  std::string config;
  config::RuntimeConfig file;
  int map_spread = 1;  // frontend reference: cycles a frame's map insertion spans
  bool map_keep_first =
      false;  // frontend reference: a voxel keeps its first point (config's default)
  bool map_keep_latest = false;  // frontend reference: a voxel keeps its latest point
};

// The settings this run flies: the file's, with the flag-backed ones as the flags now hold them.
config::RuntimeConfig settings_of(const SimArgs& args);

// An output path whose folder does not exist is an error before the (possibly long) run, not
// after it.
void require_writable_parent(const std::string& path, const char* option) {
  if (path.empty()) return;
  const std::filesystem::path parent =
      std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  if (!std::filesystem::is_directory(parent))
    throw std::runtime_error(
        fmt::format("{}: folder '{}' does not exist", option, parent.string()));
}

// The sensor of a `--lidar` name. generic360 is the sensor of the paper's simulations (SUPER's
// simulator, config high_speed.yaml: a 360 deg LiDAR with a 178 deg vertical field of view,
// 0.3 deg resolution, 70 m range, 0.1 m blind zone, 10 Hz); mid360 the real vehicle's Livox.
sim::LidarConfig lidar_config(const SimArgs& args) {
  config::SensorSettings sensor;
  config::from_string(args.lidar, sensor.lidar);  // the name is checked in run_sim
  sensor.resolution_deg = args.lidar_resolution;
  return config::lidar_config(sensor);
}

// Everything a controller needs that must outlive the campaign (solver, reference source).
struct ControllerSetup {
  std::unique_ptr<solver::MpccSolver> solver;
  std::unique_ptr<scenario::ReferenceSource> reference;
  std::unique_ptr<scenario::Controller> controller;
  std::optional<scenario::FrontEndReferenceConfig> frontend;  // what the front end was built with
};

// "X,Y,Z;X,Y,Z;..." -> points (empty text: none).
std::vector<Eigen::Vector3d> parse_waypoints(const std::string& text) {
  return parse_point_list(text, "--waypoints");
}

// "ZMIN,ZMAX" -> (z_min, z_max), z_min < z_max.
std::pair<double, double> parse_band(const std::string& text) {
  const std::size_t comma = text.find(',');
  double lo = 0.0, hi = 0.0;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    std::size_t used = 0;
    lo = std::stod(text.substr(0, comma), &used);
    if (used != comma) throw std::invalid_argument("trailing text");
    const std::string rest = text.substr(comma + 1);
    hi = std::stod(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw std::runtime_error("--flight-band must be ZMIN,ZMAX (metres), got '" + text + "'");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw std::runtime_error("--flight-band: need finite ZMIN < ZMAX, got '" + text + "'");
  return {lo, hi};
}

fcu::SetpointKind fcu_kind(const SimArgs& args) {
  if (args.fcu == "rotor-thrust") return fcu::SetpointKind::kRotorThrust;
  if (args.fcu == "rate-loop") return fcu::SetpointKind::kBodyRate;
  throw std::runtime_error("--fcu must be 'rotor-thrust' or 'rate-loop', got '" + args.fcu + "'");
}

// What the MPCC's setpoint shaper knows of the simulated rate-loop FCU: its proportional gains
// are the first-order bandwidths (rate_controller.hpp: w' = kp (w_sp - w) + ...), and the delay.
scenario::RateLoopModel rate_loop_model(const SimArgs& args) {
  if (args.fcu_delay_ticks < 0 || args.fcu_delay_ticks > 20)
    throw std::runtime_error(
        fmt::format("--fcu-delay-ticks must be in 0..20, got {}", args.fcu_delay_ticks));
  scenario::RateLoopModel m;
  const plant::RateLoopConfig plant_loop;
  m.bandwidth = plant_loop.gains.kp;
  m.delay = args.fcu_delay_ticks * 0.01;  // the control tick
  if (args.rate_shaper == "deadbeat") {
    m.deadbeat = true;
  } else if (args.rate_shaper == "none") {
    m.bandwidth.setZero();
  } else if (args.rate_shaper != "feedforward") {
    throw std::runtime_error("--rate-shaper must be feedforward, deadbeat or none, got '" +
                             args.rate_shaper + "'");
  }
  return m;
}

ControllerSetup make_controller(const SimArgs& args, const airframe::Airframe& af) {
  ControllerSetup c;
  if (args.controller == "tracking") {
    if (af.params.name != "loong_default")
      throw std::runtime_error(
          "--controller tracking flies the linked default model only; use "
          "--controller mpcc for airframe '" +
          af.params.name + "'");
    scenario::TrackingConfig tc;
    tc.cruise_speed = args.cruise_speed;
    tc.body_rate_max = af.limits.body_rate_max;
    c.controller = std::make_unique<scenario::TrackingController>(af.params, tc);
    return c;
  }
  if (args.controller != "mpcc")
    throw std::runtime_error("--controller must be 'mpcc' or 'tracking', got '" + args.controller +
                             "'");
  // The airframe as the closed loop flies it: with the collective floor of the runtime
  // configuration unless the file sets its own collective range.
  const config::RuntimeConfig settings = settings_of(args);
  const airframe::Airframe flown =
      settings.controller.collective_floor ? scenario::with_collective_floor(af) : af;
  c.solver = std::make_unique<solver::MpccSolver>(solver::MpccSolver::from_airframe(flown));
  scenario::PolylineReferenceConfig prc;
  prc.corridor.robot_radius = args.robot_radius;
  prc.corridor.max_faces = std::max(1, c.solver->iface().ng - 1);  // one row: the tilt bound
  if (args.reference == "frontend") {
    // The same function builds `loong plan`'s front end (config/closed_loop_config.hpp).
    c.frontend = config::frontend_config(settings, config::shape_of(c.solver->iface()),
                                         timealloc_weights_path());
    if (args.map_spread < 1) throw std::runtime_error("--map-spread must be >= 1");
    c.frontend->map_spread_cycles = args.map_spread;
    if (args.map_keep_first && args.map_keep_latest)
      throw std::runtime_error("--map-keep-first and --map-keep-latest exclude each other");
    if (args.map_keep_first) c.frontend->map.keep_first_point = true;
    if (args.map_keep_latest) c.frontend->map.keep_first_point = false;
    const scenario::FrontEndReferenceConfig& fc = *c.frontend;
    c.reference = std::make_unique<scenario::FrontEndReference>(fc);
  } else if (args.reference == "straight") {
    c.reference =
        std::make_unique<scenario::PolylineReference>(parse_waypoints(args.waypoints), prc);
  } else {
    throw std::runtime_error("--reference must be 'straight' or 'frontend', got '" +
                             args.reference + "'");
  }
  scenario::MpccControllerConfig mc = scenario::mpcc_controller_config(af);
  mc.setpoint = fcu_kind(args);
  mc.rate_loop = rate_loop_model(args);
  // The braking plans with braking_eta of the level-flight deceleration (SUPER map, 10 trials
  // each: 0.95 8/10, 0.5 6/10; docs/notes/2026-12-18-closed-loop.md).
  mc.braking.eta = args.braking_eta;
  mc.tilt_max = args.tilt_max_deg * std::numbers::pi / 180.0;
  c.controller = std::make_unique<scenario::MpccController>(*c.solver, *c.reference, mc);
  return c;
}

// Trial args.trial_index of the args.trials-trial campaign (make_trials: the same perturbed start
// as in the whole campaign), as a campaign result of one trial.
scenario::CampaignResult one_trial(const scenario::ScenarioRunner& runner,
                                   scenario::Controller& controller,
                                   const scenario::Mission& nominal, const SimArgs& args,
                                   const sim::World& world) {
  const std::vector<scenario::Mission> missions =
      scenario::make_trials(nominal, args.trials, args.seed, {}, world, args.robot_radius);
  scenario::CampaignResult c;
  c.trials.push_back(runner.run_trial(controller, missions.at(std::size_t(args.trial_index))));
  const scenario::TrialResult& t = c.trials.back();
  c.metrics = scenario::aggregate({t.log}, {t.metrics});
  c.wall_seconds = t.wall_seconds;
  c.cpu_seconds = t.cpu_seconds;
  if (c.wall_seconds > 0.0) c.real_time_ratio = c.metrics.simulated_time / c.wall_seconds;
  if (c.cpu_seconds > 0.0) c.real_time_ratio_cpu = c.metrics.simulated_time / c.cpu_seconds;
  return c;
}

// The flown path at 10 Hz (every 10th control tick and the last sample) as [t, x, y, z, speed]
// rows in mm / ms precision: what a campaign's overlay picture draws.
nlohmann::json track_json(const scenario::TrialResult& t) {
  nlohmann::json rows = nlohmann::json::array();
  const auto& s = t.log.samples;
  const auto r3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i % 10 != 0 && i + 1 != s.size()) continue;
    rows.push_back({r3(s[i].time), r3(s[i].position.x()), r3(s[i].position.y()),
                    r3(s[i].position.z()), r3(s[i].velocity.norm())});
  }
  return rows;
}

int run_sim(const SimArgs& args) {
  const Eigen::Vector3d start = parse_point(args.start, "--start");
  const Eigen::Vector3d goal = parse_point(args.goal, "--goal");
  if (args.trials < 1) throw std::runtime_error("--trials must be >= 1");
  if (args.trial_index < -1 || args.trial_index >= args.trials)
    throw std::runtime_error(fmt::format("--trial-index must be in 0..{} (--trials {}), got {}",
                                         args.trials - 1, args.trials, args.trial_index));
  if (!(args.time_limit > 0.0)) throw std::runtime_error("--time-limit must be > 0");
  if (args.lidar != "generic360" && args.lidar != "mid360" && args.lidar != "uniform" &&
      args.lidar != "off")
    throw std::runtime_error("--lidar must be generic360, mid360, uniform or off, got '" +
                             args.lidar + "'");
  if (args.lidar == "generic360" &&
      !(args.lidar_resolution >= 0.1 && args.lidar_resolution <= 10.0))
    throw std::runtime_error(
        fmt::format("--lidar-resolution must be in [0.1, 10] deg, got {}", args.lidar_resolution));
  fcu_kind(args);  // --fcu and --fcu-delay-ticks are checked before the run
  rate_loop_model(args);
  require_writable_parent(args.json, "--json");
  require_writable_parent(args.report, "--report");
  require_writable_parent(args.profile, "--profile");

  const sim::WorldSpec spec = sim::parse_world_spec(args.world);
  const std::unique_ptr<sim::World> world = sim::make_world(spec);
  scenario::Mission nominal;
  nominal.start = start;
  nominal.goal = goal;
  nominal.yaw = scenario::heading_to_goal(start, goal);
  // Before the (possibly slow) solver build: a bad start fails at once.
  scenario::validate_mission(nominal, *world, args.robot_radius);
  if (args.reference == "frontend") {
    const auto [z_min, z_max] = parse_band(args.flight_band);
    for (const auto& [what, p] : {std::pair{"--start", start}, std::pair{"--goal", goal}})
      if (p.z() < z_min || p.z() > z_max)
        throw std::runtime_error(
            fmt::format("{}: z = {} is outside --flight-band [{}, {}]", what, p.z(), z_min, z_max));
  }
  const std::string airframe_path = args.airframe.empty() ? default_airframe_path() : args.airframe;
  const airframe::Airframe af = airframe::load_airframe(airframe_path);
  ControllerSetup setup = make_controller(args, af);
  scenario::Controller& controller = *setup.controller;

  scenario::RunnerConfig rc;
  rc.plant.params = af.params;
  // The plant integrates the model generated with the solver: the same airframe either way.
  if (setup.solver) rc.model = scenario::plant_model_of(setup.solver->iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.plant.command_delay_ticks = args.fcu_delay_ticks;
  if (args.sitl) {
    if (controller.setpoint_kind() != fcu::SetpointKind::kBodyRate)
      throw std::runtime_error("software in the loop flies body rates (--fcu rate-loop)");
    rc.fcu = [sc = *args.sitl](
                 fcu::SetpointKind, const plant::PlantConfig& pc,
                 const plant::GeneratedModelFunctions& m) -> std::unique_ptr<plant::SimulatedFcu> {
      return std::make_unique<plant::SitlFcu>(sc, pc, m);
    };
  }
  rc.time_limit = args.time_limit;
  rc.goal_radius = args.goal_radius;
  rc.goal_speed = args.goal_speed;
  rc.robot_radius = args.robot_radius;
  rc.lidar_enabled = args.lidar != "off";
  if (rc.lidar_enabled) rc.lidar = lidar_config(args);
  const scenario::ScenarioRunner runner(*world, rc);

  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  const scenario::CampaignResult result =
      args.trial_index >= 0
          ? one_trial(runner, controller, nominal, args, *world)
          : runner.run_campaign(controller, nominal, args.trials, args.seed, {},
                                [&](int i, const scenario::TrialResult& t) {
                                  if (progress)
                                    fmt::print(stderr, "trial {}/{}: {} after {:.2f} s\n", i + 1,
                                               args.trials, scenario::to_string(t.log.outcome),
                                               t.log.end_time);
                                });

  scenario::ReportContext ctx;
  ctx.world_spec = args.world;
  ctx.world_description = world->describe();
  ctx.airframe = af.params.name + " (" + af.source + ")";
  ctx.controller = controller.name();
  ctx.start = start;
  ctx.goal = goal;
  ctx.seed = args.seed;
  ctx.robot_radius = args.robot_radius;
  ctx.failure = rc.failure;
  ctx.mass = af.params.mass;
  double f_max = 0.0;
  for (const auto& r : af.params.rotors) f_max += r.thrust_max;
  ctx.collective_limit = f_max / af.params.mass;
  ctx.body_rate_limit = af.limits.body_rate_max;
  // Straight-line yardsticks, rest to rest, the progress-speed cap: level flight with the
  // horizontal body drag along the path (closed form), and the thrust-vector point mass with the
  // body's anisotropic drag (level_flight_bound.hpp, the tighter one).
  if (ctx.collective_limit > af.params.gravity) {
    const double L = (goal - start).norm();
    ctx.bound = scenario::min_time_rest_to_rest(
        L, {.accel_max = scenario::level_flight_accel_max(ctx.collective_limit, af.params.gravity),
            .drag = af.params.drag.x(),
            .speed_max = af.limits.progress_speed_max});
    const scenario::LevelFlightBody body{.collective_max = ctx.collective_limit,
                                         .gravity = af.params.gravity,
                                         .drag_xy = af.params.drag.x(),
                                         .drag_z = af.params.drag.z()};
    ctx.body_drag_bound = scenario::min_time_level_flight(L, body, af.limits.progress_speed_max);
    scenario::LevelFlightBody isotropic = body;
    isotropic.drag_z = body.drag_xy;
    ctx.bound_profile = scenario::min_time_level_flight(L, isotropic, af.limits.progress_speed_max);
  }

  if (!args.json.empty()) {
    nlohmann::json j = scenario::campaign_json(result, ctx);
    if (setup.frontend) j["frontend_config"] = config::frontend_config_json(*setup.frontend);
    if (args.trial_index >= 0) {
      j["trial_index"] = args.trial_index;
      j["per_trial"][0]["index"] = args.trial_index;
      j["track"] = track_json(result.trials.front());
      // The corridors flown through, as height slices (campaign/corridor_slice.hpp).
      const scenario::CorridorTrace& trace = result.trials.front().log.corridors;
      j["corridors"] =
          campaign::slices_json(campaign::trace_slices(trace.items()), trace.spacing());
    }
    if (args.fcu != "rotor-thrust" || args.sitl) {  // the default run's JSON stays as it was
      j["fcu"] = {{"kind", args.fcu},
                  {"delay_ticks", args.fcu_delay_ticks},
                  {"rate_shaper", args.rate_shaper}};
      if (args.sitl) {
        const bool msp = args.sitl->protocol == plant::SitlProtocol::kMsp;
        j["fcu"]["sitl"] = {{"protocol", msp ? "msp" : "mavlink"},
                            {"transport", msp ? "tcp" : "udp"},
                            {"host", args.sitl->host},
                            {"port", args.sitl->port}};
      }
    }
    plot::write_file_atomically(args.json, j.dump(2) + "\n");
  }
  if (!args.profile.empty())
    plot::write_file_atomically(args.profile, scenario::cycle_profile_csv(result));
  if (!args.report.empty()) scenario::write_report_folder(args.report, result, ctx, *world);
  if (!args.quiet) fmt::print("{}", scenario::summary_markdown(result, ctx));
  return 0;
}

// A flag-backed setting: the flag's value when it was given (flags win), else the file's.
template <class T>
void fill(const CLI::App& sub, const char* flag, T& arg, const T& file_value) {
  if (sub.count(flag) == 0) arg = file_value;
}

// An enum-valued flag takes the file's value by its name; a given flag's text is checked where
// it always was (run_sim, make_controller).
template <class Enum>
void fill_name(const CLI::App& sub, const char* flag, std::string& arg, Enum file_value) {
  if (sub.count(flag) == 0) arg = config::to_string(file_value);
}

void apply_config_file(SimArgs& args, const CLI::App& sub) {
  if (!args.config.empty()) args.file = config::load_runtime_config(args.config);
  const config::RuntimeConfig& f = args.file;
  fill(sub, "--robot-radius", args.robot_radius, f.vehicle.robot_radius);
  fill_name(sub, "--lidar", args.lidar, f.sensor.lidar);
  fill(sub, "--lidar-resolution", args.lidar_resolution, f.sensor.resolution_deg);
  fill(sub, "--window", args.window, f.frontend.window);
  fill(sub, "--clearance-margin", args.clearance_margin, f.frontend.clearance_margin);
  // fmt's shortest round-trip form: parse_band reads back the file's exact numbers.
  if (sub.count("--flight-band") == 0)
    args.flight_band = fmt::format("{},{}", f.frontend.z_min, f.frontend.z_max);
  if (sub.count("--no-observed-limit") == 0) args.no_observed_limit = !f.frontend.observed_limit;
  fill_name(sub, "--controller", args.controller, f.controller.kind);
  fill_name(sub, "--reference", args.reference, f.controller.reference);
  fill(sub, "--braking-eta", args.braking_eta, f.controller.braking_eta);
  fill(sub, "--tilt-max", args.tilt_max_deg, f.controller.tilt_max_deg);
  fill(sub, "--cruise-speed", args.cruise_speed, f.controller.cruise_speed);
  fill(sub, "--time-limit", args.time_limit, f.trial.time_limit);
  fill(sub, "--goal-radius", args.goal_radius, f.trial.goal_radius);
  fill(sub, "--goal-speed", args.goal_speed, f.trial.goal_speed);
}

config::RuntimeConfig settings_of(const SimArgs& args) {
  config::RuntimeConfig s = args.file;
  s.vehicle.robot_radius = args.robot_radius;
  if (!config::from_string(args.lidar, s.sensor.lidar))
    throw std::runtime_error("--lidar must be generic360, mid360, uniform or off, got '" +
                             args.lidar + "'");
  s.sensor.resolution_deg = args.lidar_resolution;
  s.frontend.window = args.window;
  s.frontend.clearance_margin = args.clearance_margin;
  std::tie(s.frontend.z_min, s.frontend.z_max) = parse_band(args.flight_band);
  s.frontend.observed_limit = !args.no_observed_limit;
  s.controller.braking_eta = args.braking_eta;
  s.controller.tilt_max_deg = args.tilt_max_deg;
  s.controller.cruise_speed = args.cruise_speed;
  s.trial.time_limit = args.time_limit;
  s.trial.goal_radius = args.goal_radius;
  s.trial.goal_speed = args.goal_speed;
  return s;
}

}  // namespace

int run_sitl_mission(const SitlMission& m) {
  SimArgs a;
  a.world = m.world;
  a.start = m.start;
  a.goal = m.goal;
  a.reference = m.reference;
  a.airframe = m.airframe;
  a.lidar = m.lidar;
  a.json = m.json;
  a.trials = m.trials;
  a.seed = m.seed;
  a.time_limit = m.time_limit;
  a.quiet = m.quiet;
  a.fcu = "rate-loop";
  plant::SitlConfig sc;
  sc.protocol = m.mavlink ? plant::SitlProtocol::kMavlink : plant::SitlProtocol::kMsp;
  sc.host = m.host;
  sc.port = m.port;
  a.sitl = sc;
  return run_sim(a);
}

int run_demo_flight(const std::string& out_dir) {
  const auto dir = std::filesystem::path(out_dir);
  std::filesystem::create_directories(out_dir);
  // The paper's mission (Table II): the SUPER map, (0,-50,1.5) -> (0,50,1.5), the planning front
  // end on the sensed map, 10 seeded trials, the paper's simulated sensor.
  SimArgs a;
  const std::string map = super_map_path();
  std::error_code ec;
  if (std::filesystem::exists(map, ec)) {
    fmt::print("\nSUPER map mission, planning front end, 10 trials ({})\n", map);
    a.world = "map:" + map;
    a.reference = "frontend";
    a.trials = 10;
    a.time_limit = 20.0;
  } else {
    fmt::print("\nSUPER map not found at {}: flying the empty-world 100 m mission instead\n", map);
    a.world = "empty";
  }
  a.start = "0,-50,1.5";
  a.goal = "0,50,1.5";
  a.airframe = default_airframe_path();
  a.json = (dir / "flight.json").string();
  a.report = (dir / "flight").string();
  const int rc = run_sim(a);
  // The straight 100 m mission against its point-mass bound (the solver's own yardstick).
  SimArgs s;
  s.world = "empty";
  s.start = "0,-50,1.5";
  s.goal = "0,50,1.5";
  s.airframe = a.airframe;
  s.json = (dir / "straight.json").string();
  s.report = (dir / "straight").string();
  fmt::print("\nEmpty world, straight reference, 100 m\n");
  return std::max(rc, run_sim(s));
}

void register_sim(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* sub = app.add_subcommand("sim", "closed-loop flights in the reference simulator");
  sub->add_option("--world", args->world,
                  "empty | map:PATH.pcd | forest:seed=S[,density=D,radius=A-B,height=A-B,"
                  "size=XxY] | time-critical:seed=S")
      ->required();
  sub->add_option("--start", args->start, "start position X,Y,Z [m]")->required();
  sub->add_option("--goal", args->goal, "goal position X,Y,Z [m]")->required();
  sub->add_option("--trials", args->trials, "trials; > 1 perturbs the start (2 m, 10 deg)")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the start perturbation")->capture_default_str();
  sub->add_option("--trial-index", args->trial_index,
                  "fly only trial I (0-based) of the --trials campaign (a `loong campaign` job); "
                  "the JSON then has trial_index and the flown track");
  sub->add_option("--airframe", args->airframe, "airframe file (default: airframes/default.yaml)");
  sub->add_option("--controller", args->controller,
                  "mpcc (generated solver on the straight segment or --waypoints) | tracking "
                  "(geometric test double, default airframe only)")
      ->capture_default_str();
  sub->add_option("--reference", args->reference,
                  "straight (segment start -> goal, or --waypoints) | frontend (the planning "
                  "front end on the sensed map)")
      ->capture_default_str();
  sub->add_option("--fcu", args->fcu,
                  "simulated FCU: rotor-thrust (rotors take the MPCC's thrusts) | rate-loop "
                  "(body rates + collective through the rate-loop FCU model)")
      ->capture_default_str();
  sub->add_option("--rate-shaper", args->rate_shaper,
                  "rate-loop: feedforward (plan w + w'/k) | deadbeat (on the measured w) | none "
                  "(the plan's w as it is)")
      ->capture_default_str();
  sub->add_option("--fcu-delay-ticks", args->fcu_delay_ticks,
                  "control ticks (10 ms) from setpoint to the FCU, 0..20")
      ->capture_default_str();
  sub->add_option("--waypoints", args->waypoints, "reference waypoints X,Y,Z;X,Y,Z;... (mpcc)");
  sub->add_option("--flight-band", args->flight_band,
                  "ZMIN,ZMAX: height band of the robot centre for --reference frontend (virtual "
                  "ground and ceiling; the LiDAR barely sees the ground under the vehicle)")
      ->capture_default_str();
  sub->add_option("--lidar", args->lidar,
                  "generic360 (the paper's simulated sensor: 360 x 178 deg, 70 m) | mid360 (Livox "
                  "Mid-360: 360 x -7..52 deg) | uniform | off")
      ->capture_default_str();
  sub->add_option("--lidar-resolution", args->lidar_resolution,
                  "generic360 angular resolution, deg (SUPER's high-speed setting: 0.3)")
      ->capture_default_str();
  sub->add_option(
         "--window", args->window,
         "m, horizontal extent of the front end's map window (the plan reaches half of it)")
      ->capture_default_str();
  sub->add_option("--clearance-margin", args->clearance_margin,
                  "m, front-end corridor clearance beyond the robot radius and the map voxel")
      ->capture_default_str();
  sub->add_option("--tilt-max", args->tilt_max_deg,
                  "deg, MPCC tilt bound on every stage of the horizon (180: none)")
      ->capture_default_str();
  sub->add_option("--braking-eta", args->braking_eta,
                  "fraction of the level-flight deceleration the front-end braking plans with")
      ->capture_default_str();
  sub->add_option("--time-limit", args->time_limit, "s per trial")->capture_default_str();
  sub->add_option("--goal-radius", args->goal_radius, "m")->capture_default_str();
  sub->add_option("--goal-speed", args->goal_speed, "arrival speed bound, m/s")
      ->capture_default_str();
  sub->add_option("--robot-radius", args->robot_radius, "m, collision truth")
      ->capture_default_str();
  sub->add_option("--cruise-speed", args->cruise_speed, "m/s, tracking controller")
      ->capture_default_str();
  sub->add_option("--json", args->json, "write metrics and per-trial records as JSON");
  sub->add_option("--profile", args->profile,
                  "write each cycle's compute breakdown (phases, QP iterations) as CSV");
  sub->add_option("--report", args->report, "folder for SVG pictures and a Markdown summary");
  sub->add_flag("--quiet", args->quiet, "no summary, no progress");
  sub->add_option("--map-spread", args->map_spread,
                  "frontend: insert each LiDAR frame into the map over N cycles (compute spread)")
      ->capture_default_str();
  sub->add_flag("--map-keep-first", args->map_keep_first,
                "frontend: a map voxel keeps its first point (frontend.map_keep_first, default)");
  sub->add_flag("--map-keep-latest", args->map_keep_latest,
                "frontend: a map voxel keeps its latest point (its stored point wanders as the "
                "viewpoint moves: more corridor re-builds)");
  sub->add_flag("--no-observed-limit", args->no_observed_limit,
                "frontend reference: let the path run into space no LiDAR ray has crossed");
  sub->add_option("--config", args->config,
                  "runtime configuration (YAML, configs/default.yaml lists every key); the "
                  "flags given override it");
  commands.emplace_back(sub, [args, sub] {
    apply_config_file(*args, *sub);
    return run_sim(*args);
  });
}

}  // namespace loong::cli
