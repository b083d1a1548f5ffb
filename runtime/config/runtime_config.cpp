#include "config/runtime_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "config/yaml_reader.hpp"

namespace loong::config {
namespace {

const std::vector<const char*> kLidarNames = {"generic360", "mid360", "uniform", "off"};
const std::vector<const char*> kAllocationNames = {"heuristic", "mlp"};
const std::vector<const char*> kControllerNames = {"mpcc", "tracking"};
const std::vector<const char*> kReferenceNames = {"straight", "frontend"};
const std::vector<const char*> kWaypointNames = {"chebyshev_center", "seed_overlap_midpoint"};

constexpr bool kOpen = true, kClosed = false;

// Reads `key` of section `path` into `out` when it is present.
struct Section {
  const YamlReader& r;
  std::string path;
  std::map<std::string, YAML::Node> e;

  const YAML::Node* find(const char* key) const {
    const auto it = e.find(key);
    return it == e.end() ? nullptr : &it->second;
  }
  std::string key(const char* k) const { return path + "." + k; }
  void number(const char* k, double& out, double lo, double hi, bool lo_open) const {
    if (const YAML::Node* n = find(k)) out = r.number(*n, key(k), lo, hi, lo_open);
  }
  void boolean(const char* k, bool& out) const {
    if (const YAML::Node* n = find(k)) out = r.boolean(*n, key(k));
  }
  template <class Enum>
  void choice(const char* k, Enum& out, const std::vector<const char*>& names) const {
    if (const YAML::Node* n = find(k)) out = static_cast<Enum>(r.choice(*n, key(k), names));
  }
};

// The top-level section `path` (empty when the file does not have it).
Section section(const YamlReader& r, const std::map<std::string, YAML::Node>& top,
                const std::string& path, std::initializer_list<const char*> allowed) {
  Section s{r, path, {}};
  const auto it = top.find(path);
  if (it != top.end()) s.e = r.entries(it->second, path, allowed);
  return s;
}

void read_frontend(const YamlReader& r, const Section& s, FrontEndSettings& f) {
  s.number("window", f.window, 1.0, 500.0, kOpen);
  s.number("clearance_margin", f.clearance_margin, 0.0, 2.0, kClosed);
  if (const YAML::Node* band = s.find("flight_band")) {
    const std::string k = s.key("flight_band");
    if (!band->IsSequence() || band->size() != 2)
      r.fail(*band, k, "expected [z_min, z_max] (two numbers, metres)");
    const double big = 1000.0;
    const double lo = r.number((*band)[0], k + "[0]", -big, big, kClosed);
    const double hi = r.number((*band)[1], k + "[1]", -big, big, kClosed);
    if (!(lo < hi)) r.fail(*band, k, fmt::format("need z_min < z_max, got [{}, {}]", lo, hi));
    f.z_min = lo;
    f.z_max = hi;
  }
  s.boolean("observed_limit", f.observed_limit);
  s.boolean("path_visibility", f.path_visibility);
  s.boolean("mapping_thread", f.mapping_thread);
  s.boolean("map_keep_first", f.map_keep_first);
  if (const YAML::Node* n = s.find("search_nodes")) {
    const double v = r.number(*n, s.key("search_nodes"), 100.0, 1000000.0, kClosed);
    if (v != std::floor(v)) r.fail(*n, s.key("search_nodes"), "expected a whole number of nodes");
    f.search_nodes = static_cast<int>(v);
  }
  s.choice("time_allocation", f.time_allocation, kAllocationNames);
  s.boolean("trajectory_reuse", f.trajectory_reuse);
  s.choice("waypoints", f.waypoints, kWaypointNames);
  if (const YAML::Node* a = s.find("allocation")) {
    const Section al{r, s.key("allocation"),
                     r.entries(*a, s.key("allocation"), {"max_speed", "max_acceleration"})};
    al.number("max_speed", f.allocation_max_speed, 0.0, 100.0, kOpen);
    al.number("max_acceleration", f.allocation_max_acceleration, 0.0, 100.0, kOpen);
  }
  if (const YAML::Node* pc = s.find("path_clearance")) {
    const Section c{r, s.key("path_clearance"),
                    r.entries(*pc, s.key("path_clearance"), {"distance", "penalty"})};
    c.number("distance", f.path_clearance_distance, 0.0, 5.0, kClosed);
    c.number("penalty", f.path_clearance_penalty, 0.0, 100.0, kClosed);
  }
}

template <class Enum>
bool from_name(std::string_view name, Enum& out, const std::vector<const char*>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) {
      out = static_cast<Enum>(i);
      return true;
    }
  return false;
}

}  // namespace

