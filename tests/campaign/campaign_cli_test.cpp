// `loong campaign` end to end on a 4-trial campaign of short flights (empty world, 4 m, straight
// reference, no LiDAR: a second or so per trial): one process, 2 local worker processes and GNU
// parallel over `loong campaign jobs` give byte-identical merged tables and pictures; a run killed
// half-way and started again runs only the missing trials; a bad file is named, exits non-zero
// and writes nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using loong::test::CliRun;

CliRun loong(const std::string& args) {
  return loong::test::run_command(std::string(LOONG_EXE) + " " + args);
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Two configurations (the second must arrive below 0.3 m/s instead of 1 m/s) x 2 perturbed starts.
const char* kCampaign = R"(campaign: small
title: "Four short flights"
scenarios:
  - name: line
    label: "empty 4 m"
    world: empty
    start: [0, 0, 1.5]
    goal: [0, 4, 1.5]
    trials: 2
    seed: 3
    time_limit: 6
configurations:
  - name: wide
    runtime: &rt
      sensor: {lidar: off}
      controller: {reference: straight}
  - name: tight
    label: "arrival below 0.3 m/s"
    runtime:
      sensor: {lidar: off}
      trial: {goal_speed: 0.3}
rows:
  - {scenario: line, configuration: wide, paper: {successes: 10, trials: 10, avg_speed: 5.0}}
  - {scenario: line, configuration: tight}
)";

class CampaignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("loong_campaign_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "small.yaml") << kCampaign;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file() const { return (dir_ / "small.yaml").string(); }
  fs::path dir_;
};

const std::vector<std::string> kMerged = {"tables.md", "success.svg", "speed.svg",
                                          "top_line.wide.svg", "top_line.tight.svg"};

