// `loong sim` end to end: option and world-spec errors, an unreadable map and a start inside an
// obstacle give a message naming the problem, a non-zero exit and no output files; a good run
// writes the JSON with the documented keys and the report folder, with no temporaries left.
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

#include "../support/cli_run.hpp"
#include "sim/pcd.hpp"

namespace {

namespace fs = std::filesystem;

using loong::test::CliRun;

CliRun run_sim(const std::string& args) {
  return loong::test::run_command(std::string(LOONG_EXE) + " sim " + args);
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loong_sim_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string outputs() const {
    return " --json " + (dir_ / "out.json").string() + " --report " + (dir_ / "report").string();
  }
  // Nothing but the inputs the test wrote itself may be in the folder.
  void expect_nothing_written() const {
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().extension(), ".pcd") << "left behind: " << e.path();
  }
  fs::path dir_;
};

TEST_F(SimCli, WrongWorldSpecIsNamedAndWritesNothing) {
  const CliRun r = run_sim("--world forest:seed=abc --start 0,0,1.5 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("forest:seed=abc"), std::string::npos) << r.output;
  expect_nothing_written();
  const CliRun r2 = run_sim("--world volcano --start 0,0,1.5 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r2.exit_code, 0);
  EXPECT_NE(r2.output.find("volcano"), std::string::npos) << r2.output;
  expect_nothing_written();
}

TEST_F(SimCli, BadPointOrOptionIsNamed) {
  const CliRun r = run_sim("--world empty --start 0,0 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--start"), std::string::npos) << r.output;
  const CliRun r2 = run_sim("--world empty --start 0,0,1.5 --goal 0,5,1.5 --trials 0" + outputs());
  EXPECT_NE(r2.exit_code, 0);
  EXPECT_NE(r2.output.find("--trials"), std::string::npos) << r2.output;
  const CliRun r3 =
      run_sim("--world empty --start 0,0,1.5 --goal 0,5,1.5 --controller magic" + outputs());
  EXPECT_NE(r3.exit_code, 0);
  EXPECT_NE(r3.output.find("--controller"), std::string::npos) << r3.output;
  expect_nothing_written();
}

TEST_F(SimCli, UnreadableMapIsNamed) {
  const std::string missing = (dir_ / "missing.pcd").string();
  const CliRun r =
      run_sim("--world map:" + missing + " --start 0,0,1.5 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  std::ofstream(dir_ / "broken.pcd") << "# .PCD v0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  const CliRun r2 = run_sim("--world map:" + (dir_ / "broken.pcd").string() +
                            " --start 0,0,1.5 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r2.exit_code, 0);
  EXPECT_NE(r2.output.find("broken.pcd"), std::string::npos) << r2.output;
  expect_nothing_written();
}

TEST_F(SimCli, StartInsideAnObstacleIsRejected) {
  std::vector<Eigen::Vector3d> block;
  for (double x = -0.5; x <= 0.5; x += 0.1)
    for (double y = -0.5; y <= 0.5; y += 0.1)
      for (double z = 1.0; z <= 2.0; z += 0.1) block.emplace_back(x, y, z);
  loong::sim::save_pcd((dir_ / "block.pcd").string(), block, loong::sim::PcdEncoding::binary);
  const CliRun r = run_sim("--world map:" + (dir_ / "block.pcd").string() +
                           " --start 0,0,1.5 --goal 0,5,1.5" + outputs());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("start (0, 0, 1.5) is inside an obstacle"), std::string::npos)
      << r.output;
  expect_nothing_written();
}

TEST_F(SimCli, TrackingRunWritesJsonAndReport) {
  const CliRun r = run_sim(
      "--world empty --start 0,0,1.5 --goal 0,6,1.5 --controller tracking --trials 2 --seed 3 "
      "--lidar off --quiet" +
      outputs());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir_ / "out.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key :
       {"trials", "successes", "avg_speed", "avg_peak_speed", "avg_flight_time", "compute_ms_mean",
        "compute_ms_p99", "min_clearance", "max_thrust_ratio", "max_body_rate_ratio",
        "corridor_violations", "real_time_ratio", "per_trial"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["trials"], 2);
  EXPECT_EQ(j["successes"], 2);
  EXPECT_TRUE(j["min_clearance"].is_null());  // empty world
  ASSERT_EQ(j["per_trial"].size(), 2u);
  // Perturbed starts: within 2 m of the nominal start, at its height.
  for (const auto& t : j["per_trial"]) {
    const double dx = t["start"][0].get<double>(), dy = t["start"][1].get<double>();
    EXPECT_LE(std::hypot(dx, dy), 2.0);
    EXPECT_DOUBLE_EQ(t["start"][2].get<double>(), 1.5);
    EXPECT_EQ(t["outcome"], "goal");
  }
  EXPECT_GT(j["avg_flight_time"].get<double>(), 1.0);
  for (const char* f : {"top_view.svg", "speed.svg", "thrust.svg", "summary.md"})
    EXPECT_TRUE(fs::is_regular_file(dir_ / "report" / f)) << f;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "out.json" || name == "report") << "left behind: " << name;
  }
}

// The front end with the paper's sensor (generic360) and the default runtime configuration, on
// an empty-world mission at a height no other test flies: it must arrive within 15 % of the
// straight reference's time (issue 13). The traced ray subset alone made the observed length,
// and so the flight time, depend on which rays it picked: 1.005 x at 1.5 m, 1.45 x at 2.0 m.
TEST_F(SimCli, EmptyWorldFrontEndAtAnotherHeightArrivesLikeTheStraightReference) {
  const std::string mission = "--world empty --start 0,-50,2.0 --goal 0,50,2.0 --quiet --json ";
  const auto flight_time = [&](const std::string& reference) {
    const fs::path json = dir_ / (reference + ".json");
    const CliRun r = run_sim(mission + json.string() + " --reference " + reference);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["successes"], 1) << reference;
    return j["avg_flight_time"].get<double>();
  };
  const double straight = flight_time("straight"), frontend = flight_time("frontend");
  std::printf("front end %.2f s, straight %.2f s, ratio %.3f\n", frontend, straight,
              frontend / straight);
  EXPECT_GT(straight, 3.0);  // a 100 m flight, not a stub
  EXPECT_LE(frontend, 1.15 * straight);
}

}  // namespace