bool from_string(std::string_view name, LidarKind& out) {
  return from_name(name, out, kLidarNames);
}
bool from_string(std::string_view name, TimeAllocation& out) {
  return from_name(name, out, kAllocationNames);
}
bool from_string(std::string_view name, ControllerKind& out) {
  return from_name(name, out, kControllerNames);
}
bool from_string(std::string_view name, ReferenceKind& out) {
  return from_name(name, out, kReferenceNames);
}
bool from_string(std::string_view name, WaypointPlacement& out) {
  return from_name(name, out, kWaypointNames);
}

const char* to_string(LidarKind k) {
  return kLidarNames[static_cast<std::size_t>(k)];
}
const char* to_string(TimeAllocation a) {
  return kAllocationNames[static_cast<std::size_t>(a)];
}
const char* to_string(ControllerKind k) {
  return kControllerNames[static_cast<std::size_t>(k)];
}
const char* to_string(ReferenceKind k) {
  return kReferenceNames[static_cast<std::size_t>(k)];
}
const char* to_string(WaypointPlacement w) {
  return kWaypointNames[static_cast<std::size_t>(w)];
}

namespace {

RuntimeConfig read_node(const YamlReader& r, const YAML::Node& root, RuntimeConfig c);

RuntimeConfig read_runtime_config(const std::string& yaml_text, const std::string& origin) {
  const YamlReader r(origin);
  if (yaml_text.size() > kMaxRuntimeConfigBytes)
    throw RuntimeConfigError(fmt::format("{}: {} bytes, a runtime config file is at most {} bytes",
                                         origin, yaml_text.size(), kMaxRuntimeConfigBytes));
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw RuntimeConfigError(
        fmt::format("{}:{}: not valid YAML: {}", origin, e.mark.line + 1, e.msg));
  }
  RuntimeConfig c;
  c.source = origin;
  // An empty file (or one of comments only) is the defaults.
  if (!root || root.IsNull()) return c;
  return read_node(r, root, c);
}

RuntimeConfig read_node(const YamlReader& r, const YAML::Node& root, RuntimeConfig c) {
  const auto top = r.entries(root, "", {"vehicle", "sensor", "frontend", "controller", "trial"});

  section(r, top, "vehicle", {"robot_radius"})
      .number("robot_radius", c.vehicle.robot_radius, 0.0, 2.0, kOpen);

  const Section sensor = section(r, top, "sensor", {"lidar", "resolution_deg"});
  sensor.choice("lidar", c.sensor.lidar, kLidarNames);
  sensor.number("resolution_deg", c.sensor.resolution_deg, 0.1, 10.0, kClosed);

  read_frontend(
      r,
      section(r, top, "frontend",
              {"window", "clearance_margin", "flight_band", "observed_limit", "path_visibility",
               "mapping_thread", "map_keep_first", "search_nodes", "time_allocation", "allocation",
               "path_clearance", "trajectory_reuse", "waypoints"}),
      c.frontend);

  const Section ctl = section(
      r, top, "controller",
      {"kind", "reference", "braking_eta", "tilt_max_deg", "collective_floor", "cruise_speed"});
  ctl.choice("kind", c.controller.kind, kControllerNames);
  ctl.choice("reference", c.controller.reference, kReferenceNames);
  ctl.number("braking_eta", c.controller.braking_eta, 0.0, 1.0, kOpen);
  ctl.number("tilt_max_deg", c.controller.tilt_max_deg, 0.0, 180.0, kOpen);
  ctl.boolean("collective_floor", c.controller.collective_floor);
  ctl.number("cruise_speed", c.controller.cruise_speed, 0.0, 100.0, kOpen);

  const Section trial = section(r, top, "trial", {"time_limit", "goal_radius", "goal_speed"});
  trial.number("time_limit", c.trial.time_limit, 0.0, 3600.0, kOpen);
  trial.number("goal_radius", c.trial.goal_radius, 0.0, 100.0, kOpen);
  trial.number("goal_speed", c.trial.goal_speed, 0.0, 100.0, kOpen);
  return c;
}

}  // namespace