TEST_F(CampaignCli, OneProcessTwoWorkersAndGnuParallelMergeByteForByte) {
  const CliRun one = loong("campaign run " + file() + " --out " + (dir_ / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("4 to run on 1 worker (this process)"), std::string::npos);
  EXPECT_NE(one.output.find("campaign: 4/4 done, "), std::string::npos) << one.output;
  const CliRun two =
      loong("campaign run " + file() + " --out " + (dir_ / "two").string() + " --workers 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(two.output.find("4 to run on 2 workers"), std::string::npos);

  const std::string table = read(dir_ / "one" / "tables.md");
  // Both rows flew both trials; the table has the paper's numbers beside ours.
  EXPECT_NE(table.find("| wide | 2/2 | 10/10 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| arrival below 0.3 m/s | 2/2 | – |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 5.00 |"), std::string::npos) << table;
  // Each trial's result is the `loong sim` record of its one trial, with the track.
  const auto j = nlohmann::json::parse(read(dir_ / "one" / "trials" / "line.tight-01.json"));
  EXPECT_EQ(j["trial_index"], 1);
  EXPECT_EQ(j["trials"], 1);
  EXPECT_EQ(j["per_trial"][0]["index"], 1);
  EXPECT_GT(j["track"].size(), 5u);
  // ... and the corridors it flew through as height slices (campaign/corridor_slice.hpp): the
  // 4 m flight keeps the first, one per 2 m flown and the last one, each at the flight height.
  ASSERT_TRUE(j.contains("corridors"));
  EXPECT_EQ(j["corridors"]["spacing"], 2.0);
  EXPECT_GE(j["corridors"]["slices"].size(), 2u);
  EXPECT_LE(j["corridors"]["slices"].size(), 5u);
  for (const auto& s : j["corridors"]["slices"]) {
    EXPECT_GE(s["xy"].size(), 6u);
    EXPECT_NEAR(s["z"].get<double>(), 1.5, 0.5);
  }
  // The row's top view draws them (thin outlines in the corridors group).
  const std::string top = read(dir_ / "one" / "top_line.tight.svg");
  const std::size_t group = top.find("<g id=\"corridors\"");
  ASSERT_NE(group, std::string::npos);
  EXPECT_NE(top.find("<polygon", group), std::string::npos);
  EXPECT_NE(top.find("corridor at flight height, 1 per 2 m flown"), std::string::npos);
  EXPECT_TRUE(j["per_trial"][0]["success"].get<bool>());

  const CliRun jobs = loong("campaign jobs " + file() + " --out " + (dir_ / "par").string());
  ASSERT_EQ(jobs.exit_code, 0) << jobs.output;
  EXPECT_EQ(std::count(jobs.output.begin(), jobs.output.end(), '\n'), 4) << jobs.output;
  std::ofstream(dir_ / "jobs.txt") << jobs.output;
  if (loong::test::run_command("command -v parallel").exit_code != 0) {
    // Without GNU parallel (Debian package `parallel`) the shell runs the same lines.
    const CliRun sh = loong::test::run_command("sh " + (dir_ / "jobs.txt").string());
    ASSERT_EQ(sh.exit_code, 0) << sh.output;
    GTEST_SKIP() << "GNU parallel is not installed: ran the job lines with sh instead";
  }
  const CliRun par =
      loong::test::run_command("parallel --will-cite -j 2 < " + (dir_ / "jobs.txt").string());
  ASSERT_EQ(par.exit_code, 0) << par.output;
  const CliRun merged = loong("campaign merge " + (dir_ / "par").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("4 of 4 results"), std::string::npos) << merged.output;

  for (const std::string& f : kMerged) {
    const std::string a = read(dir_ / "one" / f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, read(dir_ / "two" / f)) << f << ": one process vs 2 workers";
    EXPECT_EQ(a, read(dir_ / "par" / f)) << f << ": one process vs GNU parallel";
  }
  // Timings are thread CPU time: written, but outside what is compared.
  EXPECT_NE(read(dir_ / "two" / "timings.md").find("compute mean [ms]"), std::string::npos);
}

TEST_F(CampaignCli, KilledRunResumesWithOnlyTheMissingTrials) {
  const fs::path out = dir_ / "out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string o = out.string(), f = file();
    ::execl(LOONG_EXE, LOONG_EXE, "campaign", "run", f.c_str(), "--out", o.c_str(), "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it (no chance to clean up) once two trials have their result.
  const auto count = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "trials", ec))
      n += e.path().extension() == ".json" ? 1 : 0;
    return n;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (count() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it was killed";
  const int before = count();
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 4) << "all trials finished before the kill";
  std::vector<fs::file_time_type> stamps;
  for (const auto& e : fs::directory_iterator(out / "trials"))
    if (e.path().extension() == ".json") stamps.push_back(fs::last_write_time(e.path()));

  const CliRun again = loong("campaign run " + file() + " --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(std::to_string(before) + " done before, " +
                              std::to_string(4 - before) + " to run"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("campaign: 4/4 done"), std::string::npos) << again.output;
  // The finished results were not flown again.
  int unchanged = 0;
  for (const auto& e : fs::directory_iterator(out / "trials"))
    if (e.path().extension() == ".json")
      for (const auto& s : stamps) unchanged += fs::last_write_time(e.path()) == s ? 1 : 0;
  EXPECT_EQ(unchanged, before);
  // A third run has nothing to do.
  const CliRun third = loong("campaign run " + file() + " --out " + out.string() + " --quiet");
  EXPECT_NE(third.output.find("4 done before, 0 to run"), std::string::npos) << third.output;
}

TEST_F(CampaignCli, BadFileIsNamedExitsNonZeroAndWritesNothing) {
  std::ofstream(dir_ / "bad.yaml") << "campaign: b\nscenarios:\n  - name: s\n    world: empty\n"
                                      "    start: [0, 0, 1]\n    goal: [0, 5, 1]\n"
                                      "    trails: 2\nconfigurations:\n  - name: k\n";
  for (const std::string sub : {"run", "jobs"}) {
    const CliRun r = loong("campaign " + sub + " " + (dir_ / "bad.yaml").string() + " --out " +
                           (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("bad.yaml:7: key 'scenarios[0].trails': unknown key"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << sub;
  }
  const CliRun m = loong("campaign merge " + (dir_ / "nowhere").string());
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.output.find("no campaign manifest"), std::string::npos) << m.output;
  // Another campaign's folder is refused rather than mixed.
  ASSERT_EQ(loong("campaign jobs " + file() + " --out " + (dir_ / "o").string()).exit_code, 0);
  std::string other = kCampaign;
  other.replace(other.find("trials: 2"), 9, "trials: 3");
  std::ofstream(dir_ / "other.yaml") << other;
  const CliRun clash =
      loong("campaign jobs " + (dir_ / "other.yaml").string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(clash.exit_code, 1);
  EXPECT_NE(clash.output.find("holds the manifest of another campaign"), std::string::npos)
      << clash.output;
}

}  // namespace
