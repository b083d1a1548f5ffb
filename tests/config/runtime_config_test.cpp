// The runtime configuration file: the shipped configs/default.yaml is exactly the built-in
// defaults and lists every key; each key takes a good value and rejects a wrong type, NaN/Inf
// and out-of-range values with the file, the line, the key and the reason; unknown and duplicate
// keys are named.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "config/runtime_config.hpp"

namespace {

using loong::config::RuntimeConfig;
using loong::config::RuntimeConfigError;

const std::string kDefaultFile = std::string(LOONG_SOURCE_DIR) + "/configs/default.yaml";

// YAML text with `value` at key path `path` ("frontend.allocation.max_speed"), after one comment
// line; the value's line is 1 + the number of path parts.
std::string yaml_at(const std::string& path, const std::string& value) {
  std::string text = "# a comment line first, so that line numbers are not trivially 1\n";
  std::string indent;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t dot = path.find('.', pos);
    const std::string part = path.substr(pos, dot == std::string::npos ? dot : dot - pos);
    if (dot == std::string::npos) {
      text += indent + part + ": " + value + "\n";
      return text;
    }
    text += indent + part + ":\n";
    indent += "  ";
    pos = dot + 1;
  }
}

int value_line(const std::string& path) {
  int parts = 1;
  for (char c : path) parts += c == '.';
  return 1 + parts;
}

// The error message of parsing `text`, or "" when it parsed.
std::string error_of(const std::string& text) {
  try {
    (void)loong::config::parse_runtime_config(text, "cfg.yaml");
  } catch (const RuntimeConfigError& e) {
    return e.what();
  }
  return "";
}

struct Bad {
  std::string value;
  std::string reason;  // part of the message
};

struct KeyCase {
  std::string path;
  std::string good;  // a valid non-default value
  double expected;   // what the getter reads after parsing `good`
  std::function<double(const RuntimeConfig&)> get;
  std::vector<Bad> bad;
};

// Wrong type, NaN, Inf and both sides of the range of a number key [lo, hi] (lo excluded when
// lo_open: lo itself is then out of range).
std::vector<Bad> number_bads(const std::string& below, const std::string& above) {
  return {{"abc", "expected a number"},
          {"\"0.5\"", "expected a number"},
          {"[1, 2]", "expected a number"},
          {"{a: 1}", "expected a number"},
          {".nan", "must be finite"},
          {".inf", "must be finite"},
          {"-.inf", "must be finite"},
          {below, "must be in"},
          {above, "must be in"}};
}

std::vector<Bad> choice_bads() {
  return {{"bogus", "expected one of"}, {"[generic360]", "expected one of"}};
}

std::vector<Bad> bool_bads() {
  return {{"1", "expected true or false"},
          {"yes", "expected true or false"},
          {"\"true\"", "expected true or false"},
          {"[true]", "expected true or false"}};
}

