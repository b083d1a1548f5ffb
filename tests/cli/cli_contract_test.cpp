// The `loong` command's contract for every subcommand (issue 16, item 7): bad arguments and
// unreadable inputs exit non-zero with one clear message that names the option or file, and
// write nothing; `generate --out` replaces the folder as a whole.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string err, out;
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& tag) {
  const fs::path d = fs::path(LOONG_BINARY_DIR) / "cli_contract" / tag;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs `loong ARGS` in `dir` (outputs given relative to it land there).
CliRun loong(const fs::path& dir, const std::string& args) {
  const std::string cmd =
      "cd '" + dir.string() + "' && '" LOONG_CLI "' " + args + " > stdout.log 2> stderr.log";
  const int rc = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
  r.out = read(dir / "stdout.log");
  r.err = read(dir / "stderr.log");
  fs::remove(dir / "stdout.log");
  fs::remove(dir / "stderr.log");
  return r;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    v.push_back(fs::relative(e.path(), dir).string());
  return v;
}

int lines(const std::string& s) {
  int n = 0;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

const std::string kSrc = LOONG_SOURCE_DIR;

struct Case {
  std::string args;  // outputs inside the scratch folder
  std::string says;  // the message names this
};

// Each case in a fresh empty folder: exit code 1 (our errors) or CLI11's non-zero codes, a
// message of at most two lines naming the problem, no file written.
void expect_rejected(const std::string& tag, const std::vector<Case>& cases) {
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const fs::path d = scratch(tag + "_" + std::to_string(i++));
    const CliRun r = loong(d, c.args);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_LT(r.exit_code, 128) << "a crash is not an error message";
    EXPECT_NE(r.err.find(c.says), std::string::npos) << "stderr: " << r.err;
    EXPECT_GE(lines(r.err), 1);
    EXPECT_LE(lines(r.err), 2) << r.err;
    EXPECT_EQ(entries(d), std::vector<std::string>{}) << "nothing written";
  }
}

// A file that exists but is no airframe, and one that is no point cloud.
std::string bad_yaml(const fs::path& d) {
  std::ofstream(d / "bad.yaml") << "name: x\nmass: -2\n";
  return (d / "bad.yaml").string();
}

// Inputs shared by the cases: an airframe file with a bad value, a PCD file without data.
struct Inputs {
  std::string bad, bad_pcd, good_pcd, nomap = "/nonexistent/map.pcd";
  Inputs() {
    // Per process: the tests of this file run as parallel processes under ctest.
    const fs::path d =
        fs::path(LOONG_BINARY_DIR) / ("cli_contract_inputs_" + std::to_string(::getpid()));
    fs::create_directories(d);
    bad = bad_yaml(d);
    std::ofstream(d / "bad.pcd") << "VERSION 0.7\nFIELDS x y\n";
    bad_pcd = (d / "bad.pcd").string();
    good_pcd = kSrc + "/tests/fuzz/corpus/pcd/ascii_xyz.pcd";
  }
};
const Inputs& in() {
  static const Inputs i;
  return i;
}

// One test per subcommand (they run in parallel under ctest -j).
TEST(CliContract, GenerateRejectsBadArgumentsWritingNothing) {
  expect_rejected(
      "generate",
      {
          {"generate --out gen --json g.json --airframe /nonexistent.yaml", "/nonexistent.yaml"},
          {"generate --out gen --json g.json --airframe " + in().bad, "mass"},
          {"generate --json g.json", "--out"},
          {"generate --out gen --bogus", "--bogus"},
      });
}

TEST(CliContract, ValidateRejectsBadArgumentsWritingNothing) {
  expect_rejected(
      "validate",
      {
          {"validate --airframe /nonexistent.yaml --json v.json --report rep", "/nonexistent.yaml"},
          {"validate --airframe " + in().bad + " --json v.json", "mass"},
          {"validate --generated /nonexistent_folder --json v.json --report rep",
           "/nonexistent_folder"},
      });
}

TEST(CliContract, PlanRejectsBadArgumentsWritingNothing) {
  const Inputs& i = in();
  expect_rejected(
      "plan", {
                  {"plan --map " + i.nomap + " --from 0,0,1 --to 5,0,1 --json p.json --report rep",
                   i.nomap},
                  {"plan --map " + i.bad_pcd + " --from 0,0,1 --to 5,0,1 --json p.json", "bad.pcd"},
                  {"plan --map " + i.nomap + " --from 0,0 --to 5,0,1 --json p.json", "--from"},
                  {"plan --map " + i.nomap + " --from 0,0,1 --to 5,0,nan --json p.json", "--to"},
              });
}

TEST(CliContract, CorridorRejectsBadArgumentsWritingNothing) {
  const Inputs& i = in();
  expect_rejected(
      "corridor",
      {
          {"corridor --map " + i.nomap + " --from 0,0,1 --to 5,0,1 --json c.json", i.nomap},
          {"corridor --map " + i.bad_pcd + " --from 0,0,1 --to 5,0,1 --json c.json", "bad.pcd"},
          {"corridor --map " + i.nomap + " --from 0,0,x --to 5,0,1 --json c.json", "--from"},
          {"corridor --map " + i.good_pcd + " --from 0,0,1 --to 5,0,1 --radius -1 --json c.json",
           "--radius"},
      });
}

TEST(CliContract, BenchRejectsBadArgumentsWritingNothing) {
  const Inputs& i = in();
  expect_rejected("bench",
                  {
                      {"bench --airframe /nonexistent.yaml --json b.json", "/nonexistent.yaml"},
                      {"bench --frontend --map " + i.nomap + " --json b.json", i.nomap},
                      {"bench --airframe " + i.bad + " --json b.json", "mass"},
                  });
}

TEST(CliContract, TrainTimeallocRejectsBadArgumentsWritingNothing) {
  expect_rejected("train",
                  {
                      {"train-timealloc --out w.bin --dataset /nonexistent/dir/d.txt --samples 30",
                       "--dataset"},
                      {"train-timealloc --out w.bin --samples 1", "--samples"},
                      {"train-timealloc", "--out"},
                      {"train-timealloc --out w.bin --samples x", "--samples"},
                  });
}

TEST(CliContract, DemoRejectsBadArgumentsWritingNothing) {
  expect_rejected("demo", {
                              {"demo --out rep --bogus", "--bogus"},
                          });
}

TEST(CliContract, SimRejectsBadArgumentsWritingNothing) {
  const Inputs& i = in();
  expect_rejected(
      "sim",
      {
          {"sim --world bogus:1 --start 0,0,1 --goal 5,0,1 --json s.json --report rep", "bogus"},
          {"sim --world map:" + i.nomap + " --start 0,0,1 --goal 5,0,1 --json s.json", i.nomap},
          {"sim --world empty --start 0,0,1 --goal 5,0,1 --reference straight "
           "--waypoints '0,0,1;;5,0,1' --json s.json",
           "--waypoints"},
          {"sim --world empty --start 0,0,1 --goal 5,0,1 --waypoints '0,0,1;5,0,1;' --json s.json",
           "--waypoints"},
          {"sim --world empty --start 0,0 --goal 5,0,1 --json s.json", "--start"},
          {"sim --world empty --start 0,0,1 --goal 5,0,1 --airframe " + i.bad + " --json s.json",
           "mass"},
      });
}

TEST(CliContract, GenerateReplacesTheOutputFolderAsAWhole) {
  const fs::path d = scratch("generate_replace");
  fs::create_directories(d / "gen");
  std::ofstream(d / "gen" / "stale_from_an_older_generation.c") << "int stale;\n";
  std::ofstream(d / "gen" / "loong_default_config.h") << "/* old */\n";
  const CliRun r = loong(d, "generate --airframe " + kSrc +
                                "/airframes/default.yaml --out gen "
                                "--json g.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(d / "gen" / "stale_from_an_older_generation.c"));
  EXPECT_EQ(read(d / "gen" / "loong_default_config.h"),
            read(kSrc + "/generated/loong_default/loong_default_config.h"));
  // Exactly the checked-in folder's files, and no staging or temporary entry beside it.
  std::vector<std::string> want, got;
  for (const auto& e : fs::directory_iterator(kSrc + "/generated/loong_default"))
    want.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(d / "gen"))
    got.push_back(e.path().filename().string());
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  std::vector<std::string> top = entries(d);
  top.erase(std::remove_if(top.begin(), top.end(),
                           [](const std::string& s) { return s.rfind("gen/", 0) == 0; }),
            top.end());
  std::sort(top.begin(), top.end());
  EXPECT_EQ(top, (std::vector<std::string>{"g.json", "gen"}));
  // A file where the folder should be: an error, the file untouched.
  std::ofstream(d / "file") << "keep";
  const CliRun f = loong(d, "generate --out file");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("--out"), std::string::npos) << f.err;
  EXPECT_EQ(read(d / "file"), "keep");
}

}  // namespace
