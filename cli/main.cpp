// The `loong` command line: one executable, one subcommand per job. Each subcommand lives in its
// own file (cli/cmd_<name>.cpp) and is registered here.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"loong: optimal-control code generation for time-optimal quadrotor flight"};
  app.require_subcommand(1);
  loong::cli::CommandList commands;
  loong::cli::register_all(app, commands);
  CLI11_PARSE(app, argc, argv);
  return loong::cli::run_selected(app, commands);
}
