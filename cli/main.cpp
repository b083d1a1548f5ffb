#include <CLI/CLI.hpp>
int main(int argc, char** argv) {
  CLI::App app{"loong: optimal-control code generation for time-optimal quadrotor flight"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
