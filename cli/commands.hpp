#pragma once
// Subcommand registry: each cli/cmd_<name>.cpp defines register_<name>(), which adds its
// subcommand to the app and a runner that returns the process exit code.
#include <CLI/CLI.hpp>

#include <functional>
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

// Runs the runner of the subcommand the user chose; errors become a message and exit code 1.
int run_selected(CLI::App& app, const CommandList& commands);

}  // namespace loong::cli
