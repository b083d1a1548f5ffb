#include "commands.hpp"

#include <exception>
#include <iostream>

namespace loong::cli {

void register_all(CLI::App& app, CommandList& commands) {
  register_generate(app, commands);
  register_demo(app, commands);
  register_corridor(app, commands);
  register_plan(app, commands);
  register_train_timealloc(app, commands);
  register_bench(app, commands);
  register_sim(app, commands);
  register_validate(app, commands);
  register_fcu_bridge(app, commands);
  register_campaign(app, commands);
}

int run_selected(CLI::App& app, const CommandList& commands) {
  for (const auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const std::exception& e) {
      std::cerr << "loong " << sub->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << app.help();
  return 1;
}

int run_command_line(const std::vector<std::string>& argv) {
  CLI::App app{"loong"};
  app.require_subcommand(1);
  CommandList commands;
  register_all(app, commands);
  std::vector<const char*> cargv;
  for (const std::string& a : argv) cargv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(cargv.size()), cargv.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return run_selected(app, commands);
}

}  // namespace loong::cli
