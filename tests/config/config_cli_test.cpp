// `loong sim --config` and `loong plan --config` end to end: a bad file is named (file, line,
// key, reason), exits non-zero and writes nothing; the front-end configuration `loong plan` plans
// with equals, field by field, the one `loong sim` flies, for the default and a non-default
// config (each command writes the one it built into its JSON); flags override the file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/cli_run.hpp"
#include "sim/pcd.hpp"

namespace {

namespace fs = std::filesystem;

using loong::test::CliRun;

CliRun run_loong(const std::string& args) {
  return loong::test::run_command(std::string(LOONG_EXE) + " " + args);
}

class ConfigCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loong_config_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A 0.5 m x 1 m pillar beside the 10 m mission: the map has points, the path is free.
    std::vector<Eigen::Vector3d> pillar;
    for (double x = 3.0; x <= 3.5; x += 0.1)
      for (double y = 4.0; y <= 5.0; y += 0.1)
        for (double z = 0.0; z <= 4.0; z += 0.1) pillar.emplace_back(x, y, z);
    loong::sim::save_pcd(map().string(), pillar, loong::sim::PcdEncoding::binary);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path map() const { return dir_ / "pillar.pcd"; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  nlohmann::json read_json(const std::string& name) const {
    std::ifstream in(dir_ / name);
    return nlohmann::json::parse(in);
  }
  // Nothing but the inputs the test wrote itself may be in the folder.
  void expect_nothing_written() const {
    for (const auto& e : fs::directory_iterator(dir_)) {
      const auto ext = e.path().extension();
      EXPECT_TRUE(ext == ".pcd" || ext == ".yaml") << "left behind: " << e.path();
    }
  }
  std::string sim_frontend(const std::string& extra, const std::string& json) const {
    return "sim --world map:" + map().string() +
           " --start 0,0,1.5 --goal 0,10,1.5 --reference frontend --time-limit 0.05 --quiet "
           "--json " +
           (dir_ / json).string() + " " + extra;
  }
  std::string plan(const std::string& extra, const std::string& json) const {
    return "plan --map " + map().string() + " --from 0,0,1.5 --to 0,10,1.5 --json " +
           (dir_ / json).string() + " " + extra;
  }
  fs::path dir_;
};

TEST_F(ConfigCli, BadConfigIsNamedExitsNonZeroAndWritesNothing) {
  const fs::path nan = write("nan.yaml", "# run\nfrontend:\n  window: .nan\n");
  const fs::path unknown = write("unknown.yaml", "sensor:\n  lidar: off\n  lidr: off\n");
  const fs::path dup = write("dup.yaml", "controller:\n  braking_eta: 0.9\n  braking_eta: 0.8\n");
  const std::string outputs =
      " --report " + (dir_ / "report").string();  // sim also gets --json via sim_frontend
  for (const auto& [file, expected] :
       {std::pair{nan, ":3: key 'frontend.window': must be finite"},
        std::pair{unknown, ":3: key 'sensor.lidr': unknown key"},
        std::pair{dup, ":3: key 'controller.braking_eta': duplicate key"}}) {
    SCOPED_TRACE(file.string());
    const CliRun s = run_loong(sim_frontend("--config " + file.string() + outputs, "sim.json"));
    EXPECT_NE(s.exit_code, 0);
    EXPECT_NE(s.output.find(file.string() + expected), std::string::npos) << s.output;
    const CliRun p = run_loong(plan(
        "--config " + file.string() + " --report " + (dir_ / "plan_report").string(), "plan.json"));
    EXPECT_NE(p.exit_code, 0);
    EXPECT_NE(p.output.find(file.string() + expected), std::string::npos) << p.output;
    expect_nothing_written();
  }
  const CliRun missing =
      run_loong(sim_frontend("--config " + (dir_ / "no.yaml").string(), "s.json"));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("no.yaml: cannot open"), std::string::npos) << missing.output;
  expect_nothing_written();
}

