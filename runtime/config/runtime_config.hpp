#pragma once
// The runtime configuration of a closed-loop flight: sensor, planning front end, controller and
// trial settings that `loong sim` flies and `loong plan` plans with (configs/default.yaml lists
// every key with its default; README.md in this folder describes them).
//
// Every key is optional (a missing key keeps its default), so a file can hold only what it
// changes. What is there is checked strictly, like an airframe file: an unknown or duplicate key,
// a wrong type, NaN/Inf or a value out of its range throws RuntimeConfigError naming the file,
// the line, the key and the reason.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace YAML {
class Node;
}

namespace loong::config {

// The largest runtime config file read (the shipped default is ~3 KB).
inline constexpr std::size_t kMaxRuntimeConfigBytes = 1 << 20;

struct RuntimeConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class LidarKind { generic360, mid360, uniform, off };
enum class TimeAllocation { heuristic, mlp };
enum class ControllerKind { mpcc, tracking };
enum class ReferenceKind { straight, frontend };
// Where the front end puts the waypoints between adjacent corridors: the Chebyshev centre of
// their intersection (the paper's default), or the midpoint of the seed path's chord inside the
// overlap (the paper's Table II ablation "w.o. passing SFC intersection").
enum class WaypointPlacement { chebyshev_center, seed_overlap_midpoint };

const char* to_string(LidarKind k);
const char* to_string(TimeAllocation a);
const char* to_string(ControllerKind k);
const char* to_string(ReferenceKind k);
const char* to_string(WaypointPlacement w);
// The value of a name as in the file; false (out unchanged) for any other text.
bool from_string(std::string_view name, LidarKind& out);
bool from_string(std::string_view name, TimeAllocation& out);
bool from_string(std::string_view name, ControllerKind& out);
bool from_string(std::string_view name, ReferenceKind& out);
bool from_string(std::string_view name, WaypointPlacement& out);

// The defaults are `loong sim`'s flag defaults (cli/cmd_sim.cpp), so a flight without a file is
// the flight it was before the file existed.
struct VehicleSettings {
  double robot_radius = 0.2;  // m, collision truth and the corridor's robot sphere
  bool operator==(const VehicleSettings&) const = default;
};

struct SensorSettings {
  LidarKind lidar = LidarKind::generic360;
  double resolution_deg = 0.3;  // generic360 only
  bool operator==(const SensorSettings&) const = default;
};

struct FrontEndSettings {
  double window = 90.0;             // m, horizontal edge of the sliding map window
  double clearance_margin = 0.1;    // m, corridor radius beyond robot + half a voxel diagonal
  double z_min = 1.0, z_max = 3.5;  // m, flight band of the robot centre
  bool observed_limit = true;       // the path ends before space no LiDAR ray has crossed
  // Path samples the sensor saw through to (no occupied voxel on the sight line) count as
  // observed, beside the traced ray subset (FrontEndReferenceConfig::path_visibility).
  bool path_visibility = true;
  // Map insertion and observed-space rays on the mapping thread, off the control cycle
  // (FrontEndReferenceConfig::mapping_thread).
  bool mapping_thread = true;
  // A map voxel keeps its first return, not the latest (LocalMapConfig::keep_first_point).
  bool map_keep_first = true;
  double allocation_max_speed = 20.0;         // m/s, heuristic segment durations
  double allocation_max_acceleration = 15.0;  // m/s^2
  TimeAllocation time_allocation = TimeAllocation::heuristic;
  // A* step cost x (1 + penalty) within `distance` of the inflated map (clearance preference).
  double path_clearance_distance = 0.3;  // m
  double path_clearance_penalty = 0.5;
  // A* search nodes per cycle: past it the path leads to the expanded voxel closest to the goal.
  int search_nodes = 20000;
  // A* starts from p_G of the previous MPCC solution (the paper's trajectory reuse; false: the
  // Table II ablation "w.o. trajectory reuse", every cycle plans from the vehicle).
  bool trajectory_reuse = true;
  WaypointPlacement waypoints = WaypointPlacement::chebyshev_center;
  bool operator==(const FrontEndSettings&) const = default;
};

struct ControllerSettings {
  ControllerKind kind = ControllerKind::mpcc;
  ReferenceKind reference = ReferenceKind::straight;
  double braking_eta = 0.95;   // fraction of the level-flight deceleration braking plans with
  double tilt_max_deg = 85.0;  // MPCC tilt bound on the soft-row stages (180: none)
  // The MPCC keeps the collective where the rotors can stop the largest roll/pitch rate within
  // its horizon (scenario/collective_floor.hpp), on airframes without limits.collective_thrust.
  bool collective_floor = true;
  double cruise_speed = 5.0;  // m/s, tracking controller only
  bool operator==(const ControllerSettings&) const = default;
};

struct TrialSettings {
  double time_limit = 30.0;  // s per trial
  double goal_radius = 1.0;  // m
  double goal_speed = 1.0;   // m/s, arrival speed bound
  bool operator==(const TrialSettings&) const = default;
};

struct RuntimeConfig {
  VehicleSettings vehicle;
  SensorSettings sensor;
  FrontEndSettings frontend;
  ControllerSettings controller;
  TrialSettings trial;
  std::string source = "<built-in defaults>";  // the file it came from

  // Equal settings, whichever file they came from.
  bool operator==(const RuntimeConfig& o) const {
    return vehicle == o.vehicle && sensor == o.sensor && frontend == o.frontend &&
           controller == o.controller && trial == o.trial;
  }
};

// `origin` names the text in error messages (a file path).
RuntimeConfig parse_runtime_config(const std::string& yaml_text, const std::string& origin);
RuntimeConfig load_runtime_config(const std::string& path);
// The settings of `root` (a mapping read from a larger file, e.g. a campaign's inline `runtime:`
// keys) on top of `base`: the same checks, errors name `origin` and the node's own line.
RuntimeConfig runtime_config_from_node(const YAML::Node& root, const std::string& origin,
                                       const RuntimeConfig& base);
// Every key of `config` as a runtime config file (numbers in their shortest exact form), which
// parse_runtime_config reads back to an equal RuntimeConfig.
std::string runtime_config_yaml(const RuntimeConfig& config);

}  // namespace loong::config