std::vector<KeyCase> key_cases() {
  using C = const RuntimeConfig&;
  return {
      {"vehicle.robot_radius", "0.35", 0.35, [](C c) { return c.vehicle.robot_radius; },
       number_bads("0", "2.5")},
      {"sensor.lidar", "mid360", 1.0, [](C c) { return double(int(c.sensor.lidar)); },
       choice_bads()},
      {"sensor.resolution_deg", "1.5", 1.5, [](C c) { return c.sensor.resolution_deg; },
       number_bads("0.05", "11")},
      {"frontend.window", "60", 60.0, [](C c) { return c.frontend.window; },
       number_bads("1", "600")},
      {"frontend.clearance_margin", "0.25", 0.25, [](C c) { return c.frontend.clearance_margin; },
       number_bads("-0.01", "3")},
      {"frontend.flight_band",
       "[0.5, 4.0]",
       3.5,
       [](C c) { return c.frontend.z_max - c.frontend.z_min; },
       {{"3.0", "expected [z_min, z_max]"},
        {"[1.0]", "expected [z_min, z_max]"},
        {"[1.0, 2.0, 3.0]", "expected [z_min, z_max]"},
        {"[3.0, 1.0]", "need z_min < z_max"},
        {"[2.0, 2.0]", "need z_min < z_max"},
        {"[1.0, .nan]", "must be finite"},
        {"[.inf, 3.0]", "must be finite"},
        {"[1.0, abc]", "expected a number"}}},
      {"frontend.observed_limit", "false", 0.0,
       [](C c) { return double(c.frontend.observed_limit); }, bool_bads()},
      {"frontend.path_visibility", "false", 0.0,
       [](C c) { return double(c.frontend.path_visibility); }, bool_bads()},
      {"frontend.mapping_thread", "false", 0.0,
       [](C c) { return double(c.frontend.mapping_thread); }, bool_bads()},
      {"frontend.map_keep_first", "false", 0.0,
       [](C c) { return double(c.frontend.map_keep_first); }, bool_bads()},
      {"frontend.search_nodes",
       "5000",
       5000.0,
       [](C c) { return double(c.frontend.search_nodes); },
       {{"99", "must be in"},
        {"2e6", "must be in"},
        {"5000.5", "whole number"},
        {"many", "expected a number"}}},
      {"frontend.time_allocation", "mlp", 1.0,
       [](C c) { return double(int(c.frontend.time_allocation)); }, choice_bads()},
      {"frontend.trajectory_reuse", "false", 0.0,
       [](C c) { return double(c.frontend.trajectory_reuse); }, bool_bads()},
      {"frontend.waypoints", "seed_overlap_midpoint", 1.0,
       [](C c) { return double(int(c.frontend.waypoints)); }, choice_bads()},
      {"frontend.allocation.max_speed", "12.5", 12.5,
       [](C c) { return c.frontend.allocation_max_speed; }, number_bads("0", "101")},
      {"frontend.allocation.max_acceleration", "8", 8.0,
       [](C c) { return c.frontend.allocation_max_acceleration; }, number_bads("-1", "150")},
      {"frontend.path_clearance.distance", "0.5", 0.5,
       [](C c) { return c.frontend.path_clearance_distance; }, number_bads("-0.1", "6")},
      {"frontend.path_clearance.penalty", "2", 2.0,
       [](C c) { return c.frontend.path_clearance_penalty; }, number_bads("-1", "101")},
      {"controller.kind", "tracking", 1.0, [](C c) { return double(int(c.controller.kind)); },
       choice_bads()},
      {"controller.reference", "frontend", 1.0,
       [](C c) { return double(int(c.controller.reference)); }, choice_bads()},
      {"controller.braking_eta", "0.8", 0.8, [](C c) { return c.controller.braking_eta; },
       number_bads("0", "1.01")},
      {"controller.tilt_max_deg", "60", 60.0, [](C c) { return c.controller.tilt_max_deg; },
       number_bads("0", "181")},
      {"controller.collective_floor", "false", 0.0,
       [](C c) { return double(c.controller.collective_floor); }, bool_bads()},
      {"controller.cruise_speed", "7", 7.0, [](C c) { return c.controller.cruise_speed; },
       number_bads("0", "200")},
      {"trial.time_limit", "12", 12.0, [](C c) { return c.trial.time_limit; },
       number_bads("0", "4000")},
      {"trial.goal_radius", "0.5", 0.5, [](C c) { return c.trial.goal_radius; },
       number_bads("-0.5", "101")},
      {"trial.goal_speed", "2", 2.0, [](C c) { return c.trial.goal_speed; },
       number_bads("0", "101")},
  };
}

// Key paths of every scalar or list leaf of a YAML mapping.
void leaves(const YAML::Node& n, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : n) {
    const std::string p = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap())
      leaves(kv.second, p, out);
    else
      out.insert(p);
  }
}

