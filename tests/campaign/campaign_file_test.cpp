// The campaign file: what a good file expands to (rows, jobs, the forest's opposite-sides rule,
// derived airframes and runtime configs), and that every kind of bad file is an error naming the
// file, the line, the key and the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "campaign/campaign_file.hpp"
#include "campaign/campaign_results.hpp"
#include "config/runtime_config.hpp"

namespace {

namespace fs = std::filesystem;
using loong::campaign::Campaign;
using loong::campaign::CampaignError;

const fs::path kSource = LOONG_SOURCE_DIR;

class CampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loong_campaign_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Campaign parse(const std::string& text) const {
    return loong::campaign::parse_campaign(text, "c.yaml", kSource / "campaigns");
  }
  // The error message of a file that must be rejected.
  std::string error_of(const std::string& text) const {
    try {
      parse(text);
    } catch (const CampaignError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
  }
  fs::path dir_;
};

const char* kGood = R"(campaign: t
scenarios:
  - name: line
    world: empty
    start: [0, 0, 1.5]
    goal: [0, 10, 1.5]
    trials: 3
    seed: 7
    time_limit: 5
  - name: forest
    world: "forest:seed={trial_seed},size=60x60"
    start_goal: {rule: opposite_sides, radius: 32, height: 1.5}
    trials: 2
    seed: 1
configurations:
  - name: base
    runtime: {controller: {reference: frontend}, sensor: {lidar: off}}
  - name: g1
    airframe: ../airframes/default.yaml
    corridor_stages: 1
    progress_speed_max: 25
    trajectory_reuse: false
    waypoints: seed_overlap_midpoint
rows:
  - {scenario: line, configuration: base, paper: {successes: 6, trials: 10, avg_speed: 26.61}}
  - {scenario: forest, configuration: g1, label: "forest G1"}
)";

TEST_F(CampaignFile, GoodFileExpandsToOneJobPerTrial) {
  const Campaign c = parse(kGood);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[0].id, "line.base");
  EXPECT_EQ(c.rows[0].label, "base");
  EXPECT_EQ(*c.rows[0].paper.successes, 6);
  EXPECT_DOUBLE_EQ(*c.rows[0].paper.avg_speed, 26.61);
  EXPECT_EQ(c.rows[1].label, "forest G1");
  const auto& base = c.configurations[0].runtime;
  EXPECT_EQ(base.controller.reference, loong::config::ReferenceKind::frontend);
  EXPECT_EQ(base.sensor.lidar, loong::config::LidarKind::off);
  const auto& g1 = c.configurations[1];
  EXPECT_FALSE(g1.runtime.frontend.trajectory_reuse);
  EXPECT_EQ(g1.runtime.frontend.waypoints, loong::config::WaypointPlacement::seed_overlap_midpoint);
  EXPECT_EQ(*g1.corridor_stages, 1);

  const auto jobs = loong::campaign::prepare_jobs(c, dir_, kSource / "airframes/default.yaml");
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[0].id, "line.base-00");
  EXPECT_EQ(jobs[2].id, "line.base-02");
  EXPECT_EQ(jobs[2].result, "trials/line.base-02.json");
  // Fixed start/goal: trial i of the --trials 3 --seed 7 campaign.
  const auto has = [](const auto& args, const std::string& flag, const std::string& value) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) return args[i + 1] == value;
    return false;
  };
  EXPECT_TRUE(has(jobs[2].sim_args, "--trials", "3"));
  EXPECT_TRUE(has(jobs[2].sim_args, "--trial-index", "2"));
  EXPECT_TRUE(has(jobs[2].sim_args, "--seed", "7"));
  EXPECT_TRUE(has(jobs[2].sim_args, "--time-limit", "5"));
  EXPECT_TRUE(has(jobs[0].sim_args, "--start", "0,0,1.5"));
  // Opposite sides (scripts/campaigns.sh): trial 1 at the golden angle 2.39996323 rad, 32 m out,
  // to the opposite point; its own world seed; no perturbation.
  EXPECT_EQ(jobs[3].world, "forest:seed=1,size=60x60");
  EXPECT_EQ(jobs[4].world, "forest:seed=2,size=60x60");
  EXPECT_TRUE(has(jobs[4].sim_args, "--start", "-23.6,21.62,1.5"));
  EXPECT_TRUE(has(jobs[4].sim_args, "--goal", "23.6,-21.62,1.5"));
  EXPECT_TRUE(has(jobs[4].sim_args, "--trials", "1"));
  EXPECT_TRUE(has(jobs[4].sim_args, "--trial-index", "0"));
  // The derived airframe carries G and v_theta,max under a new name; the runtime file the
  // ablation switches.
  std::ifstream af(dir_ / "airframes/g1.yaml");
  std::stringstream a;
  a << af.rdbuf();
  EXPECT_NE(a.str().find("corridor_stages: 1\n"), std::string::npos) << a.str();
  EXPECT_NE(a.str().find("progress_speed_max: 25\n"), std::string::npos);
  EXPECT_NE(a.str().find("name: loong_default_g1_v25\n"), std::string::npos);
  EXPECT_TRUE(has(jobs[3].sim_args, "--airframe", (dir_ / "airframes/g1.yaml").string()));
  const auto rc = loong::config::load_runtime_config((dir_ / "configs/g1.yaml").string());
  EXPECT_EQ(rc, g1.runtime);
  // The manifest of equal jobs is equal; a different one in the same folder is refused.
  const auto m = loong::campaign::manifest_json(c, jobs);
  loong::campaign::write_manifest(dir_, m);
  loong::campaign::write_manifest(dir_, m);
  auto other = m;
  other["jobs"].erase(0);
  EXPECT_THROW(loong::campaign::write_manifest(dir_, other), CampaignError);
}

