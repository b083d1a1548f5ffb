#pragma once
// Subcommand registry: each cli/cmd_<name>.cpp defines register_<name>(), which adds its
// subcommand to the app and a runner that returns the process exit code.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace loong::cli {

using Runner = std::function<int()>;
using CommandList = std::vector<std::pair<CLI::App*, Runner>>;

// One line per subcommand; add yours here and in cli/CMakeLists.txt.
void register_all(CLI::App& app, CommandList& commands);

void register_generate(CLI::App& app, CommandList& commands);
void register_demo(CLI::App& app, CommandList& commands);
void register_corridor(CLI::App& app, CommandList& commands);
void register_plan(CLI::App& app, CommandList& commands);
void register_train_timealloc(CLI::App& app, CommandList& commands);
void register_bench(CLI::App& app, CommandList& commands);
void register_sim(CLI::App& app, CommandList& commands);
// The demo's flight: the default airframe's generated MPCC flies the 100 m straight mission
// (0,-50,1.5) -> (0,50,1.5) on the CVODE plant; JSON and pictures into out_dir (cmd_sim.cpp).
int run_demo_flight(const std::string& out_dir);
void register_validate(CLI::App& app, CommandList& commands);
void register_fcu_bridge(CLI::App& app, CommandList& commands);
// `loong fcu-bridge --sitl`: the mission of `loong sim` with the rate-loop FCU played by the
// simulator behind a real socket (MSP over TCP or MAVLink over UDP at host:port; port 0: a free
// one) and flown by the runtime's wire link (cmd_sim.cpp).
struct SitlMission {
  bool mavlink = false;
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  std::string world = "empty", start = "0,-50,1.5", goal = "0,50,1.5", reference = "straight";
  std::string airframe, lidar = "generic360", json;
  int trials = 1;
  std::uint64_t seed = 1;
  double time_limit = 30.0;
  bool quiet = false;
};
int run_sitl_mission(const SitlMission& mission);

void register_campaign(CLI::App& app, CommandList& commands);

// Runs the runner of the subcommand the user chose; errors become a message and exit code 1.
int run_selected(CLI::App& app, const CommandList& commands);

// A whole `loong` command line (argv[0] is the program's name) parsed and run in this process by
// a fresh app, as main() would: `loong campaign run --workers 1` runs each trial's printed
// command this way. Returns the exit code (a parse error: its message and 1).
int run_command_line(const std::vector<std::string>& argv);

}  // namespace loong::cli