TEST(RuntimeConfig, ShippedDefaultFileIsTheBuiltInDefaults) {
  const RuntimeConfig c = loong::config::load_runtime_config(kDefaultFile);
  EXPECT_EQ(c, RuntimeConfig{});
  EXPECT_EQ(c.source, kDefaultFile);
  // The numbers `loong sim` flew before the file existed (its flag defaults).
  EXPECT_DOUBLE_EQ(c.vehicle.robot_radius, 0.2);
  EXPECT_EQ(c.sensor.lidar, loong::config::LidarKind::generic360);
  EXPECT_DOUBLE_EQ(c.sensor.resolution_deg, 0.3);
  EXPECT_DOUBLE_EQ(c.frontend.window, 90.0);
  EXPECT_DOUBLE_EQ(c.frontend.clearance_margin, 0.1);
  EXPECT_DOUBLE_EQ(c.frontend.z_min, 1.0);
  EXPECT_DOUBLE_EQ(c.frontend.z_max, 3.5);
  EXPECT_TRUE(c.frontend.observed_limit);
  EXPECT_EQ(c.frontend.time_allocation, loong::config::TimeAllocation::heuristic);
  EXPECT_DOUBLE_EQ(c.frontend.allocation_max_speed, 20.0);
  EXPECT_DOUBLE_EQ(c.frontend.allocation_max_acceleration, 15.0);
  EXPECT_DOUBLE_EQ(c.frontend.path_clearance_distance, 0.3);
  EXPECT_DOUBLE_EQ(c.frontend.path_clearance_penalty, 0.5);
  EXPECT_EQ(c.controller.kind, loong::config::ControllerKind::mpcc);
  EXPECT_EQ(c.controller.reference, loong::config::ReferenceKind::straight);
  EXPECT_DOUBLE_EQ(c.controller.braking_eta, 0.95);
  EXPECT_DOUBLE_EQ(c.controller.tilt_max_deg, 85.0);
  EXPECT_TRUE(c.controller.collective_floor);
  EXPECT_TRUE(c.frontend.map_keep_first);
  EXPECT_DOUBLE_EQ(c.controller.cruise_speed, 5.0);
  EXPECT_DOUBLE_EQ(c.trial.time_limit, 30.0);
  EXPECT_DOUBLE_EQ(c.trial.goal_radius, 1.0);
  EXPECT_DOUBLE_EQ(c.trial.goal_speed, 1.0);
}

TEST(RuntimeConfig, ShippedDefaultFileListsEveryKey) {
  std::set<std::string> in_file;
  leaves(YAML::LoadFile(kDefaultFile), "", in_file);
  std::set<std::string> known;
  for (const KeyCase& k : key_cases()) known.insert(k.path);
  EXPECT_EQ(in_file, known);
  EXPECT_EQ(known.size(), 27u);
}

TEST(RuntimeConfig, EmptyFileIsTheDefaults) {
  EXPECT_EQ(loong::config::parse_runtime_config("", "empty.yaml"), RuntimeConfig{});
  EXPECT_EQ(loong::config::parse_runtime_config("# only a comment\n", "c.yaml"), RuntimeConfig{});
}

TEST(RuntimeConfig, EveryKeyTakesAGoodValueAndLeavesTheOthersAtTheirDefaults) {
  for (const KeyCase& k : key_cases()) {
    SCOPED_TRACE(k.path);
    const RuntimeConfig c = loong::config::parse_runtime_config(yaml_at(k.path, k.good), "g.yaml");
    EXPECT_DOUBLE_EQ(k.get(c), k.expected);
    EXPECT_NE(k.get(c), k.get(RuntimeConfig{})) << "the test value must not be the default";
    for (const KeyCase& other : key_cases())
      if (other.path != k.path) {
        EXPECT_EQ(other.get(c), other.get(RuntimeConfig{})) << other.path;
      }
  }
}

TEST(RuntimeConfig, EveryKeyRejectsBadValuesNamingFileLineKeyAndReason) {
  for (const KeyCase& k : key_cases()) {
    ASSERT_GE(k.bad.size(), 2u) << k.path;
    for (const Bad& b : k.bad) {
      SCOPED_TRACE(k.path + ": " + b.value);
      const std::string msg = error_of(yaml_at(k.path, b.value));
      ASSERT_FALSE(msg.empty()) << "accepted";
      EXPECT_NE(msg.find("cfg.yaml:" + std::to_string(value_line(k.path)) + ":"), std::string::npos)
          << msg;
      EXPECT_NE(msg.find("key '" + k.path), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.reason), std::string::npos) << msg;
    }
  }
}