TEST_F(CampaignFile, RuntimeConfigWriterReadsBackEqual) {
  loong::config::RuntimeConfig c;
  c.frontend.window = 61.25;
  c.frontend.z_min = 0.7;
  c.frontend.trajectory_reuse = false;
  c.frontend.waypoints = loong::config::WaypointPlacement::seed_overlap_midpoint;
  c.controller.braking_eta = 0.1 + 0.2;  // not a short decimal: the writer must keep every bit
  c.sensor.lidar = loong::config::LidarKind::mid360;
  const auto back = loong::config::parse_runtime_config(loong::config::runtime_config_yaml(c), "w");
  EXPECT_EQ(back, c);
  EXPECT_EQ(back.controller.braking_eta, 0.1 + 0.2);
}

TEST_F(CampaignFile, BadFilesNameFileLineKeyAndReason) {
  const std::string head = "campaign: t\nscenarios:\n  - name: s\n    world: empty\n";
  const std::string sg = "    start: [0, 0, 1]\n    goal: [0, 5, 1]\n";
  const std::string conf = "configurations:\n  - name: k\n";
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {head + sg + "    trails: 3\n" + conf,
       "c.yaml:7: key 'scenarios[0].trails': unknown key (allowed here: name, label, world"},
      {head + sg + "    trials: 0\n" + conf, "c.yaml:7: key 'scenarios[0].trials': must be in [1"},
      {head + sg + "    trials: 2.5\n" + conf,
       "c.yaml:7: key 'scenarios[0].trials': expected a whole number"},
      {head + sg + "    seed: \"3\"\n" + conf,
       "c.yaml:7: key 'scenarios[0].seed': expected a number"},
      {head + "    start: [0, 0]\n    goal: [0, 5, 1]\n" + conf,
       "c.yaml:5: key 'scenarios[0].start': expected [x, y, z]"},
      {head + conf, "key 'scenarios[0].start': required key is missing"},
      {head + sg + "    start_goal: {rule: opposite_sides}\n" + conf,
       "c.yaml:7: key 'scenarios[0].start_goal': give either start and goal"},
      {head + sg + conf + "    corridor_stages: 0\n",
       "c.yaml:9: key 'configurations[0].corridor_stages': must be in [1"},
      {head + sg + conf + "    waypoints: middle\n",
       "c.yaml:9: key 'configurations[0].waypoints': expected one of chebyshev_center, "
       "seed_overlap_midpoint, got 'middle'"},
      {head + sg + conf + "    airframe: nowhere.yaml\n",
       "c.yaml:9: key 'configurations[0].airframe': no such file"},
      {head + sg + conf + "    runtime: {frontend: {window: .nan}}\n",
       "c.yaml (configurations[0].runtime):9: key 'frontend.window': must be finite"},
      {head + sg + conf + "    runtime: {sensor: {lidr: off}}\n", "key 'sensor.lidr': unknown key"},
      {head + sg + conf + "rows:\n  - {scenario: s, configuration: kk}\n",
       "c.yaml:10: key 'rows[0].configuration': no such name 'kk' (known: k)"},
      {head + sg + conf + "  - name: k\n",
       "c.yaml:9: key 'configurations[1].name': duplicate configuration name 'k'"},
      {head + sg + sg + conf, "c.yaml:7: key 'scenarios[0].start': duplicate key"},
      {"campaign: t t\n" + head.substr(12) + sg + conf,
       "c.yaml:1: key 'campaign': 't t': a name holds only"},
      {"campaign: t\nscenarios: []\n" + conf, "c.yaml:2: key 'scenarios': expected a non-empty"},
      {head + "    world: map:missing.pcd\n" + sg + conf, "duplicate key"},
      {"campaign: t\nscenarios:\n  - name: s\n    world: map:missing.pcd\n" + sg + conf,
       "c.yaml:4: key 'scenarios[0].world': no such map file"},
      {"campaign: t\nscenarios:\n  - name: s\n    world: moon\n" + sg + conf,
       "c.yaml:4: key 'scenarios[0].world': 'moon': expected empty, map:PATH.pcd"},
      {head + sg + conf +
           "rows:\n  - {scenario: s, configuration: k, paper: {successes: 3, "
           "trials: 2}}\n",
       "key 'rows[0].paper.successes': more successes than trials"},
      {"campaign: [t\n", "c.yaml:2: not valid YAML"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "got: " << e << "\nfile:\n" << c.text;
  }
}

}  // namespace