TEST_F(ConfigCli, PlanUsesTheFrontEndSimFliesWithDefaults) {
  const CliRun s = run_loong(sim_frontend("", "sim.json"));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const CliRun p = run_loong(plan("", "plan.json"));
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const nlohmann::json fs_ = read_json("sim.json")["frontend_config"];
  const nlohmann::json fp = read_json("plan.json")["frontend_config"];
  EXPECT_EQ(fs_, fp) << nlohmann::json::diff(fs_, fp).dump();
  // The shipped file is the same configuration.
  const std::string shipped = std::string(LOONG_SOURCE_DIR) + "/configs/default.yaml";
  ASSERT_EQ(run_loong(plan("--config " + shipped, "plan_file.json")).exit_code, 0);
  EXPECT_EQ(read_json("plan_file.json")["frontend_config"], fp);
  // Not two equal wrong answers: the numbers sim flew before the runtime config existed.
  EXPECT_DOUBLE_EQ(fp["map"]["window_size"][0].get<double>(), 90.0);
  EXPECT_NEAR(fp["front_end"]["corridor"]["robot_radius"].get<double>(),
              0.2 + 0.05 * std::sqrt(3.0) + 0.1, 1e-12);
  EXPECT_NEAR(fp["map"]["inflation_radius"].get<double>(), 0.3 + 0.15 * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(fp["front_end"]["corridor"]["max_faces"], 15);
  EXPECT_EQ(fp["front_end"]["time_allocation_weights"], "");
  EXPECT_EQ(fp["lidar"]["rings"], 594);
}

TEST_F(ConfigCli, PlanUsesTheFrontEndSimFliesWithANonDefaultConfigAndFlagsWin) {
  const fs::path cfg = write("tuned.yaml",
                             "vehicle:\n  robot_radius: 0.25\n"
                             "sensor:\n  lidar: uniform\n"
                             "frontend:\n  window: 50\n  clearance_margin: 0.15\n"
                             "  flight_band: [0.8, 3.0]\n  time_allocation: mlp\n"
                             "  allocation:\n    max_speed: 14\n    max_acceleration: 11\n");
  const std::string flags = "--config " + cfg.string() + " --window 70";
  const CliRun s = run_loong(sim_frontend(flags, "sim.json"));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const CliRun p = run_loong(plan(flags, "plan.json"));
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const nlohmann::json fs_ = read_json("sim.json")["frontend_config"];
  const nlohmann::json fp = read_json("plan.json")["frontend_config"];
  EXPECT_EQ(fs_, fp) << nlohmann::json::diff(fs_, fp).dump();
  EXPECT_DOUBLE_EQ(fp["map"]["window_size"][0].get<double>(), 70.0);  // the flag, not the file
  EXPECT_NEAR(fp["front_end"]["corridor"]["robot_radius"].get<double>(),
              0.25 + 0.05 * std::sqrt(3.0) + 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(fp["z_min"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(fp["z_max"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(fp["front_end"]["allocation"]["max_speed"].get<double>(), 14.0);
  EXPECT_DOUBLE_EQ(fp["front_end"]["allocation"]["max_acceleration"].get<double>(), 11.0);
  EXPECT_NE(fp["front_end"]["time_allocation_weights"].get<std::string>().find("timealloc_mlp"),
            std::string::npos);
  EXPECT_EQ(fp["lidar"]["pattern"], "uniform360");
  // The network was consulted ("mlp" or "heuristic (mlp fallback)"), not the heuristic alone.
  EXPECT_EQ(p.output.find("(time allocation: heuristic)"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("mlp"), std::string::npos) << p.output;
}

TEST_F(ConfigCli, SimTrialSettingsComeFromTheFileUnlessAFlagIsGiven) {
  const fs::path cfg = write("short.yaml",
                             "controller:\n  kind: tracking\n"
                             "sensor:\n  lidar: off\n"
                             "trial:\n  time_limit: 0.5\n");
  const std::string base = "sim --world empty --start 0,0,1.5 --goal 0,6,1.5 --quiet --config " +
                           cfg.string() + " --json " + (dir_ / "out.json").string();
  ASSERT_EQ(run_loong(base).exit_code, 0);
  const nlohmann::json t = read_json("out.json")["per_trial"][0];
  EXPECT_EQ(t["outcome"], "time_limit");
  EXPECT_NEAR(t["flight_time"].get<double>(), 0.5, 0.011);
  ASSERT_EQ(run_loong(base + " --time-limit 30").exit_code, 0);
  EXPECT_EQ(read_json("out.json")["per_trial"][0]["outcome"], "goal");
}

}  // namespace