TEST(RuntimeConfig, UnknownKeysAreNamedWithTheirLine) {
  const std::string m1 = error_of("sensor:\n  lidar: mid360\nsensors:\n  lidar: off\n");
  EXPECT_NE(m1.find("cfg.yaml:3: key 'sensors': unknown key (allowed here: vehicle, sensor"),
            std::string::npos)
      << m1;
  const std::string m2 = error_of("frontend:\n  window: 80\n  windw: 70\n");
  EXPECT_NE(m2.find("cfg.yaml:3: key 'frontend.windw': unknown key"), std::string::npos) << m2;
  const std::string m3 = error_of("frontend:\n  allocation:\n    max_sped: 10\n");
  EXPECT_NE(m3.find("cfg.yaml:3: key 'frontend.allocation.max_sped': unknown key"),
            std::string::npos)
      << m3;
}

TEST(RuntimeConfig, DuplicateKeysAreNamedAtTheSecondOccurrence) {
  const std::string m1 = error_of("frontend:\n  window: 80\n  window: 70\n");
  EXPECT_NE(m1.find("cfg.yaml:3: key 'frontend.window': duplicate key"), std::string::npos) << m1;
  const std::string m2 =
      error_of("trial:\n  time_limit: 5\ncontroller: {}\ntrial:\n  goal_radius: 2\n");
  EXPECT_NE(m2.find("cfg.yaml:4: key 'trial': duplicate key"), std::string::npos) << m2;
}

TEST(RuntimeConfig, SectionsMustBeMappingsAndTheFileValidYaml) {
  const std::string m1 = error_of("frontend: 90\n");
  EXPECT_NE(m1.find("cfg.yaml:1: key 'frontend': expected a mapping"), std::string::npos) << m1;
  const std::string m2 = error_of("- 1\n- 2\n");
  EXPECT_NE(m2.find("key '<top level>': expected a mapping"), std::string::npos) << m2;
  const std::string m3 = error_of("frontend:\n  window: [90\n");
  EXPECT_NE(m3.find("cfg.yaml:"), std::string::npos) << m3;
  EXPECT_NE(m3.find("not valid YAML"), std::string::npos) << m3;
}

// Hardening (issue 16): an overflowing literal is named as such; the file size is bounded.
TEST(RuntimeConfig, OverflowingNumberAndHugeFile) {
  const std::string m1 = error_of("frontend:\n  window: 1e400\n");
  EXPECT_NE(m1.find("cfg.yaml:2: key 'frontend.window': number '1e400' is out of range"),
            std::string::npos)
      << m1;
  const std::string m2 = error_of("# " + std::string(loong::config::kMaxRuntimeConfigBytes, 'x'));
  EXPECT_NE(m2.find("cfg.yaml: 1048578 bytes, a runtime config file is at most 1048576 bytes"),
            std::string::npos)
      << m2;
}

TEST(RuntimeConfig, MissingFileIsNamed) {
  try {
    (void)loong::config::load_runtime_config("/nonexistent/run.yaml");
    FAIL() << "loaded";
  } catch (const RuntimeConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.yaml: cannot open"), std::string::npos)
        << e.what();
  }
}

TEST(RuntimeConfig, NamesRoundTrip) {
  using namespace loong::config;
  for (LidarKind k :
       {LidarKind::generic360, LidarKind::mid360, LidarKind::uniform, LidarKind::off}) {
    LidarKind back = LidarKind::off == k ? LidarKind::generic360 : LidarKind::off;
    ASSERT_TRUE(from_string(to_string(k), back));
    EXPECT_EQ(back, k);
  }
  ReferenceKind r = ReferenceKind::straight;
  EXPECT_TRUE(from_string("frontend", r));
  EXPECT_EQ(r, ReferenceKind::frontend);
  EXPECT_FALSE(from_string("Frontend", r));
  EXPECT_EQ(r, ReferenceKind::frontend);
}

}  // namespace