RuntimeConfig parse_runtime_config(const std::string& yaml_text, const std::string& origin) {
  // Whatever yaml-cpp throws past the reader's own checks becomes a RuntimeConfigError with
  // the file and line, never an exception of another type.
  try {
    return read_runtime_config(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    throw RuntimeConfigError(fmt::format("{}:{}: {}", origin, e.mark.line + 1, e.msg));
  }
}

RuntimeConfig runtime_config_from_node(const YAML::Node& root, const std::string& origin,
                                       const RuntimeConfig& base) {
  try {
    RuntimeConfig c = base;
    if (!root || root.IsNull()) return c;
    return read_node(YamlReader(origin), root, c);
  } catch (const YAML::Exception& e) {
    throw RuntimeConfigError(fmt::format("{}:{}: {}", origin, e.mark.line + 1, e.msg));
  }
}

std::string runtime_config_yaml(const RuntimeConfig& c) {
  const FrontEndSettings& f = c.frontend;
  const auto b = [](bool v) { return v ? "true" : "false"; };
  std::string s;
  s += fmt::format("vehicle:\n  robot_radius: {}\n", c.vehicle.robot_radius);
  s += fmt::format("sensor:\n  lidar: {}\n  resolution_deg: {}\n", to_string(c.sensor.lidar),
                   c.sensor.resolution_deg);
  s += fmt::format("frontend:\n  window: {}\n  clearance_margin: {}\n  flight_band: [{}, {}]\n",
                   f.window, f.clearance_margin, f.z_min, f.z_max);
  s += fmt::format("  observed_limit: {}\n  path_visibility: {}\n  mapping_thread: {}\n",
                   b(f.observed_limit), b(f.path_visibility), b(f.mapping_thread));
  s += fmt::format("  map_keep_first: {}\n", b(f.map_keep_first));
  s += fmt::format("  search_nodes: {}\n  time_allocation: {}\n", f.search_nodes,
                   to_string(f.time_allocation));
  s += fmt::format("  trajectory_reuse: {}\n  waypoints: {}\n", b(f.trajectory_reuse),
                   to_string(f.waypoints));
  s += fmt::format("  allocation:\n    max_speed: {}\n    max_acceleration: {}\n",
                   f.allocation_max_speed, f.allocation_max_acceleration);
  s += fmt::format("  path_clearance:\n    distance: {}\n    penalty: {}\n",
                   f.path_clearance_distance, f.path_clearance_penalty);
  const ControllerSettings& k = c.controller;
  s += fmt::format(
      "controller:\n  kind: {}\n  reference: {}\n  braking_eta: {}\n  tilt_max_deg: {}\n"
      "  collective_floor: {}\n  cruise_speed: {}\n",
      to_string(k.kind), to_string(k.reference), k.braking_eta, k.tilt_max_deg,
      b(k.collective_floor), k.cruise_speed);
  s += fmt::format("trial:\n  time_limit: {}\n  goal_radius: {}\n  goal_speed: {}\n",
                   c.trial.time_limit, c.trial.goal_radius, c.trial.goal_speed);
  return s;
}

RuntimeConfig load_runtime_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RuntimeConfigError(fmt::format("{}: cannot open the runtime config file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_runtime_config(ss.str(), path);
}

}  // namespace loong::config
